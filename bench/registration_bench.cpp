// Throughput of the pseudo-measurement update against a bare kernel of the same arithmetic
// (the roofline reference), and Monte Carlo runs per second on 1 and 2 threads. Prints the
// ratios from medians measured in this one run.
#include <benchmark/benchmark.h>

#include <Eigen/LU>
#include <cstdio>
#include <map>
#include <random>
#include <string>

#include "radreg/engine/geometry.hpp"
#include "radreg/engine/pairwise_estimator.hpp"
#include "radreg/sim/monte_carlo.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "radreg/sim/simulator.hpp"
#include "roofline_kernel.hpp"

namespace {

using namespace radreg;

const sim::Scenario& scenario() {
  static const sim::Scenario sc = sim::loadScenario(RADREG_BENCH_SCENARIO);
  return sc;
}

// One simulated run's report pairs (radar 0, radar 1) for the same target and time.
const std::vector<std::pair<Vec3, Vec3>>& reportPairs() {
  static const auto pairs = [] {
    std::mt19937_64 rng(1);
    const auto run = sim::simulateRun(scenario(), AdditivePolarBias{}, rng);
    std::vector<std::pair<Vec3, Vec3>> out;
    const std::size_t n = scenario().targets.size();
    for (const Scan& s : run.scans)
      for (std::size_t t = 0; t < n; ++t)
        out.emplace_back(s.reports[t].polar, s.reports[n + t].polar);
    return out;
  }();
  return pairs;
}

void BM_RooflineKernel(benchmark::State& state) {
  const auto& pairs = reportPairs();
  const auto sites = scenario().sites();
  bench::RooflineKernel kernel;
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [ya, yb] = pairs[i];
    i = i + 1 == pairs.size() ? 0 : i + 1;
    kernel.add({&sites[0], &sites[1], ya, yb});
    benchmark::DoNotOptimize(kernel.Y().data());
    benchmark::DoNotOptimize(kernel.y().data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}
BENCHMARK(BM_RooflineKernel);

void pairUpdate(benchmark::State& state, PairwiseOptions options) {
  const auto& pairs = reportPairs();
  PairwiseEstimator est(scenario().sites(), {0, 1}, std::make_shared<const AdditivePolarBias>(),
                        options);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [ya, yb] = pairs[i];
    i = i + 1 == pairs.size() ? 0 : i + 1;
    est.addPair(ya, yb);
  }
  benchmark::DoNotOptimize(est.information().Y.data());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

void BM_PseudoUpdateFused(benchmark::State& state) { pairUpdate(state, PairwiseOptions{}); }
void BM_PseudoUpdateMeasured(benchmark::State& state) {
  pairUpdate(state, PairwiseOptions::seedLiteral());
}
BENCHMARK(BM_PseudoUpdateFused);
BENCHMARK(BM_PseudoUpdateMeasured);

// A whole scan through the streaming interface: grouping, pairing, the iterated update and
// the per-scan solve. Items are pseudo-measurements.
void BM_ScanStream(benchmark::State& state) {
  std::mt19937_64 rng(2);
  const auto run = sim::simulateRun(scenario(), AdditivePolarBias{}, rng);
  const auto model = std::make_shared<const AdditivePolarBias>();
  std::int64_t pairs = 0;
  for (auto _ : state) {
    PairwiseEstimator est(scenario().sites(), {0, 1}, model);
    for (const Scan& s : run.scans) est.addScan(s);
    pairs += est.information().measurements;
    benchmark::DoNotOptimize(est.information().y.data());
  }
  state.SetItemsProcessed(pairs);
}
BENCHMARK(BM_ScanStream)->Unit(benchmark::kMillisecond);

void BM_MonteCarlo(benchmark::State& state) {
  sim::MonteCarloOptions o;
  o.runs = 200;  // the size of the acceptance studies
  o.threads = static_cast<int>(state.range(0));
  o.time_series = false;
  for (auto _ : state) benchmark::DoNotOptimize(sim::runMonteCarlo(scenario(), o).nees_mean);
  state.SetItemsProcessed(state.iterations() * o.runs);  // runs per second
}
BENCHMARK(BM_MonteCarlo)->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

// Keeps the median real time per benchmark so that ratios come from this one run.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      const bool median = r.run_type == Run::RT_Aggregate && r.aggregate_name == "median";
      if (median || r.run_type == Run::RT_Iteration) {
        std::string name =
            r.run_name.function_name + (r.run_name.args.empty() ? "" : "/" + r.run_name.args);
        if (median || !times_.count(name)) times_[name] = r.GetAdjustedRealTime();
      }
    }
  }
  double time(const std::string& name) const {
    const auto it = times_.find(name);
    return it == times_.end() ? 0.0 : it->second;
  }

 private:
  std::map<std::string, double> times_;
};

}  // namespace

int main(int argc, char** argv) {
  // Medians of 5 repetitions unless told otherwise: the machines are shared and noisy.
  std::vector<char*> args(argv, argv + argc);
  std::string reps = "--benchmark_repetitions=5";
  bool has_reps = false;
  for (int i = 1; i < argc; ++i)
    has_reps = has_reps || std::string(argv[i]).rfind("--benchmark_repetitions", 0) == 0;
  if (!has_reps) args.push_back(reps.data());
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const double roof = reporter.time("BM_RooflineKernel");
  const double fused = reporter.time("BM_PseudoUpdateFused");
  const double measured = reporter.time("BM_PseudoUpdateMeasured");
  const double mc1 = reporter.time("BM_MonteCarlo/1");
  const double mc2 = reporter.time("BM_MonteCarlo/2");
  std::printf("\nRatios of medians (this run):\n");
  if (roof > 0 && fused > 0)
    std::printf("  fused pseudo-measurement update / roofline kernel: %.2fx (target <= 1.5)\n",
                fused / roof);
  if (roof > 0 && measured > 0)
    std::printf("  measured (seed) update / roofline kernel:          %.2fx\n", measured / roof);
  if (mc1 > 0 && mc2 > 0)
    std::printf("  Monte Carlo speed-up, 1 -> 2 threads:              %.2fx (target >= 1.8)\n",
                mc1 / mc2);
  benchmark::Shutdown();
  return 0;
}
