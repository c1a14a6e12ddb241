#include "radreg/graph/graph_fusion.hpp"

#include <gtest/gtest.h>

#include <oneapi/tbb/task_arena.h>

#include "radreg/sim/scenario_io.hpp"
#include "radreg/sim/simulator.hpp"
#include "test_util.hpp"

namespace radreg::graph {
namespace {

const auto kModel = std::make_shared<const AdditivePolarBias>();

TEST(GraphFusion, EqualsTheExactReferenceUnitByUnit) {
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("network-4-cooperative.yaml"));
  std::mt19937_64 rng(3);
  const sim::SimulatedRun run = sim::simulateRun(sc, *kModel, rng);
  const auto sites = sc.sites();
  const VecX b_lin = sc.trueBias() * 0.9;
  for (int k : {0, 75, 149}) {
    IntakeCounts c;
    GroupingBuffer order;
    const auto ts = groupTargetScans(run.scans[k], sites.size(), c, order);
    const auto exact = ExactFusion{}.evaluate(sites, *kModel, ts, b_lin, JacobianPoint::kFused);
    const auto graph = GraphFusion{}.evaluate(sites, *kModel, ts, b_lin, JacobianPoint::kFused);
    ASSERT_EQ(exact.size(), graph.size());
    for (std::size_t u = 0; u < exact.size(); ++u) {
      EXPECT_EQ(exact[u].radars, graph[u].radars);
      EXPECT_EQ(exact[u].measurements, graph[u].measurements);
      EXPECT_LT((exact[u].Y - graph[u].Y).norm(), 1e-9 * exact[u].Y.norm()) << "unit " << u;
      EXPECT_LT((exact[u].y - graph[u].y).norm(), 1e-9 * exact[u].y.norm()) << "unit " << u;
    }
  }
}

TEST(GraphFusion, SameBitsForOneAndTwoThreads) {
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("network-4.yaml"));
  std::mt19937_64 rng(5);
  const sim::SimulatedRun run = sim::simulateRun(sc, *kModel, rng);
  const auto sites = sc.sites();
  IntakeCounts c;
  GroupingBuffer order;
  const auto ts = groupTargetScans(run.scans[10], sites.size(), c, order);
  const VecX b_lin = VecX::Zero(12);
  const auto serial = GraphFusion(1).evaluate(sites, *kModel, ts, b_lin, JacobianPoint::kFused);
  std::vector<LocalInformation> parallel;
  tbb::task_arena(2).execute([&] {
    parallel = GraphFusion(0).evaluate(sites, *kModel, ts, b_lin, JacobianPoint::kFused);
  });
  ASSERT_EQ(serial.size(), parallel.size());
  for (std::size_t u = 0; u < serial.size(); ++u) {
    EXPECT_TRUE(serial[u].Y == parallel[u].Y);
    EXPECT_TRUE(serial[u].y == parallel[u].y);
  }
}

}  // namespace
}  // namespace radreg::graph
