// One radar's plots in antenna revolutions (association/revolution.hpp): per-plot stamps split
// where the beam passes north or cannot have turned, scan stamps told apart by the spread of
// one time's azimuths, north markers, and the splitter's state.
#include "radreg/association/revolution.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "radreg/association/local_track.hpp"
#include "radreg/engine/error.hpp"

namespace radreg::association {
namespace {

constexpr double kRad = kPi / 180.0;

Report plotAt(double azimuth_deg) { return {0, 0, Vec3(50000.0, azimuth_deg * kRad, 0.05)}; }

// Adds one plot at `time_s` and `azimuth_deg`; returns the revolutions it completed.
std::vector<Revolution> add(RevolutionSplitter& s, double time_s, double azimuth_deg) {
  std::vector<Revolution> done;
  const std::vector<Report> one = {plotAt(azimuth_deg)};
  s.add(time_s, one, {}, done);
  return done;
}

TEST(RevolutionSplitter, PlotsStampedAsTheBeamPassedSplitWhereTheAzimuthPassesNorth) {
  RevolutionSplitter s;
  const double period = 4.0;
  std::vector<Revolution> all;
  for (int turn = 0; turn < 3; ++turn)
    for (double az : {10.0, 95.0, 180.0, 270.0, 355.0}) {
      const double t = 100.0 + turn * period + az / 360.0 * period;
      for (Revolution& r : add(s, t, az - 360.0 * (turn % 2)))  // any turn of the azimuth
        all.push_back(std::move(r));
    }
  EXPECT_EQ(s.stamps(), TimeStamps::kUnknown);  // nothing said it stamps scans
  ASSERT_EQ(all.size(), 2u);
  EXPECT_NEAR(s.openSince(), 100.0 + 2 * period + 10.0 / 360.0 * period, 1e-12);
  for (const Revolution& r : all) {
    ASSERT_EQ(r.reports.size(), 5u);
    EXPECT_FALSE(r.one_time);
    EXPECT_EQ(r.labels, std::vector<std::uint64_t>(5, kNoLabel));
  }
  s.close(all);
  EXPECT_EQ(all.size(), 3u);
  EXPECT_EQ(s.openSince(), std::numeric_limits<double>::infinity());
}

TEST(RevolutionSplitter, APlotTheBeamCouldNotHaveReachedInItsTurnStartsANewOne) {
  // One aircraft seen once a turn at nearly the same azimuth: each plot is a revolution (the
  // beam turned a whole turn, not 0.2 deg in 4 s).
  RevolutionSplitter s;
  std::vector<Revolution> done;
  for (int k = 0; k < 4; ++k)
    for (Revolution& r : add(s, 4.0 * k, 45.0 + 0.2 * (k % 2 ? 1 : -1))) done.push_back(r);
  EXPECT_EQ(done.size(), 3u);
  // A plot a little behind, a few ms later, is the same dwell; far behind is the next turn.
  RevolutionSplitter t;
  EXPECT_TRUE(add(t, 10.0, 120.0).empty());
  EXPECT_TRUE(add(t, 10.01, 119.0).empty());
  EXPECT_EQ(add(t, 10.02, 100.0).size(), 1u);
  // Faster than the fastest antenna (0.5 s a turn): the next turn too.
  RevolutionSplitter f;
  EXPECT_TRUE(add(f, 10.0, 10.0).empty());
  EXPECT_EQ(add(f, 10.01, 200.0).size(), 1u);
}

TEST(RevolutionSplitter, ATimeWhosePlotsSpreadInAzimuthIsAScanAndSoIsEveryTimeAfter) {
  RevolutionSplitter s;
  std::vector<Revolution> done;
  EXPECT_TRUE(add(s, 1.0, 30.0).empty());  // alone, it may be a plot of a turning beam
  const std::vector<Report> scan = {plotAt(10.0), plotAt(200.0), plotAt(300.0)};
  const std::vector<std::uint64_t> labels = {7, 8, 9};
  s.add(4.0, scan, labels, done);
  EXPECT_EQ(s.stamps(), TimeStamps::kPerScan);
  ASSERT_EQ(done.size(), 2u);  // what was held, then the scan
  EXPECT_EQ(done[0].reports.size(), 1u);
  EXPECT_TRUE(done[1].one_time);
  EXPECT_EQ(done[1].labels, labels);
  EXPECT_EQ(done[1].times, std::vector<double>(3, 4.0));
  done.clear();
  EXPECT_EQ(add(s, 8.0, 31.0).size(), 1u);  // a scan of one plot is a revolution too
  // Plots of one dwell share a time without spreading: still per plot.
  RevolutionSplitter p;
  const std::vector<Report> dwell = {plotAt(100.0), plotAt(101.5)};
  p.add(2.0, dwell, {}, done);
  EXPECT_EQ(p.stamps(), TimeStamps::kUnknown);
}

TEST(RevolutionSplitter, ANorthMarkerEndsTheRevolution) {
  RevolutionSplitter s(RevolutionOptions{}, TimeStamps::kPerPlot);
  std::vector<Revolution> done;
  add(s, 1.0, 100.0);
  add(s, 2.0, 190.0);
  s.north(done);
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0].times, (std::vector<double>{1.0, 2.0}));
  s.north(done);  // nothing open: nothing to end
  EXPECT_EQ(done.size(), 1u);
  // Told it stamps plots, a spread time does not make it a scan.
  s.add(3.0, std::vector<Report>{plotAt(0.0), plotAt(180.0)}, {}, done);
  EXPECT_EQ(s.stamps(), TimeStamps::kPerPlot);
}

TEST(RevolutionSplitter, ARevolutionOpenLongerThanTheSlowestTurnEnds) {
  RevolutionSplitter s;  // max_period_s 15
  std::vector<Revolution> done;
  add(s, 100.0, 10.0);
  add(s, 101.0, 100.0);
  EXPECT_EQ(s.openSize(), 2u);
  s.expire(114.9, done);  // within the slowest turn of its first plot: still open
  EXPECT_TRUE(done.empty());
  s.expire(115.1, done);  // the radar fell silent
  ASSERT_EQ(done.size(), 1u);
  EXPECT_EQ(done[0].reports.size(), 2u);
  EXPECT_EQ(s.openSize(), 0u);
  s.expire(1000.0, done);  // nothing open
  EXPECT_EQ(done.size(), 1u);
}

TEST(RevolutionSplitter, ItsStateRestoresAndBadOptionsAreRefusedByName) {
  RevolutionSplitter s;
  add(s, 1.0, 100.0);
  add(s, 2.0, 190.0);
  RevolutionSplitter r;
  r.restore(s.state());
  std::vector<Revolution> a, b;
  add(s, 3.9, 5.0);
  add(r, 3.9, 5.0);
  s.close(a);
  r.close(b);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(a[0].times, b[0].times);
  RevolutionSplitter::State bad = s.state();
  bad.open.times = {2.0, 1.0};
  bad.open.reports.resize(2);
  bad.open.labels.resize(2);
  EXPECT_THROW(r.restore(bad), InputError);
  auto refused = [](RevolutionOptions o, const std::string& field) {
    try {
      RevolutionSplitter x(o);
      ADD_FAILURE() << field << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
    }
  };
  RevolutionOptions o;
  o.max_period_s = 0.1;
  refused(o, "revolution.max_period_s");
  o = {};
  o.min_period_s = -1.0;
  refused(o, "revolution.min_period_s");
  o = {};
  o.slack_deg = 95.0;
  refused(o, "revolution.slack_deg");
  o = {};
  o.scan_spread_deg = 0.0;
  refused(o, "revolution.scan_spread_deg");
  EXPECT_THROW((void)timeStampsFromString("often", "time_stamps"), InputError);
  EXPECT_EQ(timeStampsFromString("plot", "x"), TimeStamps::kPerPlot);
}

}  // namespace
}  // namespace radreg::association
