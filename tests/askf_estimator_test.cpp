#include "radreg/engine/askf_estimator.hpp"

#include <gtest/gtest.h>

#include <random>

#include "radreg/engine/error.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "radreg/sim/simulator.hpp"
#include "test_util.hpp"

namespace radreg {
namespace {

const auto kModel = std::make_shared<const AdditivePolarBias>();

TEST(AskfEstimator, AgreesWithTheDynamicEstimatorOnTheSameData) {
  // The same information by two routes: the dense joint filter and the per-target Schur
  // complements. They linearise differently (joint estimate vs each target's own), so the
  // estimates agree to a small fraction of their uncertainty, not to the last bit.
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("paper-4.2-L2km.yaml"));
  for (std::uint64_t seed : {1, 2, 3}) {
    std::mt19937_64 rng(seed);
    const auto run = sim::simulateRun(sc, *kModel, rng);
    AskfEstimator askf(sc.sites(), kModel);
    DynamicEstimator dyn(sc.sites(), kModel);
    for (const Scan& s : run.scans) {
      askf.addScan(s);
      dyn.addScan(s);
    }
    const BiasEstimate a = askf.estimate(), d = dyn.estimate();
    ASSERT_EQ(a.status, SolveStatus::kObservable);
    for (int i = 0; i < 2 * kBiasDim; ++i) {
      EXPECT_NEAR(a.mean[i], d.mean[i], 0.05 * d.sigma[i]) << i << " seed " << seed;
      EXPECT_NEAR(a.sigma[i], d.sigma[i], 0.01 * d.sigma[i]) << i << " seed " << seed;
    }
    EXPECT_EQ(askf.stateDim(), 2 * kBiasDim + 6 * static_cast<int>(sc.targets.size()));
    EXPECT_EQ(askf.intake().used, dyn.intake().used);
  }
}

TEST(AskfEstimator, ReferenceRadarStaysAtZero) {
  sim::Scenario sc = sim::loadScenario(test::scenarioPath("paper-4.2-L5km.yaml"));
  AskfOptions o;
  o.priors.resize(2);
  o.priors[0].reference = true;
  AskfEstimator askf(sc.sites(), kModel, o);
  std::mt19937_64 rng(5);
  for (const Scan& s : sim::simulateRun(sc, *kModel, rng).scans) askf.addScan(s);
  const BiasEstimate e = askf.estimate();
  for (int k = 0; k < kPolarDim; ++k) {
    EXPECT_EQ(e.mean[k], 0.0);
    EXPECT_EQ(e.sigma[k], 0.0);
    EXPECT_TRUE(std::isfinite(e.sigma[kBiasDim + k]));
  }
  o.priors[0].sigma = test::bias(1.0, 0.01, 0.01, 1e-3);
  EXPECT_THROW(AskfEstimator(sc.sites(), kModel, o), InputError);
}

TEST(AskfEstimator, CovarianceFormRunsAndCountsReports) {
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("paper-4.2-L5km.yaml"));
  AskfOptions o;
  o.form = AskfForm::kCovariance;
  AskfEstimator askf(sc.sites(), kModel, o);
  std::mt19937_64 rng(6);
  for (const Scan& s : sim::simulateRun(sc, *kModel, rng).scans) askf.addScan(s);
  const BiasEstimate e = askf.estimate();
  EXPECT_EQ(e.status, SolveStatus::kObservable);
  EXPECT_EQ(askf.intake().used, askf.intake().received);
  // Its range estimate is off by the linearisation over the diffuse common rotation
  // (docs/model.md, sec. 12.5), but within a few bound-sized errors of the truth.
  EXPECT_NEAR(e.mean[kBiasDim], 50.0, 10.0 * e.sigma[kBiasDim]);
}

}  // namespace
}  // namespace radreg
