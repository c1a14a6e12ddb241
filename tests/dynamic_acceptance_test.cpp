// The dynamics-aware estimator on the seed's scenarios and their manoeuvring variant, at 200
// Monte Carlo runs: it must reach the constant-velocity (posterior) Cramer-Rao bound, stay
// consistent, agree with the augmented-state Kalman filter, and show a too-small process noise;
// and on the WGS-84 network, where the targets fly level over a curved earth.
#include <gtest/gtest.h>

#include <cmath>

#include <boost/math/distributions/chi_squared.hpp>
#include <cstdio>
#include <optional>

#include "radreg/engine/dynamic_estimator.hpp"
#include "radreg/engine/statistics.hpp"
#include "radreg/sim/monte_carlo.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "radreg/sim/simulator.hpp"
#include "test_util.hpp"

namespace radreg::sim {
namespace {

MonteCarloSummary run(const char* file, EstimatorKind kind, double scale = 1.0) {
  const Scenario sc = loadScenario(test::scenarioPath(file));
  MonteCarloOptions o;
  o.runs = 200;
  o.time_series = false;
  o.estimator_kind = kind;
  o.process_noise_scale = scale;
  return runMonteCarlo(sc, o);
}

// A binomial rate's upper limit: alpha plus 3 standard errors over `runs`.
double rateLimit(double alpha, int runs) {
  return alpha + 3.0 * std::sqrt(alpha * (1 - alpha) / runs);
}

class DynamicPaper : public ::testing::TestWithParam<const char*> {};

TEST_P(DynamicPaper, ReachesTheDynamicBoundAndIsConsistent) {
  const MonteCarloSummary s = run(GetParam(), EstimatorKind::kDynamic);
  ASSERT_EQ(s.status, MonteCarloStatus::kOk) << s.briefReport();
  // As for the seed's estimator: an efficient RMS over 200 runs scatters about the bound with
  // a relative sd of 1/sqrt(400) = 5 %; the 1.20 is 4 sd above.
  for (const RadarStats& r : s.radars)
    for (int k = 0; k < kBiasDim; ++k)
      EXPECT_LE(r.components[k].rms_over_sigma, 1.20 * r.components[k].crlb_dynamic_over_sigma)
          << r.id << " " << biasComponentName(k) << " seed " << s.seed;
  EXPECT_TRUE(s.nees_interval95.contains(s.nees_mean)) << s.briefReport();
  EXPECT_EQ(s.intake.used, s.intake.received);
  ASSERT_TRUE(s.motion.enabled);
  EXPECT_LE(s.motion.flagged_rate, rateLimit(s.motion.alpha, s.runs)) << "seed " << s.seed;
  // On the 1 km baseline the motion model makes range and elevation nearly as well known as
  // on a long one (the seed's method: about 2 and 1.4 sigma there, table in docs/model.md).
  if (std::string(GetParam()).find("L1km") != std::string::npos)
    for (const RadarStats& r : s.radars) {
      EXPECT_LE(r.components[kRange].rms_over_sigma, 0.15) << r.id << " seed " << s.seed;
      EXPECT_LE(r.components[kElevation].rms_over_sigma, 0.10) << r.id << " seed " << s.seed;
    }
}

INSTANTIATE_TEST_SUITE_P(Seed, DynamicPaper,
                         ::testing::Values("paper-4.2-L1km.yaml", "paper-4.2-L2km.yaml",
                                           "paper-4.2-L3km.yaml", "paper-4.2-L5km.yaml",
                                           "paper-4.2-L10km.yaml", "paper-4.2-L15km.yaml",
                                           "paper-4.3-L1km.yaml", "paper-4.3-L2km.yaml",
                                           "paper-4.3-L3km.yaml", "paper-4.3-L5km.yaml",
                                           "paper-4.3-L10km.yaml", "paper-4.3-L15km.yaml"));

TEST(DynamicAcceptance, LevelFlightOverTheEllipsoidReachesTheBound) {
  // Great circles at constant height curve down by |v|^2 / R in the common frame (440 m over
  // 600 s); the motion model carries that as a known acceleration (docs/model.md eq. 16b).
  const MonteCarloSummary s = run("network-wgs84.yaml", EstimatorKind::kDynamic);
  ASSERT_EQ(s.status, MonteCarloStatus::kOk) << s.briefReport();
  for (const RadarStats& r : s.radars)
    for (int k = 0; k < kBiasDim; ++k) {
      if (!r.estimated[static_cast<std::size_t>(k)]) continue;  // the reference
      EXPECT_LE(r.components[k].rms_over_sigma, 1.20 * r.components[k].crlb_dynamic_over_sigma)
          << r.id << " " << biasComponentName(k) << " seed " << s.seed;
    }
  EXPECT_TRUE(s.nees_interval95.contains(s.nees_mean)) << s.briefReport();
  ASSERT_TRUE(s.motion.enabled);
  EXPECT_LE(s.motion.flagged_rate, rateLimit(s.motion.alpha, s.runs)) << "seed " << s.seed;
}

TEST(DynamicAcceptance, StraightLinesOnACurvedEarthAreInconsistent) {
  // The same estimator without the earth's centre fits straight lines to curved paths.
  const Scenario sc = loadScenario(test::scenarioPath("network-wgs84.yaml"));
  const auto model = std::make_shared<const AdditivePolarBias>();
  const VecX truth = sc.trueBias();
  constexpr int kRuns = 20;
  auto meanNees = [&](std::optional<Vec3> centre) {
    double sum = 0.0;
    int dof = 0;
    for (int k = 0; k < kRuns; ++k) {
      std::mt19937_64 rng(runSeed(sc.seed, static_cast<std::uint64_t>(k)));
      const SimulatedRun run = simulateRun(sc, *model, rng);
      DynamicOptions o;
      o.process_noise.default_mps2 = 0.0;
      o.priors = sc.priors();
      o.earth_centre_m = centre;
      DynamicEstimator est(sc.sites(), model, o);
      for (const Scan& scan : run.scans) est.addScan(scan);
      const BiasEstimate e = est.estimate();
      // Straight lines leave residuals the motion model cannot absorb: the divergence guard's
      // residual test (docs/model.md eq. 33b) reports those estimates, and applies none.
      EXPECT_EQ(e.status, centre ? SolveStatus::kObservable : SolveStatus::kDiverged)
          << "run " << k << " seed " << sc.seed;
      if (!centre) {
        for (bool a : e.applied) EXPECT_FALSE(a) << "run " << k;
      }
      std::vector<int> free;
      for (int i = 0; i < static_cast<int>(truth.size()); ++i)
        if (e.sigma[i] > 0.0) free.push_back(i);
      VecX err(static_cast<int>(free.size()));
      MatX P(err.size(), err.size());
      for (std::size_t a = 0; a < free.size(); ++a) {
        err[static_cast<int>(a)] = e.mean[free[a]] - truth[free[a]];
        for (std::size_t b = 0; b < free.size(); ++b)
          P(static_cast<int>(a), static_cast<int>(b)) = e.covariance(free[a], free[b]);
      }
      sum += nees(err, P);
      dof = static_cast<int>(free.size());
    }
    return std::pair<double, int>(sum / kRuns, dof);
  };
  const auto [level, dof] = meanNees(sc.frame()->earthCentre());
  const auto [straight, dof2] = meanNees(std::nullopt);
  ASSERT_EQ(dof, dof2);
  const boost::math::chi_squared chi(static_cast<double>(dof * kRuns));
  const double hi = boost::math::quantile(boost::math::complement(chi, 5e-4)) / kRuns;
  const double lo = boost::math::quantile(chi, 5e-4) / kRuns;
  std::printf(
      "WGS-84 network, dynamic estimator, %d runs: mean NEES %.2f in level flight, %.2f "
      "with straight lines (%d dof; interval [%.2f, %.2f])\n",
      kRuns, level, straight, dof, lo, hi);
  EXPECT_GT(level, lo);
  EXPECT_LT(level, hi);
  EXPECT_GT(straight, hi);
}

TEST(DynamicAcceptance, AskfAgreesWithinMonteCarloNoise) {
  // Same data (same seeds) through both: the mean estimates must agree within 3 standard
  // errors of a difference of two means (sqrt(2) rms / sqrt(runs), a conservative unpaired
  // bound), and the RMS within 3 sd of a difference of two RMS values (sqrt(2) * 5 %).
  for (const char* file : {"paper-4.2-L1km.yaml", "paper-4.2-L5km.yaml"}) {
    const MonteCarloSummary d = run(file, EstimatorKind::kDynamic);
    const MonteCarloSummary a = run(file, EstimatorKind::kAskf);
    EXPECT_TRUE(a.nees_interval95.contains(a.nees_mean)) << file << " " << a.briefReport();
    for (std::size_t r = 0; r < d.radars.size(); ++r)
      for (int k = 0; k < kBiasDim; ++k) {
        if (!d.radars[r].estimated[static_cast<std::size_t>(k)]) continue;
        const ComponentStats& cd = d.radars[r].components[k];
        const ComponentStats& ca = a.radars[r].components[k];
        const double se = std::sqrt(2.0) * cd.rms_error / std::sqrt(d.runs);
        EXPECT_NEAR(ca.mean_estimate, cd.mean_estimate, 3.0 * se)
            << file << " " << d.radars[r].id << " " << biasComponentName(k) << " seed " << d.seed;
        EXPECT_NEAR(ca.rms_over_sigma / cd.rms_over_sigma, 1.0,
                    3.0 * std::sqrt(2.0) / std::sqrt(2.0 * d.runs))
            << file << " " << d.radars[r].id << " " << biasComponentName(k) << " seed " << d.seed;
      }
  }
}

TEST(DynamicAcceptance, ManoeuvringTargetsWithMatchedProcessNoise) {
  const char* file = "paper-4.2-L1km-manoeuvring.yaml";
  const MonteCarloSummary d = run(file, EstimatorKind::kDynamic);
  const MonteCarloSummary p = run(file, EstimatorKind::kPseudo);
  EXPECT_TRUE(d.nees_interval95.contains(d.nees_mean)) << d.briefReport();
  EXPECT_LE(d.motion.flagged_rate, rateLimit(d.motion.alpha, d.runs)) << "seed " << d.seed;
  for (std::size_t r = 0; r < d.radars.size(); ++r)
    for (int k = 0; k < kBiasDim; ++k)
      EXPECT_LE(d.radars[r].components[k].rms_over_sigma,
                1.10 * p.radars[r].components[k].rms_over_sigma)
          << d.radars[r].id << " " << biasComponentName(k) << " seed " << d.seed;
}

TEST(DynamicAcceptance, TooSmallProcessNoiseFailsAndIsFlagged) {
  // Ten times too quiet a model: the filters trust straight lines the targets do not fly.
  // The motion-model test says so in (nearly) every run, and the divergence guard's residual
  // test (docs/model.md eq. 33b) reports those estimates diverged: none is applied.
  const MonteCarloSummary d = run("paper-4.2-L1km-manoeuvring.yaml", EstimatorKind::kDynamic, 0.1);
  EXPECT_GE(d.motion.flagged_rate, 0.95) << "seed " << d.seed;
  EXPECT_GT(d.motion.mean_chi2_over_dof, 1.5);
  const int diverged = d.final_status_counts[static_cast<std::size_t>(SolveStatus::kDiverged)];
  EXPECT_GE(diverged, 0.95 * d.runs) << d.briefReport();
  for (const auto& r : d.radars)
    for (const auto& c : r.components)
      EXPECT_LE(c.applied_fraction, 1.0 - static_cast<double>(diverged) / d.runs) << r.id;
}

}  // namespace
}  // namespace radreg::sim
