#include "radreg/engine/motion.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cassert>
#include <cmath>
#include <sstream>

#include "radreg/engine/error.hpp"

namespace radreg {

double ProcessNoiseProfile::over(double t0_s, double t1_s) const {
  double s = base_mps2;
  for (const NoiseWindow& w : windows)
    if (w.from_s < t1_s && w.to_s > t0_s) s = std::max(s, w.sigma_mps2);
  return s;
}

bool ProcessNoiseProfile::isZero() const {
  if (base_mps2 > 0.0) return false;
  for (const NoiseWindow& w : windows)
    if (w.sigma_mps2 > 0.0 && w.to_s > w.from_s) return false;
  return true;
}

ProcessNoiseProfile ProcessNoiseOptions::of(std::uint64_t label) const {
  const auto it = per_target.find(label);
  if (it != per_target.end()) return it->second;
  ProcessNoiseProfile p;
  p.base_mps2 = default_mps2;
  return p;
}

void ProcessNoiseOptions::validate() const {
  auto bad = [](const std::string& field, double v, const char* what) {
    std::ostringstream os;
    os << what << ", got " << v;
    throw InputError(field, os.str());
  };
  if (!(std::isfinite(default_mps2) && default_mps2 >= 0.0))
    bad("process_noise", default_mps2, "must be finite and >= 0 (m/s^2)");
  for (const auto& [label, p] : per_target) {
    const std::string f = "process_noise[target " + std::to_string(label) + "]";
    if (!(std::isfinite(p.base_mps2) && p.base_mps2 >= 0.0))
      bad(f + ".base", p.base_mps2, "must be finite and >= 0 (m/s^2)");
    for (const NoiseWindow& w : p.windows) {
      if (!(std::isfinite(w.sigma_mps2) && w.sigma_mps2 >= 0.0))
        bad(f + ".window.sigma", w.sigma_mps2, "must be finite and >= 0 (m/s^2)");
      if (!(w.to_s > w.from_s)) bad(f + ".window.to_s", w.to_s, "must be after from_s");
    }
  }
}

Eigen::Matrix<double, kStateDim, 2> processNoiseInput(double dt_s) {
  Eigen::Matrix<double, kStateDim, 2> G = Eigen::Matrix<double, kStateDim, 2>::Zero();
  for (int i = 0; i < 2; ++i) {
    G(kPos + i, i) = 0.5 * dt_s * dt_s;
    G(kVel + i, i) = dt_s;
  }
  return G;
}

void predictInformation(MatX& A, double dt_s, double sigma_mps2) {
  predictInformation(A, 0, dt_s, sigma_mps2);
}

void predictInformation(MatX& A, int o, double dt_s, double sigma_mps2) {
  assert(A.rows() == A.cols() && o >= 0 && A.rows() >= o + kStateDim);
  // M = F^-T A F^-1 with F^-1 = [I, -dt I; 0, I] (eq. 17): a column then a row operation, O(n).
  for (int i = 0; i < 3; ++i) A.col(o + kVel + i) -= dt_s * A.col(o + kPos + i);
  for (int i = 0; i < 3; ++i) A.row(o + kVel + i) -= dt_s * A.row(o + kPos + i);
  if (!(sigma_mps2 > 0.0) || dt_s == 0.0) return;
  // Y' = M - M G (G' M G + Q^-1)^-1 G' M (eq. 18): the information form of F P F' + G Q G'
  // that needs no inverse of M, so a state with no information yet stays at zero.
  const Eigen::Matrix<double, kStateDim, 2> G = processNoiseInput(dt_s);
  const MatX MG = A.middleCols<kStateDim>(o) * G;  // n x 2
  Eigen::Matrix2d N = G.transpose() * MG.middleRows<kStateDim>(o);
  N.diagonal().array() += 1.0 / (sigma_mps2 * sigma_mps2);
  const Eigen::LLT<Eigen::Matrix2d> llt(N);
  A.noalias() -= MG * llt.solve(MG.transpose());
  A = 0.5 * (A + A.transpose()).eval();  // keep it exactly symmetric
}

void shiftInformation(MatX& A, int o, int res, const Vec6& shift) {
  assert(A.rows() == A.cols() && o >= 0 && A.rows() >= o + kStateDim && res < A.rows());
  // [x_old; ..; -1] = S [x_new; ..; -1], x_old = x_new + shift * (-1): a column, then a row.
  A.col(res) += A.middleCols<kStateDim>(o) * shift;
  A.row(res) += shift.transpose() * A.middleRows<kStateDim>(o);
}

Vec3 levelFlightAcceleration(const Vec6& state, const Vec3& centre) {
  const Vec3 r = state.segment<3>(kPos) - centre;
  const double d = r.norm();
  if (!(d > 0.0)) return Vec3::Zero();
  const Vec3 n = r / d;
  const Vec3 v = state.segment<3>(kVel);
  const Vec3 v_h = v - v.dot(n) * n;
  return -(v_h.squaredNorm() / d) * n;
}

Vec6 accelerationShift(const Vec3& a, double dt_s) {
  Vec6 g;
  g << 0.5 * dt_s * dt_s * a, dt_s * a;
  return g;
}

void predictCovariance(MatX& P, int offset, double dt_s, double sigma_mps2) {
  assert(offset >= 0 && offset + kStateDim <= P.rows());
  // F P F' with F = [I, dt I; 0, I]: a row then a column operation.
  for (int i = 0; i < 3; ++i) P.row(offset + kPos + i) += dt_s * P.row(offset + kVel + i);
  for (int i = 0; i < 3; ++i) P.col(offset + kPos + i) += dt_s * P.col(offset + kVel + i);
  if (!(sigma_mps2 > 0.0)) return;
  const Eigen::Matrix<double, kStateDim, 2> G = processNoiseInput(dt_s);
  P.block<kStateDim, kStateDim>(offset, offset) += sigma_mps2 * sigma_mps2 * G * G.transpose();
}

}  // namespace radreg
