// The information-weighted fusion of a target's bias-corrected reports (docs/model.md eq. 7, for
// any number of radars): where a target is linearised. Private to the engine.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/engine/network.hpp"

namespace radreg::detail {

struct PositionFusion {
  Mat3 W_sum = Mat3::Zero();
  Vec3 Wz = Vec3::Zero();
  void addRadar(const RadarSite& s, const BiasModel& model, const Vec3& polar, const BiasVec& b,
                double extra_var) {
    Mat3 J;
    const Vec3 z = commonFromPolar(s, model.correct(polar, b), &J);
    const Mat3 W = (convertedCovariance(J, s.sigma) + extra_var * Mat3::Identity()).inverse();
    W_sum += W;
    Wz += W * z;
  }
  void addPosition(const Vec3& p, double var) {
    W_sum += Mat3::Identity() / var;
    Wz += p / var;
  }
  Vec3 solve() const { return W_sum.ldlt().solve(Wz); }
};

}  // namespace radreg::detail
