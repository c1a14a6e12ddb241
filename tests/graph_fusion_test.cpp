#include "radreg/graph/graph_fusion.hpp"

#include <gtest/gtest.h>

#include <oneapi/tbb/task_arena.h>

#include <atomic>
#include <map>

#include "radreg/sim/generator.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "radreg/sim/simulator.hpp"
#include "test_util.hpp"

namespace radreg::graph {
namespace {

const auto kModel = std::make_shared<const AdditivePolarBias>();

// A grid of `radars` with `targets` over `scans` scans, and one simulated run of it.
std::pair<sim::Scenario, sim::SimulatedRun> gridRun(int radars, int targets, int scans,
                                                    std::uint64_t seed) {
  sim::GridOptions g;
  g.radars = radars;
  g.targets = targets;
  g.duration_s = scans * g.period_s;
  sim::Scenario sc = sim::gridScenario(g);
  std::mt19937_64 rng(seed);
  sim::SimulatedRun run = sim::simulateRun(sc, *kModel, rng);
  return {std::move(sc), std::move(run)};
}

// The additive model, with the full-width kernels: as if its time offset's column could be
// non-zero.
class FullWidthModel final : public BiasModel {
 public:
  std::string_view name() const override { return "additive-polar-full-width"; }
  Vec3 distort(const Vec3& polar_true, const BiasVec& b, Mat3B* J_measured_bias,
               Mat3* J_measured_true) const override {
    return inner_.distort(polar_true, b, J_measured_bias, J_measured_true);
  }
  Vec3 correct(const Vec3& polar_measured, const BiasVec& b,
               Mat3B* J_corrected_bias) const override {
    return inner_.correct(polar_measured, b, J_corrected_bias);
  }

 private:
  AdditivePolarBias inner_;
};

void expectSameBits(const std::vector<LocalInformation>& a,
                    const std::vector<LocalInformation>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t u = 0; u < a.size(); ++u) {
    EXPECT_EQ(a[u].radars, b[u].radars);
    EXPECT_TRUE(a[u].Y == b[u].Y) << "unit " << u;
    EXPECT_TRUE(a[u].y == b[u].y) << "unit " << u;
    EXPECT_EQ(a[u].cost, b[u].cost) << "unit " << u;
    EXPECT_EQ(a[u].measurements, b[u].measurements) << "unit " << u;
  }
}

TEST(GraphFusion, NarrowBlocksGiveTheFullWidthBits) {
  // The kernels compute the four components the additive model's Jacobian involves
  // (BiasModel::jacobianWidth); the information must be the full-width one to the bit, for
  // pair units, cliques and cooperative targets alike, with range gains in the biases.
  const FullWidthModel full;
  ASSERT_EQ(kModel->jacobianWidth(), kNarrowBiasWidth);
  ASSERT_EQ(full.jacobianWidth(), kBiasDim);
  const sim::Scenario coop = sim::loadScenario(test::scenarioPath("network-4-cooperative.yaml"));
  std::mt19937_64 rng(3);
  const sim::SimulatedRun coop_run = sim::simulateRun(coop, *kModel, rng);
  const auto [grid, grid_run] = gridRun(16, 300, 3, 21);
  for (const auto* c : {&coop, &grid}) {
    const sim::Scenario& sc = *c;
    const sim::SimulatedRun& run = c == &coop ? coop_run : grid_run;
    const auto sites = sc.sites();
    VecX b_lin = sc.trueBias() * 0.9;
    for (int r = 0; r < static_cast<int>(sites.size()); ++r)
      b_lin[biasOffset(r) + kRangeGain] = 1e-4 * (r % 3 - 1);
    IntakeCounts counts;
    GroupingBuffer order;
    const auto ts = groupTargetScans(run.scans[1], sites, counts, order);
    for (JacobianPoint point : {JacobianPoint::kFused, JacobianPoint::kMeasured}) {
      expectSameBits(GraphFusion(1).evaluate(sites, *kModel, ts, b_lin, point),
                     GraphFusion(1).evaluate(sites, full, ts, b_lin, point));
      expectSameBits(ExactFusion{}.evaluate(sites, *kModel, ts, b_lin, point),
                     ExactFusion{}.evaluate(sites, full, ts, b_lin, point));
    }
  }
}

TEST(GraphFusion, EqualsTheExactReferenceUnitByUnit) {
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("network-4-cooperative.yaml"));
  std::mt19937_64 rng(3);
  const sim::SimulatedRun run = sim::simulateRun(sc, *kModel, rng);
  const auto sites = sc.sites();
  const VecX b_lin = sc.trueBias() * 0.9;
  for (int k : {0, 75, 149}) {
    IntakeCounts c;
    GroupingBuffer order;
    const auto ts = groupTargetScans(run.scans[k], sites, c, order);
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
  const auto ts = groupTargetScans(run.scans[10], sites, c, order);
  const VecX b_lin = VecX::Zero(4 * kBiasDim);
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
  // Named references, not a structured binding: clang 14 (the sanitizer build) cannot capture
  // those in a lambda.
  const auto grid = gridRun(16, 4000, 2, 9);
  const sim::Scenario& sc = grid.first;
  const sim::SimulatedRun& run = grid.second;
  IntakeCounts cs, cp;
  GroupingBuffer bs, bp;
  TargetScans serial, parallel;
  groupTargetScans(run.scans[1], sc.sites(), cs, bs, serial);
  const auto tbb2 = makeExecutor(2);
  groupTargetScans(run.scans[1], sc.sites(), cp, bp, parallel, *tbb2);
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
  const auto ts = groupTargetScans(run.scans[3], sites, c, order);
  const auto units = GraphFusion(1).evaluate(
      sites, *kModel, ts, VecX::Zero(kBiasDim * sites.size()), JacobianPoint::kFused);
  BlockInformation one(static_cast<int>(sites.size())), two(static_cast<int>(sites.size()));
  one.add(units, 1.0);
  two.add(units, 1.0, *makeExecutor(2));
  EXPECT_TRUE(one.dense().Y == two.dense().Y);
  EXPECT_TRUE(one.dense().y == two.dense().y);
}

// Every observable of two estimators, bit for bit.
void expectSameState(const NetworkEstimator& a, const NetworkEstimator& b) {
  EXPECT_TRUE(a.linearizationPoint() == b.linearizationPoint());
  const BiasInformation ia = a.information(), ib = b.information();
  EXPECT_TRUE(ia.Y == ib.Y);
  EXPECT_TRUE(ia.y == ib.y);
  EXPECT_EQ(ia.measurements, ib.measurements);
  EXPECT_EQ(a.intake().received, b.intake().received);
  EXPECT_EQ(a.intake().used, b.intake().used);
  EXPECT_EQ(a.intake().rejected(), b.intake().rejected());
  const auto& ua = a.graph().ordered();
  const auto& ub = b.graph().ordered();
  ASSERT_EQ(ua.size(), ub.size());
  for (std::size_t i = 0; i < ua.size(); ++i) {
    EXPECT_EQ(ua[i]->radars, ub[i]->radars);
    EXPECT_TRUE(ua[i]->Y == ub[i]->Y);
  }
}

TEST(GraphFusion, BatchIntakeSameBitsAsOneScanAtATime) {
  auto grid = gridRun(16, 600, 40, 12);
  const sim::Scenario& sc = grid.first;
  sim::SimulatedRun& run = grid.second;
  // Every third scan keeps a tenth of its reports: after such a scan the re-solves that come
  // are foreseen too late, so some scans of a run must be evaluated again.
  for (std::size_t k = 0; k < run.scans.size(); k += 3)
    run.scans[k].reports.resize(run.scans[k].reports.size() / 10);
  NetworkEstimator one(sc.sites(), kModel, std::make_shared<const GraphFusion>(1));
  for (const Scan& s : run.scans) one.addScan(s);
  NetworkEstimator batch_serial(sc.sites(), kModel, std::make_shared<const GraphFusion>(1));
  batch_serial.addScans(run.scans);
  EXPECT_EQ(batch_serial.batchCounts().pipelined, 0);  // one thread: no pipeline
  expectSameState(one, batch_serial);
  NetworkEstimator two(sc.sites(), kModel, std::make_shared<const GraphFusion>(0));
  tbb::task_arena(2).execute([&] { two.addScans(run.scans); });
  EXPECT_GT(two.batchCounts().pipelined, 10);
  EXPECT_GT(two.batchCounts().re_evaluated, 0);
  EXPECT_GT(two.batchCounts().grouped_ahead, 0);
  expectSameState(one, two);
}

// The contract addScans relies on: consume in order, each after its produce, and produce(i)
// only once consume(i - in_flight) has returned (the items live in a ring of in_flight slots).
TEST(TbbParallel, PipelineKeepsOrderAndItsSlots) {
  constexpr std::size_t kItems = 400, kInFlight = 3;
  std::vector<std::atomic<int>> produced(kItems);
  std::atomic<std::size_t> consumed{0};
  std::atomic<int> order_errors{0}, slot_errors{0};
  std::vector<std::size_t> consume_order;
  const auto tbb2 = makeExecutor(2);
  {
    tbb2->pipeline(
        kItems, kInFlight,
        [&](std::size_t i) {
          if (i >= kInFlight && consumed.load() < i - kInFlight + 1) ++slot_errors;
          volatile double x = 0;  // some work, so that produces overlap
          for (int k = 0; k < 20000; ++k) x = x + 1e-9 * k;
          produced[i] = 1;
        },
        [&](std::size_t i) {
          if (produced[i].load() != 1 || i != consumed.load()) ++order_errors;
          consume_order.push_back(i);
          ++consumed;
        });
  }
  EXPECT_EQ(consumed.load(), kItems);
  EXPECT_EQ(order_errors.load(), 0);
  EXPECT_EQ(slot_errors.load(), 0);
  ASSERT_EQ(consume_order.size(), kItems);
  for (std::size_t i = 0; i < kItems; ++i) EXPECT_EQ(consume_order[i], i);
  // The serial schedule: produce then consume, item by item.
  std::vector<std::size_t> serial;
  makeExecutor(1)->pipeline(
      5, kInFlight, [&](std::size_t i) { serial.push_back(2 * i); },
      [&](std::size_t i) { serial.push_back(2 * i + 1); });
  EXPECT_EQ(serial, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}));
}

TEST(GraphFusion, EvaluateOnASerialScheduleGivesTheSameBits) {
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("network-4.yaml"));
  std::mt19937_64 rng(13);
  const sim::SimulatedRun run = sim::simulateRun(sc, *kModel, rng);
  IntakeCounts c;
  GroupingBuffer order;
  const auto ts = groupTargetScans(run.scans[4], sc.sites(), c, order);
  const VecX b_lin = VecX::Constant(4 * kBiasDim, 1e-3);
  std::vector<LocalInformation> own, serial;
  tbb::task_arena(2).execute([&] {
    const GraphFusion fusion(0);
    own = fusion.evaluate(sc.sites(), *kModel, ts, b_lin, JacobianPoint::kFused);
    serial =
        fusion.evaluateOn(sc.sites(), *kModel, ts, b_lin, JacobianPoint::kFused, serialParallel());
  });
  ASSERT_EQ(own.size(), serial.size());
  for (std::size_t u = 0; u < own.size(); ++u) {
    EXPECT_EQ(own[u].radars, serial[u].radars);
    EXPECT_TRUE(own[u].Y == serial[u].Y);
    EXPECT_EQ(own[u].measurements, serial[u].measurements);
  }
}

}  // namespace
}  // namespace radreg::graph
