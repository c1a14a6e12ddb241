#include "radreg/sim/monte_carlo.hpp"

#include <gtest/gtest.h>

#include "radreg/engine/error.hpp"
#include "radreg/engine/statistics.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "test_util.hpp"

namespace radreg::sim {
namespace {

Scenario load(const std::string& name) { return loadScenario(test::scenarioPath(name)); }

TEST(MonteCarlo, SameNumbersForOneAndTwoThreads) {
  const Scenario sc = load("paper-4.2-L2km.yaml");
  MonteCarloOptions o;
  o.runs = 40;
  o.threads = 1;
  const MonteCarloSummary a = runMonteCarlo(sc, o);
  o.threads = 2;
  const MonteCarloSummary b = runMonteCarlo(sc, o);
  EXPECT_EQ(a.nees_mean, b.nees_mean);
  for (std::size_t r = 0; r < a.radars.size(); ++r)
    for (int k = 0; k < kBiasDim; ++k) {
      EXPECT_EQ(a.radars[r].components[k].mean_estimate, b.radars[r].components[k].mean_estimate);
      EXPECT_EQ(a.radars[r].components[k].rms_error, b.radars[r].components[k].rms_error);
    }
  EXPECT_TRUE(a.rms_over_sigma_series.cwiseEqual(b.rms_over_sigma_series).count() +
                  a.rms_over_sigma_series.array().isNaN().count() ==
              a.rms_over_sigma_series.size());
}

TEST(MonteCarlo, NeesIsConsistentAtTheFixedSeed) {
  // The mean NEES over 200 runs of a consistent estimator lies in its 95 % chi-square interval
  // (eq. 12) with probability 0.95. Fixed seed, printed on failure.
  const Scenario sc = load("paper-4.2-L5km.yaml");
  MonteCarloOptions o;
  o.runs = 200;
  o.seed = 20261214;
  o.time_series = false;
  const MonteCarloSummary s = runMonteCarlo(sc, o);
  ASSERT_EQ(s.nees_runs, 200);
  EXPECT_TRUE(s.nees_interval95.contains(s.nees_mean))
      << s.briefReport() << " (seed " << *o.seed << ")";
}

TEST(MonteCarlo, SeedLiteralRecipeIsOverconfidentOnShortBaselines) {
  // Pitfall 1: with the Jacobian at the raw report the 1 km range bias is off by many bounds,
  // and the NEES is far outside its interval.
  const Scenario sc = load("paper-4.2-L1km.yaml");
  MonteCarloOptions o;
  o.runs = 100;
  o.time_series = false;
  o.estimator = PairwiseOptions::seedLiteral();
  const MonteCarloSummary s = runMonteCarlo(sc, o);
  EXPECT_GT(s.nees_mean, s.nees_interval95.hi) << s.briefReport();
  EXPECT_GT(s.radars[1].components[kRange].rms_over_sigma,
            3.0 * s.radars[1].components[kRange].crlb_over_sigma);
}

TEST(MonteCarlo, CoLocatedRadarsRunToAnUnobservableReport) {
  Scenario sc = load("paper-4.2-L5km.yaml");
  sc.radars[0].position = sc.radars[1].position;
  MonteCarloOptions o;
  o.runs = 5;
  const MonteCarloSummary s = runMonteCarlo(sc, o);
  EXPECT_EQ(s.status, MonteCarloStatus::kUnobservable);
  EXPECT_EQ(s.nees_runs, 0);
  for (const RadarStats& r : s.radars) {
    for (const ComponentStats& c : r.components) EXPECT_EQ(c.applied_fraction, 0.0);
    EXPECT_DOUBLE_EQ(r.position_rms_compensated_m, r.position_rms_raw_m);  // nothing applied
  }
}

TEST(MonteCarlo, BadOptionsAreInputErrors) {
  const Scenario sc = load("paper-4.2-L5km.yaml");
  MonteCarloOptions o;
  o.runs = 0;
  EXPECT_THROW(runMonteCarlo(sc, o), InputError);
  o.runs = 1;
  o.threads = -2;
  EXPECT_THROW(runMonteCarlo(sc, o), InputError);
  Scenario three = sc;
  three.radars.push_back(three.radars[0]);
  three.radars.back().id = "R3";
  MonteCarloOptions pairwise;
  pairwise.fusion = Fusion::kPairwise;
  EXPECT_THROW(runMonteCarlo(three, pairwise), InputError);  // pairwise needs exactly 2
  Scenario one = sc;
  one.radars.resize(1);
  EXPECT_THROW(runMonteCarlo(one, MonteCarloOptions{}), InputError);
  EXPECT_THROW(parseFusion("sideways"), InputError);
}

TEST(MonteCarlo, DegenerateGeometryIsRejectedCountedAndNeverApplied) {
  // Targets at R1's zenith, on R1's site and straight below R2: their reports of that radar
  // are outside the model (checkReport) and the other radar's become unpaired. With them the
  // estimate stays as it is without them: consistent, and no worse than raw for R1 (whose
  // true bias is zero, so any correction applied to it would be wrong).
  const Scenario sc = load("degenerate-geometry-L5km.yaml");
  MonteCarloOptions o;
  o.runs = 200;
  const MonteCarloSummary s = runMonteCarlo(sc, o);
  const std::int64_t per_radar = 3LL * sc.numScans() * o.runs;
  EXPECT_EQ(s.intake.rejected_geometry + s.intake.rejected_invalid, per_radar) << "seed 7";
  EXPECT_EQ(s.intake.rejected_unpaired, per_radar);
  EXPECT_GT(s.intake.rejected_geometry, 0);
  const Interval in95 = meanNeesInterval(s.nees_dof, s.nees_runs);
  EXPECT_TRUE(in95.contains(s.nees_mean)) << s.nees_mean << " seed 7";
  // R1: applied only when significant (false alarms at the rule's level), so within 1 % of raw.
  EXPECT_LE(s.radars[0].position_rms_compensated_m, 1.01 * s.radars[0].position_rms_raw_m);
  EXPECT_LT(s.radars[1].position_rms_compensated_m, s.radars[1].position_rms_raw_m);
  for (const RadarStats& r : s.radars)
    for (const ComponentStats& c : r.components)
      EXPECT_LT(std::abs(c.mean_estimate - c.truth), 3.0 * c.rms_error + 1e-12);
}

TEST(MonteCarlo, OneWarningPerSite) {
  Scenario sc = load("paper-4.2-L5km.yaml");
  sc.duration_s = 8.0;
  for (int i = 0; i < 4; ++i) {  // R1 and four more within a metre of it
    RadarSpec r = sc.radars[0];
    r.id = std::string("C").append(std::to_string(i));
    r.position += Vec3(0.2 * i, 0.1, 0.0);
    sc.radars.push_back(r);
  }
  MonteCarloOptions o;
  o.runs = 1;
  const MonteCarloSummary s = runMonteCarlo(sc, o);
  int same_site = 0;
  for (const std::string& w : s.warnings)
    if (w.find("same site") != std::string::npos) {
      ++same_site;
      EXPECT_EQ(w.rfind("R1, C0, C1, C2 and C3 are at the same site", 0), 0u) << w;
    }
  EXPECT_EQ(same_site, 1);
}

}  // namespace
}  // namespace radreg::sim

namespace radreg::sim {
namespace {

TEST(MonteCarlo, AWindowFollowsADriftingBiasAndEverythingElseCannot) {
  // R2's azimuth bias ramps by 0.5 deg/h for an hour. Everything counting, the estimate is
  // the hour's average, a quarter of a degree behind, and its NEES says it cannot follow.
  // With --window-s 600 the estimate holds the last 5-10 minutes: its error is within 3 of its
  // own sigmas (mean over the runs) plus the lag of data up to 600 s old, rate x 300 s.
  const Scenario sc = load("paper-4.2-L5km-drift.yaml");
  MonteCarloOptions o;
  o.runs = 20;
  o.seed = 20261217;
  o.time_series = false;
  const MonteCarloSummary all = runMonteCarlo(sc, o);
  o.window_s = 600.0;
  const MonteCarloSummary win = runMonteCarlo(sc, o);
  const double sigma = sc.radars[1].sigma[kAzimuth];
  const double lag = sc.radars[1].bias_drift[kAzimuth] * 300.0;
  const ComponentStats& a = all.radars[1].components[kAzimuth];
  const ComponentStats& w = win.radars[1].components[kAzimuth];
  SCOPED_TRACE("seed " + std::to_string(*o.seed));
  EXPECT_GT(all.nees_mean, all.nees_interval95.hi) << all.briefReport();
  EXPECT_GT(a.rms_error, 3.0 * a.mean_sigma_over_sigma * sigma + lag);
  EXPECT_LT(w.rms_error, 3.0 * w.mean_sigma_over_sigma * sigma + lag)
      << "RMS " << w.rms_error * kRadToDeg << " deg, sigma "
      << w.mean_sigma_over_sigma * sigma * kRadToDeg << " deg, lag " << lag * kRadToDeg;
  // The shorter memory shows in the sigma.
  EXPECT_GT(w.mean_sigma_over_sigma, a.mean_sigma_over_sigma);
}

}  // namespace
}  // namespace radreg::sim
