// The roofline reference of the registration benches: the bare arithmetic of one
// pseudo-measurement of two three-component radars (two conversions with their Jacobians, two
// converted covariances, a 3 x 3 inverse, a 6 x 6 information update), nothing else: no
// bias correction, no second Jacobian point, no bookkeeping. One kernel per observation is
// the benches' physical limit of the network update (docs/performance.md).
#pragma once

#include <Eigen/LU>

#include <chrono>
#include <utility>
#include <vector>

#include "bench_stats.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/engine/network.hpp"

namespace radreg::bench {

/// Two radars' reports of one target at one time.
struct ReportPair {
  const RadarSite* a = nullptr;
  const RadarSite* b = nullptr;
  Vec3 polar_a = Vec3::Zero(), polar_b = Vec3::Zero();
};

class RooflineKernel {
 public:
  void add(const ReportPair& p) {
    Mat3 Ja, Jb;
    const Vec3 pa = p.a->position + enuFromPolar(p.polar_a, &Ja);
    const Vec3 pb = p.b->position + enuFromPolar(p.polar_b, &Jb);
    const Mat3 W =
        (convertedCovariance(Ja, p.a->sigma) + convertedCovariance(Jb, p.b->sigma)).inverse();
    Mat36 H;
    H << Ja, -Jb;
    const Mat63 HtW = H.transpose() * W;
    Y_.noalias() += HtW * H;
    y_.noalias() += HtW * (pa - pb);
  }
  const Mat6& Y() const { return Y_; }
  const Vec6& y() const { return y_; }

 private:
  Mat6 Y_ = Mat6::Zero();
  Vec6 y_ = Vec6::Zero();
};

/// Nanoseconds per kernel over `pairs` (at least 200,000 kernels a repetition, cycling
/// through them), median of `reps`.
inline double rooflineNanos(const std::vector<ReportPair>& pairs, int reps = 5) {
  std::vector<double> ns;
  const std::size_t n = std::max<std::size_t>(pairs.size(), 200000);
  for (int r = 0; r < reps; ++r) {
    RooflineKernel k;
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < n; ++i) k.add(pairs[i % pairs.size()]);
    const double dt =
        std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
    volatile double sink = k.Y()(0, 0) + k.y()[0];
    (void)sink;
    ns.push_back(dt / static_cast<double>(n));
  }
  return median(ns);
}

}  // namespace radreg::bench
