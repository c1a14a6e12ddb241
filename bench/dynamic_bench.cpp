// The dynamic estimator against the augmented-state Kalman filter (the classical reference):
// time per Monte Carlo run at T targets on the paper's two radars (5 km baseline, 150 scans of
// 4 s), their ratio, and the log-log growth of each with T, measured in this one run (medians
// of `--reps` repetitions, one thread). The per-target work of the dynamic estimator is serial
// here, as inside the Monte Carlo runner, which runs whole runs in parallel.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>
#include <vector>

#include "bench_stats.hpp"
#include "radreg/engine/askf_estimator.hpp"
#include "radreg/engine/dynamic_estimator.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "radreg/sim/simulator.hpp"

namespace {

using namespace radreg;

// The paper's radars with T targets like the paper's: 20-130 km out, 0.5-11 km up,
// 150-1000 km/h on random courses, level.
sim::Scenario benchScenario(const sim::Scenario& paper, int T) {
  sim::Scenario sc = paper;
  char name[32];
  std::snprintf(name, sizeof name, "dynamic-bench-T%d", T);
  sc.name = name;
  sc.targets.clear();
  std::mt19937_64 rng(1234 + static_cast<std::uint64_t>(T));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int t = 0; t < T; ++t) {
    sim::TargetSpec tg;
    char id[16];
    std::snprintf(id, sizeof id, "T%d", t + 1);
    tg.id = id;
    const double r = 20e3 + 110e3 * u(rng), az = 2.0 * kPi * u(rng);
    tg.position = Vec3(r * std::sin(az), r * std::cos(az), 500.0 + 10500.0 * u(rng));
    const double speed = (150.0 + 850.0 * u(rng)) / 3.6, course = 2.0 * kPi * u(rng);
    tg.velocity = Vec3(speed * std::sin(course), speed * std::cos(course), 0.0);
    sc.targets.push_back(tg);
  }
  return sc;
}

template <class Make, class Count>
double secondsPerRun(const std::vector<Scan>& scans, Make make, Count count, int reps,
                     double* extra) {
  std::vector<double> t;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    auto est = make();
    for (const Scan& s : scans) est->addScan(s);
    const BiasEstimate e = est->estimate();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    if (e.status == SolveStatus::kNoData) std::printf("no estimate\n");
    *extra = static_cast<double>(count(*est));
  }
  return bench::median(t);
}

}  // namespace

int main(int argc, char** argv) {
  int reps = 5;
  std::vector<int> Ts = {11, 25, 50, 100, 200};
  int askf_max = 50;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--reps") && i + 1 < argc) {
      reps = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--quick")) {
      Ts = {11, 25, 50};
      reps = 3;
    } else if (!std::strcmp(argv[i], "--askf-max") && i + 1 < argc) {  // 0: the dynamic only
      askf_max = std::atoi(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: dynamic_bench [--reps N] [--quick] [--askf-max T]\n");
      return 2;
    }
  }
  const sim::Scenario paper = sim::loadScenario(RADREG_BENCH_SCENARIO);
  auto model = std::make_shared<const AdditivePolarBias>();
  std::printf(
      "dynamic estimator vs augmented-state Kalman filter, 2 radars (5 km), 150 scans,\n"
      "one thread, median of %d runs each\n\n",
      reps);
  std::printf("%6s %14s %10s %14s %10s %10s\n", "T", "dynamic ms", "replays", "askf ms", "rebuilds",
              "ratio");
  std::vector<double> lx, ld, la, lxa;
  for (int T : Ts) {
    const sim::Scenario sc = benchScenario(paper, T);
    std::mt19937_64 rng(99);
    const std::vector<Scan> scans = sim::simulateRun(sc, *model, rng).scans;
    double replays = 0.0, rebuilds = 0.0;
    const double td = secondsPerRun(
        scans, [&] { return std::make_unique<DynamicEstimator>(sc.sites(), model); },
        [](const DynamicEstimator& e) { return e.replays(); }, reps, &replays);
    double ta = std::nan("");
    if (T <= askf_max)
      ta = secondsPerRun(
          scans, [&] { return std::make_unique<AskfEstimator>(sc.sites(), model); },
          [](const AskfEstimator& e) { return e.rebuilds(); }, reps, &rebuilds);
    lx.push_back(std::log(T));
    ld.push_back(std::log(td));
    if (T <= askf_max) {
      lxa.push_back(std::log(T));
      la.push_back(std::log(ta));
    }
    if (T <= askf_max)
      std::printf("%6d %14.2f %10.0f %14.2f %10.0f %9.1fx\n", T, 1e3 * td, replays, 1e3 * ta,
                  rebuilds, ta / td);
    else
      std::printf("%6d %14.2f %10.0f %14s %10s %10s\n", T, 1e3 * td, replays, "-", "-", "-");
  }
  std::printf(
      "\nlog-log slope of time per run against T: dynamic %.2f (T %d..%d), askf %.2f "
      "(T %d..%d)\n",
      bench::slope(lx, ld), Ts.front(), Ts.back(), bench::slope(lxa, la), Ts.front(),
      std::min(Ts.back(), askf_max));
  return 0;
}
