// Small statistics the bench binaries print: medians of repetitions and log-log slopes.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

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
