#include "radreg/engine/network_estimator.hpp"

#include <gtest/gtest.h>

#include "radreg/engine/error.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "radreg/sim/simulator.hpp"
#include "test_util.hpp"

namespace radreg {
namespace {

const auto kModel = std::make_shared<const AdditivePolarBias>();

TEST(NetworkEstimator, TwoRadarExactFusionEqualsThePairwiseEstimator) {
  // For two radars the Schur complement is the pseudo-measurement (eq. 13 = eq. 6), so the
  // network path and the seed's path must give the same estimate on the same data.
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("paper-4.2-L3km.yaml"));
  std::mt19937_64 rng(4);
  const sim::SimulatedRun run = sim::simulateRun(sc, *kModel, rng);
  PairwiseEstimator pair(sc.sites(), {0, 1}, kModel);
  NetworkOptions every_scan;  // the pairwise estimator re-solves after every scan too
  every_scan.relinearize_growth = 0.0;
  NetworkEstimator net(sc.sites(), kModel, std::make_shared<const ExactFusion>(), every_scan);
  for (const Scan& s : run.scans) {
    pair.addScan(s);
    net.addScan(s);
  }
  const BiasEstimate a = pair.estimate(), b = net.estimate();
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(a.mean[i], b.mean[i], 1e-6 * a.sigma[i]) << i;
    EXPECT_NEAR(a.sigma[i], b.sigma[i], 1e-6 * a.sigma[i]) << i;
  }
  EXPECT_EQ(net.intake().used, pair.intake().used);
}

TEST(NetworkEstimator, ReferenceRadarIsFixedAndPriorsAreValidated) {
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("network-4-short-reference.yaml"));
  NetworkOptions o;
  o.priors = sc.priors();
  ASSERT_TRUE(o.priors[0].reference);
  NetworkEstimator net(sc.sites(), kModel, std::make_shared<const ExactFusion>(), o);
  std::mt19937_64 rng(4);
  const sim::SimulatedRun run = sim::simulateRun(sc, *kModel, rng);
  for (const Scan& s : run.scans) net.addScan(s);
  const BiasEstimate e = net.estimate();
  EXPECT_EQ(e.status, SolveStatus::kObservable);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(e.mean[k], 0.0);
    EXPECT_EQ(e.sigma[k], 0.0);
    EXPECT_FALSE(e.applied[k]);
    // With the gauge fixed the others' absolute biases are seen to a small part of sigma.
    for (int r = 1; r < 4; ++r) EXPECT_LT(e.sigma[3 * r + k], 0.1 * sc.radars[r].sigma[k]);
  }

  NetworkOptions both;
  both.priors.resize(4);
  both.priors[2].reference = true;
  both.priors[2].sigma = Vec3(10, 0.001, 0.001);
  try {
    NetworkEstimator bad(sc.sites(), kModel, std::make_shared<const ExactFusion>(), both);
    FAIL();
  } catch (const InputError& err) {
    EXPECT_EQ(err.field(), "radars[2]");
    EXPECT_NE(std::string(err.what()).find("cannot also have prior_sigma"), std::string::npos);
  }
  NetworkOptions negative;
  negative.priors.resize(4);
  negative.priors[1].sigma = Vec3(10, -0.001, 0.001);
  EXPECT_THROW(
      NetworkEstimator(sc.sites(), kModel, std::make_shared<const ExactFusion>(), negative),
      InputError);
}

TEST(NetworkEstimator, GroupingCountsEveryReport) {
  const Vec3 sigma(50, 0.005, 0.005);
  std::vector<RadarSite> sites = {
      {"A", Vec3(0, 0, 0), sigma}, {"B", Vec3(9000, 0, 0), sigma}, {"C", Vec3(0, 9000, 0), sigma}};
  const Vec3 y(60000, 0.4, 0.05);
  Scan scan;
  scan.reports = {{0, 1, y},
                  {1, 1, y},
                  {2, 1, y},  // a clique of three
                  {0, 2, y},  // alone: unpaired
                  {1, 3, y},  // alone but cooperative: used
                  {0, 4, y},
                  {0, 4, y},
                  {2, 4, y},                   // radar A twice: duplicate
                  {5, 1, y},                   // unknown radar
                  {1, 6, Vec3(0, 0.1, 0.1)}};  // zero range: invalid
  scan.references = {{3, Vec3(30000, 50000, 4000), 30.0}};
  IntakeCounts c;
  GroupingBuffer order;
  const auto ts = groupTargetScans(scan, sites.size(), c, order);
  ASSERT_EQ(ts.size(), 2u);
  EXPECT_EQ(ts.reportsOf(0).size(), 3u);
  EXPECT_TRUE(ts.references[1].has_value());
  EXPECT_EQ(c.used, 4);
  EXPECT_EQ(c.rejected_unpaired, 1);
  EXPECT_EQ(c.rejected_duplicate, 3);
  EXPECT_EQ(c.rejected_unknown_radar, 1);
  EXPECT_EQ(c.rejected_invalid, 1);
  EXPECT_EQ(c.used + c.rejected(), c.received);
}

TEST(NetworkEstimator, NaiveFusionOverCountsCliques) {
  // Three radars seeing one target: all three pairs as independent carry more information
  // than the exact clique (eq. 13); the excess is what makes the naive path over-confident.
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("network-4.yaml"));
  std::mt19937_64 rng(8);
  const sim::SimulatedRun run = sim::simulateRun(sc, *kModel, rng);
  NetworkEstimator exact(sc.sites(), kModel, std::make_shared<const ExactFusion>());
  NetworkEstimator naive(sc.sites(), kModel, std::make_shared<const NaivePairsFusion>());
  for (const Scan& s : run.scans) {
    exact.addScan(s);
    naive.addScan(s);
  }
  const BiasEstimate e = exact.estimate(), n = naive.estimate();
  for (int i = 0; i < 12; ++i) EXPECT_LT(n.sigma[i], e.sigma[i]) << i;
}

}  // namespace
}  // namespace radreg
