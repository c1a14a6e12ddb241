// Reports each stamped at its own time (when the antenna's beam passed the target, as real
// surveillance radars stamp their plots), from a generator written apart from sim/: three
// radars turning at their own periods and phases, twelve aircraft on straight lines, positions
// taken at each plot's own time. Through the same data path as `radreg register` (a recorded
// feed, the options resolved from what the data carry), for pseudo-measurements and the dynamic
// estimator, with the aircraft labelled and with the association estimated.
//
// Over kRuns runs with fixed seeds (printed on failure), per bias component:
// - honest sigmas: the RMS of (estimate - truth) / sigma lies in 0.7-1.4. Its square is
//   chi-square with kRuns dof over kRuns when the sigma is right; with 60 runs, each end of that
//   window is beyond the 1e-4 tail;
// - near the bound: the RMS of (estimate - truth) / bound is at most 1.3, the bound being
//   radreg's Cramer-Rao bound of the run's own plots (engine/bounds.hpp): the dynamic bound
//   for the dynamic estimator, and for pseudo-measurements the static bound of the target-scans
//   the plots make when each radar's latest plot of an aircraft is paired with the next plot of
//   another radar (the information the time-aligned reports would hold if alignment were
//   free). 1.3^2 = 1.69 lies beyond the 1e-4 tail of chi-square(60) / 60.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "plot_times_generator.hpp"
#include "radreg/engine/bounds.hpp"
#include "radreg/pipeline/asterix.hpp"
#include "radreg/pipeline/asterix_recording.hpp"
#include "radreg/pipeline/feed.hpp"
#include "radreg/pipeline/registration.hpp"

namespace radreg::pipeline {
namespace {

using namespace plot_times;

constexpr int kRuns = 60;
constexpr std::uint64_t kSeed = 20261224;
constexpr double kDuration = 400.0;
constexpr double kDetection = 0.9;

// ---- Bounds: radreg's, on this run's plots -----------------------------------------------

std::vector<RadarSite> sites() {
  std::vector<RadarSite> s;
  for (const Radar& r : kRadars) s.push_back({r.id, r.site, r.sigma});
  return s;
}

// The range, azimuth and elevation of every radar in the generator's order, from radreg's
// bias vector layout.
std::vector<int> offsetIndices() {
  std::vector<int> idx;
  for (int r = 0; r < static_cast<int>(kRadars.size()); ++r)
    for (int c = 0; c < 3; ++c) idx.push_back(biasOffset(r) + c);
  return idx;
}

Eigen::VectorXd boundOf(const BiasInformation& info) {
  const std::vector<int> idx = offsetIndices();
  const int n = static_cast<int>(idx.size());
  Eigen::MatrixXd Y(n, n);
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b) Y(a, b) = info.Y(idx[a], idx[b]);
  return Y.inverse().diagonal().cwiseSqrt();
}

Eigen::VectorXd dynamicBound(const std::vector<Plot>& plots, int aircraft) {
  std::vector<TruthTrack> tracks(static_cast<std::size_t>(aircraft));
  for (const Plot& p : plots)
    tracks[static_cast<std::size_t>(p.aircraft)].samples.push_back(
        {p.radar, p.time_s, p.truth, 1.0, 0.0, Eigen::Vector3d::Zero(), 0.0});
  return boundOf(dynamicCrlbInformation(sites(), tracks, AdditivePolarBias()));
}

// Target-scans as a front end pairs them: per aircraft, each radar's latest unused plot waits
// for a plot of another radar; that plot and every waiting one are one target-scan.
Eigen::VectorXd staticBound(const std::vector<Plot>& plots, int aircraft) {
  std::vector<TruthTrack> tracks(static_cast<std::size_t>(aircraft));
  std::vector<std::vector<const Plot*>> waiting(static_cast<std::size_t>(aircraft),
                                                std::vector<const Plot*>(kRadars.size(), nullptr));
  int scan = 0;
  for (const Plot& p : plots) {
    auto& w = waiting[static_cast<std::size_t>(p.aircraft)];
    std::vector<const Plot*> partners;
    for (std::size_t r = 0; r < w.size(); ++r)
      if (w[r] && static_cast<int>(r) != p.radar && p.time_s - w[r]->time_s <= 15.0)
        partners.push_back(w[r]);
    if (partners.empty()) {
      w[static_cast<std::size_t>(p.radar)] = &p;
      continue;
    }
    partners.push_back(&p);
    const double key = ++scan;  // samples sharing a time are one target-scan
    for (const Plot* q : partners)
      tracks[static_cast<std::size_t>(p.aircraft)].samples.push_back({q->radar, key, q->truth});
    for (auto& slot : w) slot = nullptr;
  }
  return boundOf(staticCrlbInformation(sites(), tracks, AdditivePolarBias()));
}

// ---- The study ---------------------------------------------------------------------------

struct Study {
  Eigen::VectorXd sq_z, sq_bound;  // sums over runs of (error / sigma)^2 and (error / bound)^2
  int runs = 0;
};

Study study(EstimatorKind kind, bool labelled) {
  Network net;
  net.sites = sites();
  RegistrationOptions ro;
  ro.pipeline.estimator.kind = kind;
  const auto model = std::make_shared<const AdditivePolarBias>();
  const std::vector<int> idx = offsetIndices();
  const int n = static_cast<int>(idx.size());
  Eigen::VectorXd truth(n);
  for (int r = 0; r < static_cast<int>(kRadars.size()); ++r)
    truth.segment<3>(3 * r) = kRadars[static_cast<std::size_t>(r)].bias;
  Study st;
  st.sq_z = st.sq_bound = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < kRuns; ++k) {
    const std::uint64_t seed = kSeed + static_cast<std::uint64_t>(k);
    std::mt19937_64 rng(seed);
    const std::vector<Aircraft> aircraft = drawAircraft(rng);
    const std::vector<Plot> plots = generate(aircraft, rng, kDuration, kDetection);
    std::vector<RadarScan> scans;
    for (const Plot& p : plots) {
      RadarScan s;
      s.time_s = p.time_s;
      s.radar = p.radar;
      s.reports.push_back({p.radar, 0, p.measured});
      if (labelled) s.labels.push_back(static_cast<std::uint64_t>(p.aircraft));
      scans.push_back(std::move(s));
    }
    const bool together = scansTogether(scans);
    RecordedFeed feed(std::move(scans), {}, labelled);
    Registration reg(net, model, ro);
    reg.run(feed, together);
    reg.pipeline().finish();
    const BiasEstimate e = reg.pipeline().estimate();
    EXPECT_EQ(e.status, SolveStatus::kObservable) << "run " << k << " seed " << seed;
    if (e.status != SolveStatus::kObservable) continue;
    const Eigen::VectorXd bound = kind == EstimatorKind::kDynamic
                                      ? dynamicBound(plots, static_cast<int>(aircraft.size()))
                                      : staticBound(plots, static_cast<int>(aircraft.size()));
    for (int a = 0; a < n; ++a) {
      const double err = e.mean[idx[a]] - truth[a];
      st.sq_z[a] += err * err / (e.sigma[idx[a]] * e.sigma[idx[a]]);
      st.sq_bound[a] += err * err / (bound[a] * bound[a]);
    }
    ++st.runs;
  }
  return st;
}

void expectHonestAndNearTheBound(const Study& st, const char* what) {
  ASSERT_EQ(st.runs, kRuns) << what;
  const char* names[] = {"range", "azimuth", "elevation"};
  for (int a = 0; a < st.sq_z.size(); ++a) {
    const double rms_z = std::sqrt(st.sq_z[a] / st.runs);
    const double rms_b = std::sqrt(st.sq_bound[a] / st.runs);
    const std::string c = std::string(what) + ": radar " + kRadars[a / 3].id + " " + names[a % 3] +
                          " (seeds " + std::to_string(kSeed) + " + 0.." +
                          std::to_string(kRuns - 1) + ")";
    std::printf("%s rms_z %.3f rms_b %.3f\n", c.c_str(), rms_z, rms_b);
    EXPECT_GE(rms_z, 0.7) << c;
    EXPECT_LE(rms_z, 1.4) << c;
    EXPECT_LE(rms_b, 1.3) << c << ": RMS error / bound " << rms_b;
  }
}

TEST(PlotTimesAcceptance, PseudoMeasurementsOnLabelledPlots) {
  expectHonestAndNearTheBound(study(EstimatorKind::kPseudo, true), "pseudo, labels");
}

TEST(PlotTimesAcceptance, PseudoMeasurementsWithEstimatedAssociation) {
  expectHonestAndNearTheBound(study(EstimatorKind::kPseudo, false), "pseudo, estimated");
}

TEST(PlotTimesAcceptance, DynamicEstimatorOnLabelledPlots) {
  expectHonestAndNearTheBound(study(EstimatorKind::kDynamic, true), "dynamic, labels");
}

TEST(PlotTimesAcceptance, DynamicEstimatorWithEstimatedAssociation) {
  expectHonestAndNearTheBound(study(EstimatorKind::kDynamic, false), "dynamic, estimated");
}

// The same plots as an ASTERIX recording, as a radar sends them: CAT048 plots with their own
// times of day and no Mode S address, and CAT034 north markers at every pass through north.
// `register --asterix` takes it through the local trackers and the estimated association: every
// plot and marker is used, and the estimate is observable and near the truth.
TEST(PlotTimesAcceptance, AnAsterixRecordingOfUnaddressedPlotsAndNorthMarkersRegisters) {
  std::mt19937_64 rng(kSeed);
  const std::vector<Aircraft> aircraft = drawAircraft(rng);
  const std::vector<Plot> plots = generate(aircraft, rng, kDuration, kDetection);
  const double midnight = 36000.0;  // the recording starts at 10:00 UTC
  std::vector<asterix::Cat048Plot> cat048;
  for (const Plot& p : plots) {
    asterix::Cat048Plot a;
    a.sac = 1;
    a.sic = static_cast<std::uint8_t>(10 + p.radar);
    a.time_of_day_s = midnight + p.time_s;
    a.type = 2;  // single SSR detection
    a.range_m = p.measured[0];
    a.azimuth_rad = std::fmod(p.measured[1] + 2.0 * kPiHere, 2.0 * kPiHere);
    // The 3-D height the radar derives from its (biased) elevation, flat frame.
    a.height_m = kRadars[static_cast<std::size_t>(p.radar)].site.z() +
                 p.measured[0] * std::sin(p.measured[2]);
    cat048.push_back(a);
  }
  std::vector<asterix::ServiceMessage> cat034;
  int markers = 0;
  for (int r = 0; r < static_cast<int>(kRadars.size()); ++r)
    for (double t0 = kRadars[static_cast<std::size_t>(r)].phase_s; t0 < kDuration;
         t0 += kRadars[static_cast<std::size_t>(r)].period_s) {
      asterix::ServiceMessage m;
      m.sac = 1;
      m.sic = static_cast<std::uint8_t>(10 + r);
      m.type = 1;
      m.time_of_day_s = midnight + t0;
      m.rotation_period_s = kRadars[static_cast<std::size_t>(r)].period_s;
      cat034.push_back(m);
      ++markers;
    }
  // The service messages, then the plots: a recording read whole is put in time order.
  std::vector<std::uint8_t> bytes;
  auto append = [&](const std::vector<std::uint8_t>& b) {
    bytes.insert(bytes.end(), b.begin(), b.end());
  };
  append(asterix::encodeCat034(cat034));
  append(asterix::encodeCat048(cat048));
  std::vector<AsterixSource> sources;
  for (int r = 0; r < static_cast<int>(kRadars.size()); ++r)
    sources.push_back({1, static_cast<std::uint8_t>(10 + r)});
  std::istringstream in(std::string(bytes.begin(), bytes.end()));
  Recording rec = readRecording(in, "plots.ast", sites(), sources, nullptr);
  EXPECT_EQ(rec.counts.plots_used, static_cast<std::int64_t>(plots.size()));
  EXPECT_EQ(rec.counts.north_markers, markers);
  EXPECT_FALSE(rec.labelled);
  Network net;
  net.sites = sites();
  Registration reg(net, std::make_shared<const AdditivePolarBias>(), RegistrationOptions{});
  RecordedFeed feed(std::move(rec.scans), {}, false, std::move(rec.north));
  reg.run(feed, false);
  reg.pipeline().finish();
  EXPECT_EQ(reg.pipeline().counts().north_markers, markers);
  EXPECT_EQ(reg.pipeline().counts().rejected_out_of_order_markers, 0);
  EXPECT_EQ(reg.pipeline().counts().received, static_cast<std::int64_t>(plots.size()));
  EXPECT_GT(reg.pipeline().frontEnd()->counts().used, static_cast<std::int64_t>(plots.size()) / 2);
  const BiasEstimate e = reg.pipeline().estimate();
  ASSERT_EQ(e.status, SolveStatus::kObservable);
  const std::vector<int> idx = offsetIndices();
  for (std::size_t a = 0; a < idx.size(); ++a) {
    const double truth = kRadars[a / 3].bias[static_cast<int>(a % 3)];
    EXPECT_LT(std::abs(e.mean[idx[a]] - truth), 5.0 * e.sigma[idx[a]]) << "component " << a;
  }
}

}  // namespace
}  // namespace radreg::pipeline
