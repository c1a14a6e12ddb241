#include "radreg/sim/simulator.hpp"

#include <gtest/gtest.h>

#include "radreg/engine/geometry.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "test_util.hpp"

namespace radreg::sim {
namespace {

const AdditivePolarBias kModel;

TEST(Simulator, RunSeedsAreDistinctAndReproducible) {
  EXPECT_EQ(runSeed(7, 3), runSeed(7, 3));
  EXPECT_NE(runSeed(7, 3), runSeed(7, 4));
  EXPECT_NE(runSeed(7, 3), runSeed(8, 3));
  EXPECT_NE(runSeed(0, 1), runSeed(1, 0));
}

TEST(Simulator, ReportsCarryBiasAndUnitNoise) {
  // The normalised residual (y - h(p) - b) / sigma of every report must be N(0, 1): with
  // n = 150 * 11 reports per radar and component, the sample mean has sd 1/sqrt(n) = 0.025 and
  // the sample variance sd sqrt(2/n) = 0.035. Accept 4 sd.
  const Scenario sc = loadScenario(test::scenarioPath("paper-4.2-L5km.yaml"));
  const std::uint64_t seed = runSeed(sc.seed, 0);
  std::mt19937_64 rng(seed);
  const SimulatedRun run = simulateRun(sc, kModel, rng);
  ASSERT_EQ(run.scans.size(), 150u);
  EXPECT_DOUBLE_EQ(run.scans.front().time_s, 4.0);
  EXPECT_DOUBLE_EQ(run.scans.back().time_s, 600.0);
  Eigen::Matrix<double, 2, 3> sum = Eigen::Matrix<double, 2, 3>::Zero(), sum2 = sum;
  int n = 0;
  for (std::size_t k = 0; k < run.scans.size(); ++k) {
    ASSERT_EQ(run.scans[k].reports.size(), 22u);
    for (std::size_t i = 0; i < run.scans[k].reports.size(); ++i) {
      const Report& r = run.scans[k].reports[i];
      const RadarSpec& radar = sc.radars[r.radar];
      EXPECT_LT(
          (run.truth[k].positions[i] - sc.targets[r.target].positionAt(run.scans[k].time_s)).norm(),
          1e-9);
      Vec3 d = r.polar - polarFromEnu(run.truth[k].positions[i] - radar.position) - radar.bias;
      d[kAzimuth] = wrapAngle(d[kAzimuth]);
      const Vec3 z = d.cwiseQuotient(radar.sigma);
      sum.row(r.radar) += z.transpose();
      sum2.row(r.radar) += z.cwiseAbs2().transpose();
      n += r.radar == 0 ? 1 : 0;
    }
  }
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) {
      const double mean = sum(r, c) / n;
      const double var = sum2(r, c) / n - mean * mean;
      EXPECT_NEAR(mean, 0.0, 4.0 / std::sqrt(n))
          << "radar " << r << " comp " << c << " seed " << seed;
      EXPECT_NEAR(var, 1.0, 4.0 * std::sqrt(2.0 / n))
          << "radar " << r << " comp " << c << " seed " << seed;
    }
}

TEST(Simulator, SameSeedSameData) {
  const Scenario sc = loadScenario(test::scenarioPath("paper-4.3-L1km.yaml"));
  std::mt19937_64 a(runSeed(1, 9)), b(runSeed(1, 9));
  const SimulatedRun ra = simulateRun(sc, kModel, a), rb = simulateRun(sc, kModel, b);
  for (std::size_t k = 0; k < ra.scans.size(); ++k)
    for (std::size_t i = 0; i < ra.scans[k].reports.size(); ++i)
      ASSERT_EQ(ra.scans[k].reports[i].polar, rb.scans[k].reports[i].polar);
}

}  // namespace
}  // namespace radreg::sim
