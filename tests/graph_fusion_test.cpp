#include "radreg/graph/graph_fusion.hpp"

#include <gtest/gtest.h>

#include <oneapi/tbb/task_arena.h>

#include <map>

#include "radreg/sim/generator.hpp"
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
    std::map<std::vector<RadarIndex>, const LocalInformation*> by_set;
    for (const LocalInformation& li : graph) by_set[li.radars] = &li;
    ASSERT_EQ(by_set.size(), graph.size()) << "one unit per radar set";
    for (std::size_t u = 0; u < exact.size(); ++u) {
      ASSERT_TRUE(by_set.count(exact[u].radars)) << "unit " << u;
      const LocalInformation& gu = *by_set[exact[u].radars];
      EXPECT_EQ(exact[u].measurements, gu.measurements);
      EXPECT_LT((exact[u].Y - gu.Y).norm(), 1e-9 * exact[u].Y.norm()) << "unit " << u;
      EXPECT_LT((exact[u].y - gu.y).norm(), 1e-9 * exact[u].y.norm()) << "unit " << u;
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

TEST(GraphFusion, ParallelGroupingEqualsSerialGrouping) {
  sim::GridOptions g;
  g.radars = 16;
  g.targets = 4000;
  g.duration_s = 2 * g.period_s;
  const sim::Scenario sc = sim::gridScenario(g);
  std::mt19937_64 rng(9);
  const sim::SimulatedRun run = sim::simulateRun(sc, *kModel, rng);
  IntakeCounts cs, cp;
  GroupingBuffer bs, bp;
  TargetScans serial, parallel;
  groupTargetScans(run.scans[1], sc.sites().size(), cs, bs, serial);
  const TbbParallel tbb2;
  tbb::task_arena(2).execute(
      [&] { groupTargetScans(run.scans[1], sc.sites().size(), cp, bp, parallel, tbb2); });
  ASSERT_GT(serial.size(), 1000u);
  EXPECT_EQ(serial.targets, parallel.targets);
  EXPECT_EQ(serial.offsets, parallel.offsets);
  EXPECT_EQ(serial.reports, parallel.reports);
  EXPECT_EQ(serial.radars, parallel.radars);
  EXPECT_EQ(cs.used, cp.used);
  EXPECT_EQ(cs.rejected(), cp.rejected());
}

TEST(GraphFusion, BlockMergeSameBitsForOneAndTwoThreads) {
  const sim::Scenario sc = sim::gridScenario(sim::GridOptions{});
  std::mt19937_64 rng(6);
  const sim::SimulatedRun run = sim::simulateRun(sc, *kModel, rng);
  const auto sites = sc.sites();
  IntakeCounts c;
  GroupingBuffer order;
  const auto ts = groupTargetScans(run.scans[3], sites.size(), c, order);
  const auto units = GraphFusion(1).evaluate(sites, *kModel, ts, VecX::Zero(3 * sites.size()),
                                             JacobianPoint::kFused);
  BlockInformation one(static_cast<int>(sites.size())), two(static_cast<int>(sites.size()));
  one.add(units, 1.0);
  const TbbParallel tbb2;
  tbb::task_arena(2).execute([&] { two.add(units, 1.0, tbb2); });
  EXPECT_TRUE(one.dense().Y == two.dense().Y);
  EXPECT_TRUE(one.dense().y == two.dense().y);
}

}  // namespace
}  // namespace radreg::graph
