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
      Vec3 d = r.polar - polarFromEnu(run.truth[k].positions[i] - radar.position) -
               radar.bias.head<kPolarDim>();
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

namespace radreg::sim {
namespace {

TEST(TargetPath, TurnKeepsSpeedAndTurnsTheCourse) {
  TargetSpec t;
  t.position = Vec3(1e4, 2e4, 3e3);
  t.velocity = Vec3(0.0, 250.0, 5.0);         // North, climbing
  t.turns = {{10.0, 70.0, 3.0 * kDegToRad}};  // 180 deg to the right
  Vec3 p, v;
  t.nominalState(70.0, p, v);
  EXPECT_NEAR(v[kEast], 0.0, 1e-9);
  EXPECT_NEAR(v[kNorth], -250.0, 1e-9);
  EXPECT_NEAR(v[kUp], 5.0, 1e-12);
  // A right turn from North ends East of the start by the turn's diameter 2 v / w.
  const double d = 2.0 * 250.0 / (3.0 * kDegToRad);
  EXPECT_NEAR(p[kEast] - t.position[kEast], d, 1e-6);
  EXPECT_NEAR(p[kNorth] - t.position[kNorth], 250.0 * 10.0, 1e-6);
  EXPECT_NEAR(p[kUp] - t.position[kUp], 5.0 * 70.0, 1e-9);
  // The position is the integral of the velocity (central differences, mid-turn and after).
  for (double time : {35.0, 90.0}) {
    const Vec3 dp = (t.positionAt(time + 1e-3) - t.positionAt(time - 1e-3)) / 2e-3;
    t.nominalState(time, p, v);
    EXPECT_LT((dp - v).norm(), 1e-5) << time;
    EXPECT_NEAR(std::hypot(v[kEast], v[kNorth]), 250.0, 1e-9);
  }
  const ProcessNoiseProfile q = t.processNoise();
  ASSERT_EQ(q.windows.size(), 1u);
  EXPECT_NEAR(q.windows[0].sigma_mps2, 3.0 * kDegToRad * 250.0, 1e-12);  // w v
}

TEST(TargetPath, RandomAccelerationsHaveTheModelsSpread) {
  // Discrete white-noise acceleration (eq. 16): after n periods of length T the East offset
  // has variance sigma^2 T^4 sum_k (n - k - 1/2)^2 = sigma^2 T^4 (n^3 / 3 - n / 12). 2000
  // paths: the sample variance is within 3 standard errors (sqrt(2 / 2000) = 3.2 %) of it.
  TargetSpec t;
  t.velocity = Vec3(100.0, 0.0, 0.0);
  t.random_acceleration_mps2 = 0.5;
  std::mt19937_64 rng(17);
  const int n = 10;
  const double T = 4.0, sigma = 0.5;
  double sum = 0.0, sum_sq = 0.0, up = 0.0;
  const int paths = 2000;
  for (int i = 0; i < paths; ++i) {
    const TargetPath path(t, T, 100.0, rng);
    const Vec3 d = path.positionAt(n * T) - t.positionAt(n * T);
    sum += d[kEast];
    sum_sq += d[kEast] * d[kEast];
    up += std::abs(d[kUp]);
  }
  const double var = sum_sq / paths - (sum / paths) * (sum / paths);
  const double expected = sigma * sigma * std::pow(T, 4) * (n * n * n / 3.0 - n / 12.0);
  EXPECT_NEAR(var / expected, 1.0, 3.0 * std::sqrt(2.0 / paths)) << "seed 17";
  EXPECT_EQ(up, 0.0);  // horizontal only
}

}  // namespace
}  // namespace radreg::sim
