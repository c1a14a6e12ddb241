// Helpers shared by the tests: central differences and the shipped scenarios.
#pragma once

#include <string>

#include "radreg/engine/types.hpp"

namespace radreg::test {

/// Central-difference Jacobian of f: R^n -> R^m at x.
template <int M, int N, typename F>
Eigen::Matrix<double, M, N> numericJacobian(F f, const Eigen::Matrix<double, N, 1>& x,
                                            const Eigen::Matrix<double, N, 1>& step) {
  Eigen::Matrix<double, M, N> J;
  for (int i = 0; i < N; ++i) {
    Eigen::Matrix<double, N, 1> xp = x, xm = x;
    xp[i] += step[i];
    xm[i] -= step[i];
    J.col(i) = (f(xp) - f(xm)) / (2.0 * step[i]);
  }
  return J;
}

/// A bias of range (m), azimuth, elevation (rad), range gain and time offset (s).
inline BiasVec bias(double range, double azimuth, double elevation, double gain = 0.0,
                    double time_offset_s = 0.0) {
  return (BiasVec() << range, azimuth, elevation, gain, time_offset_s).finished();
}

inline std::string scenarioPath(const std::string& name) {
  // Appended, not concatenated: GCC 12 warns falsely (-Warray-bounds) on the inlined `+`.
  std::string path = RADREG_TEST_SCENARIO_DIR;
  path += '/';
  path += name;
  return path;
}

}  // namespace radreg::test
