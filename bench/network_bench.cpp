// Scalability of network registration: time per scan of the update and fusion (graph path) on
// grids of M radars with T targets, on 1 and 2 threads; prints the table, the speed-up and the
// log-log slope of cost against the number of (radar, target) observations, all measured in
// this one run (medians of `--reps` repetitions, 1 and 2 threads alternating), and the
// machine's own two-core efficiency before and after, since the machine is shared.
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <random>
#include <span>
#include <vector>

#include "bench_stats.hpp"
#include "radreg/engine/network_estimator.hpp"
#include "radreg/graph/graph_fusion.hpp"
#include "radreg/sim/generator.hpp"
#include "radreg/sim/simulator.hpp"
#include "roofline_kernel.hpp"

namespace {

using namespace radreg;

using bench::median;

// Seconds per scan of feeding every scan of `run` to a fresh graph-fusion network estimator:
// one scan at a time (addScan, the streaming intake) or, with `batch`, the timed scans at once
// (addScans). `point`, if given, receives the final linearisation point.
double secondsPerScan(const sim::Scenario& sc, const sim::SimulatedRun& run, int threads,
                      bool batch = false, VecX* point = nullptr,
                      NetworkEstimator::SolveCounts* solves = nullptr,
                      double* whole_run_share = nullptr) {
  const auto model = std::make_shared<const AdditivePolarBias>();
  const auto fusion = std::make_shared<const graph::GraphFusion>(threads == 1 ? 1 : 0);
  tbb::task_arena arena(threads);
  double secs = 0.0;
  arena.execute([&] {
    NetworkEstimator est(sc.sites(), model, fusion);
    // The first two thirds converge the linearisation point (iterated updates, frequent
    // re-solves); the last third is the steady state that is timed.
    const std::size_t warm = 2 * run.scans.size() / 3;
    const auto scans = std::span<const Scan>(run.scans);
    const auto t_start = std::chrono::steady_clock::now();
    if (batch)
      est.addScans(scans.first(warm));
    else
      for (std::size_t k = 0; k < warm; ++k) est.addScan(run.scans[k]);
    const NetworkEstimator::SolveCounts before = est.solveCounts();
    const auto t0 = std::chrono::steady_clock::now();
    if (batch)
      est.addScans(scans.subspan(warm));
    else
      for (std::size_t k = warm; k < run.scans.size(); ++k) est.addScan(run.scans[k]);
    const auto t1 = std::chrono::steady_clock::now();
    if (whole_run_share)  // the solves' share of every scan's work, the converging ones too
      *whole_run_share =
          est.solveCounts().seconds / std::chrono::duration<double>(t1 - t_start).count();
    if (solves) {  // the timed scans' solves
      const NetworkEstimator::SolveCounts& after = est.solveCounts();
      solves->solves = after.solves - before.solves;
      solves->factorizations = after.factorizations - before.factorizations;
      solves->iterations = after.iterations - before.iterations;
      solves->seconds = after.seconds - before.seconds;
      solves->factorization_seconds = after.factorization_seconds - before.factorization_seconds;
    }
    if (est.linearizationPoint().size() == 0) std::abort();
    if (point) *point = est.linearizationPoint();
    secs = std::chrono::duration<double>(t1 - t0).count() /
           static_cast<double>(run.scans.size() - warm);
  });
  return secs;
}

// The machine's ceiling for this very work: seconds per scan of the whole serial update (the
// same run, one thread) as two independent copies at once, one pinned to each core. The copies
// share nothing but the read-only scans, so no 2-thread schedule of one estimator gets more
// than 1 / t0 + 1 / t1 scans per second done, and over the 1-thread time t1thr the speed-up
// cannot exceed t1thr * (1 / t0 + 1 / t1): 2 for two equal cores, less when one is slower.
std::pair<double, double> coreSeconds(const sim::Scenario& sc, const sim::SimulatedRun& run,
                                      int reps) {
  return bench::pinnedPairSeconds([&] { return secondsPerScan(sc, run, 1); }, reps);
}

// Microseconds of a fork-join of two halves of `half_us` each on two threads, `gap_us` of serial
// work after the last one (median of 101): about half_us with the worker awake, up to
// 2 * half_us when the caller does both, more when it waits for a worker that went to sleep
// during the gap and takes that long to wake.
double forkJoinMicros(double gap_us, double half_us = 20.0) {
  using clock = std::chrono::steady_clock;
  auto spin = [](double us) {
    const auto t0 = clock::now();
    while (std::chrono::duration<double, std::micro>(clock::now() - t0).count() < us) {
    }
  };
  std::vector<double> us;
  tbb::task_arena(2).execute([&] {
    for (int r = 0; r < 101; ++r) {
      spin(gap_us);
      const auto t0 = clock::now();
      tbb::parallel_for(
          0, 2, [&](int) { spin(half_us); }, tbb::simple_partitioner());
      us.push_back(std::chrono::duration<double, std::micro>(clock::now() - t0).count());
    }
  });
  return median(us);
}

// The run's target-scans as pairs of reports (the first two radars of each), for the kernel.
std::vector<bench::ReportPair> reportPairs(const std::vector<RadarSite>& sites,
                                           const sim::SimulatedRun& run) {
  std::vector<bench::ReportPair> out;
  for (const Scan& s : run.scans) {
    std::map<std::uint64_t, const Report*> first;
    for (const Report& r : s.reports) {
      const auto [it, fresh] = first.try_emplace(r.target, &r);
      if (!fresh && it->second)
        out.push_back({&sites[static_cast<std::size_t>(it->second->radar)],
                       &sites[static_cast<std::size_t>(r.radar)], it->second->polar, r.polar});
      if (!fresh) it->second = nullptr;
    }
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 7, scans = 60, ceiling_reps = 3;
  bool wgs84 = false;  // the grid on the ellipsoid (48 N, 10 E), each radar in its own plane
  std::vector<int> Ms = {16, 64, 256}, Ts = {500, 2000, 8000};
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--reps") && i + 1 < argc)
      reps = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--ceiling-reps") && i + 1 < argc)
      ceiling_reps = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--scans") && i + 1 < argc)
      scans = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--wgs84"))
      wgs84 = true;
    else if (!std::strcmp(argv[i], "--row") && i + 2 < argc) {  // one row: M T
      Ms = {std::atoi(argv[i + 1])};
      Ts = {std::atoi(argv[i + 2])};
      i += 2;
    } else if (!std::strcmp(argv[i], "--quick")) {
      Ms = {16, 64};
      Ts = {500, 2000};
    } else {
      std::fprintf(stderr,
                   "usage: network_bench [--reps N] [--ceiling-reps N] [--scans N] [--quick] "
                   "[--row M T] [--wgs84]\n");
      return 2;
    }
  }
  const double ceiling_before = bench::twoCoreEfficiency();
  std::printf("%6s %6s %10s %10s %10s %10s %9s %9s %9s %9s %9s %7s %9s %8s %9s %8s %9s %9s\n", "M",
              "T", "obs/scan", "ms 1thr", "ms 2thr", "ms batch", "speed-up", "batch", "ms core0",
              "ms core1", "ceiling", "solve", "fact/sol", "ms/fact", "solve/run", "kern ns",
              "1thr/kern", "batch/kern");
  std::vector<double> log_obs, log_cost, speedups, batch_speedups, ceilings, efficiencies,
      core_ratios, per_kernel_one, per_kernel_batch;
  for (int M : Ms) {
    for (int T : Ts) {
      sim::GridOptions g;
      g.radars = M;
      g.targets = T;
      g.duration_s = scans * g.period_s;
      g.seed = 17;
      if (wgs84) g.wgs84_origin = pipeline::Geodetic{48.0, 10.0, 0.0};
      const sim::Scenario sc = sim::gridScenario(g);
      std::mt19937_64 rng(sim::runSeed(g.seed, 0));
      const sim::SimulatedRun run = sim::simulateRun(sc, AdditivePolarBias{}, rng);
      double obs = 0.0;
      for (const Scan& s : run.scans) obs += static_cast<double>(s.reports.size());
      obs /= static_cast<double>(run.scans.size());
      // 1 and 2 threads alternate, so that a slow spell of the shared machine hits both.
      // The speed-up is the median of the ratios of adjacent pairs: a spell that slows one
      // pair (the other core taken by a neighbour of the shared machine) moves one ratio.
      std::vector<double> one, two, batch, ratio, batch_ratio, solve_share, run_share;
      NetworkEstimator::SolveCounts solves;
      for (int r = 0; r < reps; ++r) {
        VecX p1, p2, pb;
        double whole = 0.0;
        one.push_back(secondsPerScan(sc, run, 1, false, &p1, &solves, &whole));
        run_share.push_back(whole);
        // The solves' share of the 1-thread scan's work: the serial part of the update.
        solve_share.push_back(
            solves.seconds /
            (one.back() * static_cast<double>(run.scans.size() - 2 * run.scans.size() / 3)));
        two.push_back(secondsPerScan(sc, run, 2, false, &p2));
        batch.push_back(secondsPerScan(sc, run, 2, true, &pb));
        if (p1 != p2 || p1 != pb) {  // the same bits whatever the threads and the intake
          std::fprintf(stderr, "network_bench: results differ at M = %d, T = %d\n", M, T);
          return 1;
        }
        ratio.push_back(one.back() / two.back());
        batch_ratio.push_back(one.back() / batch.back());
      }
      const double t1 = median(one), t2 = median(two), tb = median(batch), up = median(ratio),
                   up_batch = median(batch_ratio);
      const auto [c0, c1] = coreSeconds(sc, run, ceiling_reps);
      // Cost per observation against the kernel, measured now on this row's reports.
      const auto sites = sc.sites();
      const double kernel_ns = bench::rooflineNanos(reportPairs(sites, run));
      per_kernel_one.push_back(1e9 * t1 / obs / kernel_ns);
      per_kernel_batch.push_back(1e9 * tb / obs / kernel_ns);
      ceilings.push_back(t1 * (1.0 / c0 + 1.0 / c1));
      core_ratios.push_back(std::max(c0, c1) / std::min(c0, c1));
      std::printf(
          "%6d %6d %10.0f %10.2f %10.2f %10.2f %8.2fx %8.2fx %9.2f %9.2f %8.2fx %6.1f%% "
          "%4lld/%-4lld %8.2f %8.1f%% %8.1f %8.2fx %8.2fx\n",
          M, T, obs, 1e3 * t1, 1e3 * t2, 1e3 * tb, up, up_batch, 1e3 * c0, 1e3 * c1,
          ceilings.back(), 100.0 * median(solve_share),
          static_cast<long long>(solves.factorizations), static_cast<long long>(solves.solves),
          solves.factorizations > 0
              ? 1e3 * solves.factorization_seconds / static_cast<double>(solves.factorizations)
              : 0.0,
          100.0 * median(run_share), kernel_ns, per_kernel_one.back(), per_kernel_batch.back());
      std::fflush(stdout);
      log_obs.push_back(std::log(obs));
      log_cost.push_back(std::log(t1));
      speedups.push_back(up);
      batch_speedups.push_back(up_batch);
      efficiencies.push_back(up_batch / ceilings.back());
    }
  }
  std::printf(
      "\nlog-log slope of cost per scan against observations per scan: %.3f (target <= 1.15)\n",
      bench::slope(log_obs, log_cost));
  std::printf(
      "cost per observation over the kernel (roofline_kernel.hpp, on each row's reports): "
      "one thread at most %.2fx (target <= 2), batch on two for the last row %.2fx (target <= 1)\n",
      *std::max_element(per_kernel_one.begin(), per_kernel_one.end()), per_kernel_batch.back());
  std::printf(
      "median speed-up 1 -> 2 threads: %.2fx one scan at a time (addScan), %.2fx batch\n"
      "         (addScans) (target >= 1.8)\n",
      median(speedups), median(batch_speedups));
  std::printf(
      "median ceiling: %.2fx (two independent 1-thread estimators on the row's run at once, one\n"
      "         pinned to each core (ms core0 / core1): the most any 2-thread schedule of that\n"
      "         work can reach here, ms 1thr * (1 / core0 + 1 / core1))\n",
      median(ceilings));
  std::printf("median slower core / faster core, the same work at once: %.2f\n",
              median(core_ratios));
  std::printf("median efficiency (batch speed-up over ceiling): %.2f\n", median(efficiencies));
  std::printf(
      "machine: two latency-bound jobs at once ran at %.2f / %.2f of one alone (before / after "
      "the table)\n",
      ceiling_before, bench::twoCoreEfficiency());
  std::printf(
      "machine: a fork-join of two 20 us halves on 2 threads took %.0f us right after another, "
      "%.0f us after 1 ms of serial work (the worker asleep)\n",
      forkJoinMicros(0.0), forkJoinMicros(1000.0));
  return 0;
}
