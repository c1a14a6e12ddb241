// The costs behind a campaign's scaling (sim/campaign.hpp, sim/mpi_campaign.hpp), measured in
// this run on the seed paper's twelve scenarios, and the campaign time they predict on more
// nodes: per run, its work, the bytes its result takes on the wire, rank 0's cost to unpack it,
// and the reduction into the summary. Medians of --reps repetitions.
//
// Usage: campaign_bench [--runs N] [--reps N] [--cores-per-node C]
#include <oneapi/tbb/info.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench_stats.hpp"
#include "radreg/sim/campaign.hpp"
#include "radreg/sim/scenario_io.hpp"

namespace {

using namespace radreg;
using clock_type = std::chrono::steady_clock;

double since(clock_type::time_point t0) {
  return std::chrono::duration<double>(clock_type::now() - t0).count();
}

sim::Campaign paperCampaign(int runs) {
  std::vector<sim::MonteCarloStudy> studies;
  for (const char* c : {"4.2", "4.3"})
    for (int L : {1, 2, 3, 5, 10, 15}) {
      sim::MonteCarloOptions o;  // radreg campaign's defaults: estimated association
      o.runs = runs;
      o.threads = 1;
      o.time_series = false;  // as with --json, no --out
      o.association.mode = association::AssociationMode::kEstimated;
      studies.emplace_back(sim::loadScenario(std::string(RADREG_BENCH_SCENARIO_DIR) + "/paper-" +
                                             c + "-L" + std::to_string(L) + "km.yaml"),
                           o);
    }
  return sim::Campaign(std::move(studies));
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 40, reps = 3, cores = tbb::info::default_concurrency();
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc)
      runs = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--reps") && i + 1 < argc)
      reps = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--cores-per-node") && i + 1 < argc)
      cores = std::atoi(argv[++i]);
    else {
      std::fprintf(stderr, "usage: campaign_bench [--runs N] [--reps N] [--cores-per-node C]\n");
      return 2;
    }
  }
  std::vector<double> run_s, unpack_s, pack_s, bounds_s, reduce_s, bytes;
  for (int r = 0; r < reps; ++r) {
    sim::Campaign made = paperCampaign(runs), received = paperCampaign(runs);
    const double n = static_cast<double>(made.tasks());
    auto t0 = clock_type::now();
    made.runAll(1);
    run_s.push_back(since(t0) / n);
    t0 = clock_type::now();
    const std::string wire = made.pack(0, made.tasks());
    pack_s.push_back(since(t0) / n);
    bytes.push_back(static_cast<double>(wire.size()) / n);
    t0 = clock_type::now();
    received.unpack(wire);
    unpack_s.push_back(since(t0) / n);
    // What rank 0 does as each study completes (Campaign::reduceCompleted): its bounds, once
    // per study, then the reduction of its runs.
    t0 = clock_type::now();
    for (int i = 0; i < made.studies(); ++i) received.study(i).computeBounds();
    bounds_s.push_back(since(t0) / made.studies());
    t0 = clock_type::now();
    received.reduceCompleted();
    reduce_s.push_back(since(t0) / n);
    if (received.summaries(1).size() != 12) return 1;
  }
  const double t_run = bench::median(run_s), t_pack = bench::median(pack_s),
               t_unpack = bench::median(unpack_s), t_bounds = bench::median(bounds_s),
               t_reduce = bench::median(reduce_s), b = bench::median(bytes);
  std::printf("paper campaign, 12 scenarios x %d runs, 1 thread, medians of %d:\n", runs, reps);
  std::printf("  run (simulate + associate + estimate):  %10.3f ms per run\n", 1e3 * t_run);
  std::printf("  result on the wire:                      %10.0f bytes per run\n", b);
  std::printf("  pack (worker):                           %10.2f us per run\n", 1e6 * t_pack);
  std::printf("  unpack (rank 0):                         %10.2f us per run\n", 1e6 * t_unpack);
  std::printf("  reduce into the summary (rank 0):        %10.2f us per run\n", 1e6 * t_reduce);
  std::printf("  bounds (rank 0):                         %10.2f ms per scenario\n",
              1e3 * t_bounds);

  // The model: the runs spread over nodes x cores workers (one rank per core, rank 0 working
  // too); rank 0's main thread unpacks every result and reduces every study as it completes,
  // beside the runs, and is the bottleneck once that is more than the runs' time.
  const double S = 1e3, R = 1e3, total = S * R;
  const double rank0 = total * (t_unpack + t_reduce) + S * t_bounds;
  std::printf("\nmodel: %.0e scenarios x %.0e runs = %.0e runs like these, %d cores per node:\n", S,
              R, total, cores);
  std::printf("%7s %9s %12s %14s %14s\n", "nodes", "workers", "runs (h)", "rank 0 (h)",
              "campaign (h)");
  for (int nodes : {1, 8, 64}) {
    const double workers = static_cast<double>(nodes) * cores;
    const double compute = total * t_run / workers;
    std::printf("%7d %9.0f %12.3f %14.3f %14.3f\n", nodes, workers, compute / 3600.0,
                rank0 / 3600.0, std::max(compute, rank0) / 3600.0);
  }
  std::printf(
      "(rank 0: its main thread's unpacking, reductions and bounds, beside the runs; it bounds "
      "the\n"
      " campaign at %.0f workers. Each study's results are freed once it is reduced.)\n",
      total * t_run / rank0);
  return 0;
}
