#include "radreg/graph/consistency.hpp"

#include <gtest/gtest.h>

#include "radreg/engine/error.hpp"
#include "radreg/graph/graph_fusion.hpp"
#include "radreg/graph/radar_graph.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "radreg/sim/simulator.hpp"
#include "test_util.hpp"

namespace radreg::graph {
namespace {

const auto kModel = std::make_shared<const AdditivePolarBias>();

ConsistencyReport checkOne(const std::string& file, std::uint64_t seed) {
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath(file));
  std::mt19937_64 rng(seed);
  const sim::SimulatedRun run = sim::simulateRun(sc, *kModel, rng);
  NetworkEstimator net(sc.sites(), kModel, std::make_shared<const GraphFusion>());
  ConsistencyOptions o;
  o.split_time_s = 300.0;
  EdgeMonitor mon(sc.sites(), kModel, o);
  for (const Scan& s : run.scans) {
    net.addScan(s);
    mon.addScan(s, net.linearizationPoint());
  }
  return mon.check(net);
}

int count(const ConsistencyReport& r, EdgeTest::Kind k) {
  int n = 0;
  for (const EdgeTest& t : r.tests) n += t.kind == k ? 1 : 0;
  return n;
}

TEST(Consistency, FourRadarsRunEveryKindOfTest) {
  const ConsistencyReport r = checkOne("network-4.yaml", 21);
  EXPECT_EQ(count(r, EdgeTest::Kind::kNetwork), 6);  // every pair of four radars
  EXPECT_EQ(count(r, EdgeTest::Kind::kStationarity), 6);
  EXPECT_EQ(count(r, EdgeTest::Kind::kCycle), 3);  // 6 edges - 4 radars + 1
  for (const EdgeTest& t : r.tests) {
    EXPECT_GT(t.threshold, 0.0);
    EXPECT_EQ(t.alarm, t.chi2 > t.threshold);
    if (t.kind == EdgeTest::Kind::kCycle) {
      EXPECT_EQ(t.cycle.size(), 3u);
    }
  }
  EXPECT_EQ(r.alarm, r.briefReport({}).find(" 0 alarms") == std::string::npos);
}

TEST(Consistency, FaultsAreNamedAndCleanDataIsNot) {
  const ConsistencyReport jump = checkOne("network-4-bias-jump.yaml", 22);
  ASSERT_TRUE(jump.alarm);
  ASSERT_EQ(jump.suspects.size(), 1u);
  EXPECT_EQ(jump.suspects[0], 2);  // R3
  const ConsistencyReport survey = checkOne("network-4-survey-error.yaml", 23);
  ASSERT_TRUE(survey.alarm);
  ASSERT_EQ(survey.suspects.size(), 1u);
  EXPECT_EQ(survey.suspects[0], 2);
  const ConsistencyReport clean = checkOne("network-4.yaml", 24);
  EXPECT_TRUE(clean.suspects.empty());
}

// The monitor's radar-pair graph is the one graph type, kept up to date as scans come: its
// edges are the estimator's, with the same shared target-scans, and a restored monitor has the
// same graph and gives the same tests.
TEST(Consistency, TheMonitorsGraphFollowsTheScansAndItsRestoredState) {
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("network-4.yaml"));
  std::mt19937_64 rng(25);
  const sim::SimulatedRun run = sim::simulateRun(sc, *kModel, rng);
  NetworkEstimator net(sc.sites(), kModel, std::make_shared<const GraphFusion>());
  EdgeMonitor mon(sc.sites(), kModel, ConsistencyOptions{});
  EXPECT_EQ(boost::num_edges(mon.graph()), 0u);
  for (const Scan& s : run.scans) {
    net.addScan(s);
    mon.addScan(s, net.linearizationPoint());
  }
  const std::vector<EdgeInfo> mine = mon.edges();
  const std::vector<EdgeInfo> theirs = edgeReports(sc.sites(), net.graph());
  ASSERT_EQ(mine.size(), 6u);
  ASSERT_EQ(mine.size(), theirs.size());
  EXPECT_EQ(boost::num_edges(mon.graph()), 6u);
  for (std::size_t k = 0; k < mine.size(); ++k) {
    EXPECT_EQ(mine[k].a, theirs[k].a);
    EXPECT_EQ(mine[k].b, theirs[k].b);
    EXPECT_EQ(mine[k].common_target_scans, theirs[k].common_target_scans);
    EXPECT_GT(mine[k].common_target_scans, 0);
  }
  int components = 0;
  connectedComponents(mon.graph(), &components);
  EXPECT_EQ(components, 1);

  EdgeMonitor restored(sc.sites(), kModel, ConsistencyOptions{});
  restored.restore(mon.state());
  EXPECT_EQ(boost::num_edges(restored.graph()), 6u);
  const ConsistencyReport a = mon.check(net), b = restored.check(net);
  ASSERT_EQ(a.tests.size(), b.tests.size());
  for (std::size_t k = 0; k < a.tests.size(); ++k) EXPECT_EQ(a.tests[k].chi2, b.tests[k].chi2);
}

TEST(Consistency, OptionsAreValidated) {
  ConsistencyOptions o;
  o.alpha = 0.0;
  EXPECT_THROW(o.validate(), InputError);
  o.alpha = 1.5;
  EXPECT_THROW(o.validate(), InputError);
}

}  // namespace
}  // namespace radreg::graph
