#include "radreg/association/tracker.hpp"

#include <gtest/gtest.h>

#include <random>

#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"

namespace radreg::association {
namespace {

RadarSite site() { return {"R1", Vec3::Zero(), Vec3(50.0, 0.1 * kPi / 180, 0.1 * kPi / 180)}; }

Report reportOf(const Vec3& p, const RadarSite& s, std::mt19937_64& rng) {
  std::normal_distribution<double> n;
  Vec3 y = polarFromEnu(p - s.position);
  for (int k = 0; k < 3; ++k) y[k] += s.sigma[k] * n(rng);
  return {0, 0, y};
}

TEST(LocalTracker, ConfirmsAfterTwoHitsAndFollowsATarget) {
  const RadarSite s = site();
  LocalTracker trk(s, TrackerOptions{}, 500);
  std::mt19937_64 rng(1);
  const Vec3 p0(60000, 40000, 8000), v(-200, 50, 0);
  double err2 = 0.0;
  int n = 0;
  for (int k = 0; k < 30; ++k) {
    const double t = 4.0 * k;
    const auto out = trk.scan(t, {reportOf(p0 + v * t, s, rng)});
    if (k == 0) {
      EXPECT_TRUE(out.empty());  // tentative: 2 of 3 to confirm
    }
    if (k >= 1) {
      ASSERT_EQ(out.size(), 1u) << "scan " << k;
      EXPECT_EQ(out[0].local_id, 500u);  // one track, numbered from first_id
      if (k >= 10) {
        err2 += (out[0].state.head<3>() - (p0 + v * t)).squaredNorm();
        ++n;
      }
    }
  }
  // Converted noise is about 50 m in range and 100-130 m across at 72 km: the filtered
  // position must beat a single report.
  EXPECT_LT(std::sqrt(err2 / n), 100.0);
}

TEST(LocalTracker, DeletesAfterConsecutiveMissesAndRejectsBadOptions) {
  const RadarSite s = site();
  TrackerOptions o;
  LocalTracker trk(s, o, 1);
  std::mt19937_64 rng(2);
  const Vec3 p(50000, 0, 5000);
  for (int k = 0; k < 3; ++k) trk.scan(4.0 * k, {reportOf(p, s, rng)});
  ASSERT_EQ(trk.tracks().size(), 1u);
  for (int k = 3; k < 3 + o.delete_misses - 1; ++k) trk.scan(4.0 * k, {});
  EXPECT_EQ(trk.tracks().size(), 1u);  // coasting
  trk.scan(4.0 * (2 + o.delete_misses), {});
  EXPECT_TRUE(trk.tracks().empty());
  o.confirm_hits = 4;  // more than the window of 3
  EXPECT_THROW(LocalTracker(s, o, 1), InputError);
}

TEST(LocalTracker, ClutterRarelyMakesConfirmedTracks) {
  const RadarSite s = site();
  LocalTracker trk(s, TrackerOptions{}, 1);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::size_t confirmed = 0;
  for (int k = 0; k < 50; ++k) {
    std::vector<Report> clutter;
    for (int i = 0; i < 10; ++i)
      clutter.push_back(
          {0, 0, Vec3(150000 * std::sqrt(u(rng)), 2 * kPi * u(rng) - kPi, 0.1 * u(rng))});
    confirmed += trk.scan(4.0 * k, clutter).size();
  }
  // 500 false reports over 70000 km^2. A tentative track's first gate is wide (300 m/s of
  // velocity uncertainty: ~5 km after 4 s), so a second false report falls in it with a
  // probability of about 1 % per tentative track and scan; confirmed ones then die after 5
  // misses. Measured: 16 confirmed updates (3 % of the reports); a target gets one per scan.
  EXPECT_LT(confirmed, 50u);
}

}  // namespace
}  // namespace radreg::association

namespace radreg::association {
namespace {

// Plots stamped as a beam turning in 4 s passes each of three aircraft far apart in azimuth:
// a revolution spans most of the period, and the tracks must follow with the reports at their
// own times.
TEST(LocalTracker, ARevolutionOfPlotsEachAtItsOwnTimeIsOneScan) {
  const RadarSite s{"R1", Vec3::Zero(), Vec3(50.0, 0.1 * kPi / 180, 0.1 * kPi / 180)};
  LocalTracker trk(s, TrackerOptions{}, 1);
  std::mt19937_64 rng(3);
  const std::vector<Vec3> p0 = {{50000, 50000, 8000}, {-60000, 20000, 9000}, {10000, -70000, 7000}};
  const Vec3 v(-220, 90, 0);
  double err2 = 0.0;
  int n = 0;
  for (int k = 0; k < 30; ++k) {
    std::vector<Report> plots;
    std::vector<double> times;
    for (const Vec3& p : p0) {
      double az = std::atan2(p.x(), p.y());
      if (az < 0) az += 2 * kPi;
      times.push_back(4.0 * k + 4.0 * az / (2 * kPi));
      plots.push_back(reportOf(p + v * times.back(), s, rng));
    }
    std::vector<std::size_t> index;
    const auto out = trk.revolution(plots, times, &index);
    if (k == 0) {
      EXPECT_TRUE(out.empty());
    }
    if (k < 1) continue;
    ASSERT_EQ(out.size(), 3u) << "revolution " << k;
    for (std::size_t i = 0; i < out.size(); ++i) {
      EXPECT_EQ(out[i].time_s, times[index[i]]);  // at the plot's own time
      if (k >= 10) {
        err2 += (out[i].state.head<3>() - (p0[index[i]] + v * out[i].time_s)).squaredNorm();
        ++n;
      }
    }
  }
  EXPECT_EQ(trk.tracks().size(), 3u);  // three tracks, none lost or doubled
  EXPECT_LT(std::sqrt(err2 / n), 150.0);
  EXPECT_THROW(trk.revolution({reportOf(p0[0], s, rng)}, {}), InputError);
  const std::vector<double> bad = {std::nan("")};
  EXPECT_THROW(trk.revolution({reportOf(p0[0], s, rng)}, bad), InputError);
}

}  // namespace
}  // namespace radreg::association
