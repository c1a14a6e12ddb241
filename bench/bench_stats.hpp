// Small statistics the bench binaries print: medians of repetitions and log-log slopes.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>
#include <utility>
#include <vector>

#ifdef __linux__
#include <pthread.h>
#include <sched.h>
#endif

namespace radreg::bench {

inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

/// Least-squares slope of y against x (both already in logs).
inline double slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    mx += x[i] / n;
    my += y[i] / n;
  }
  double sxy = 0, sxx = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sxy += (x[i] - mx) * (y[i] - my);
    sxx += (x[i] - mx) * (x[i] - mx);
  }
  return sxy / sxx;
}

/// The shared machine's own ceiling for one kind of work: the time of one job on one thread
/// over the time of two such jobs on two threads at once (1.0 when the two cores are
/// independent; a neighbour, or cores that share floating-point units, lower it). A speed-up
/// of that kind of work cannot exceed twice this. Median of `reps`.
template <class Job>
double twoCoreEfficiency(Job job, int reps) {
  auto seconds = [&](int threads) {
    std::vector<double> sink(static_cast<std::size_t>(threads));
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::thread> pool;
    for (int k = 0; k < threads; ++k) pool.emplace_back([&, k] { sink[k] = job(); });
    for (std::thread& t : pool) t.join();
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return sink[0] != 0.0 ? dt : 0.0;
  };
  std::vector<double> e;
  for (int r = 0; r < reps; ++r) e.push_back(seconds(1) / seconds(2));
  return median(e);
}

/// The first two CPUs this process may run on, or {-1, -1} where that cannot be told.
inline std::pair<int, int> firstTwoCpus() {
#ifdef __linux__
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof(set), &set) == 0) {
    int found[2] = {-1, -1}, n = 0;
    for (int c = 0; c < CPU_SETSIZE && n < 2; ++c)
      if (CPU_ISSET(c, &set)) found[n++] = c;
    if (n == 2) return {found[0], found[1]};
  }
#endif
  return {-1, -1};
}

/// Pins the calling thread to `cpu` (no-op for -1 or off Linux).
inline void pinTo(int cpu) {
#ifdef __linux__
  if (cpu < 0) return;
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
#else
  (void)cpu;
#endif
}

/// Per core, the seconds `job` reports (its own timed part) with one copy pinned to each of
/// the first two CPUs at once: medians of `reps`. A shared machine's cores need not be equally
/// fast (a neighbour on one of them), and with time t0 and t1 for the same work, no 2-thread
/// schedule of it gets more than 1 / t0 + 1 / t1 of it done per second.
template <class Job>
std::pair<double, double> pinnedPairSeconds(Job job, int reps) {
  const auto [c0, c1] = firstTwoCpus();
  std::vector<double> t0, t1;
  for (int r = 0; r < reps; ++r) {
    double a = 0.0, b = 0.0;
    std::thread other([&, c = c1] {
      pinTo(c);
      b = job();
    });
    std::thread mine([&, c = c0] {
      pinTo(c);
      a = job();
    });
    mine.join();
    other.join();
    t0.push_back(a);
    t1.push_back(b);
  }
  return {median(t0), median(t1)};
}

/// A latency-bound job: one dependent chain, no memory, no shared state.
inline double twoCoreEfficiency(int reps = 5) {
  return twoCoreEfficiency(
      [] {
        double s = 0.0, x = 1.0;
        for (int i = 0; i < 4'000'000; ++i) {
          x = x * 1.0000001 + 1e-9;
          s += std::sqrt(x);
        }
        return s;
      },
      reps);
}

}  // namespace radreg::bench
