#include "radreg/engine/target_scan.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <boost/container/small_vector.hpp>
#include <cassert>

#include "radreg/engine/geometry.hpp"
#include "radreg/engine/information.hpp"

namespace radreg {
namespace {
template <class T>
using SmallVec = boost::container::small_vector<T, 12>;
}  // namespace

void addTargetScanInformation(const std::vector<RadarSite>& sites, const BiasModel& model,
                              std::span<const Report* const> reports,
                              const std::optional<ReferencePosition>& reference, const VecX& b_lin,
                              JacobianPoint point, LocalInformation& out) {
  const int k = static_cast<int>(reports.size());
  assert(k >= 2 || (k >= 1 && reference));
  assert(static_cast<int>(out.radars.size()) == k);
  // Converted, bias-corrected reports z_i and their covariances at the raw point (eqs. 3-4).
  // Small per-radar arrays on the stack: this runs once per target-scan.
  SmallVec<Vec3> z(k);
  // Filled below; zero to keep GCC's maybe-uninitialized from firing.
  SmallVec<Mat3> J(k, Mat3::Zero()), W(k, Mat3::Zero());
  SmallVec<Mat3B> Jcb(k, Mat3B::Zero());
  Mat3 info_p = Mat3::Zero();
  Vec3 info_pz = Vec3::Zero();
  for (int i = 0; i < k; ++i) {
    const RadarSite& s = sites[reports[i]->radar];
    const BiasVec b = b_lin.segment<kBiasDim>(biasOffset(reports[i]->radar));
    const Vec3 c = model.correct(reports[i]->polar, b, &Jcb[i]);
    z[i] = unbiasedCommonFromPolar(s, c, &J[i]);
    const double e = reports[i]->extra_sigma_m;
    W[i] = (convertedCovariance(J[i], s.sigma) + e * e * Mat3::Identity()).inverse();
    info_p += W[i];
    info_pz += W[i] * z[i];
  }
  if (reference) {
    const double w = 1.0 / (reference->sigma_m * reference->sigma_m);
    info_p += w * Mat3::Identity();
    info_pz += w * reference->position;
  }
  if (point == JacobianPoint::kFused) {
    // Eq. 7 generalised: the information-weighted fusion of all reports.
    const Vec3 pf = info_p.ldlt().solve(info_pz);
    info_p.setZero();
    if (reference) info_p = Mat3::Identity() / (reference->sigma_m * reference->sigma_m);
    for (int i = 0; i < k; ++i) {
      const RadarSite& s = sites[reports[i]->radar];
      J[i] = jacobianCommonPolarAt(s, pf);
      const double e = reports[i]->extra_sigma_m;
      W[i] = (convertedCovariance(J[i], s.sigma) + e * e * Mat3::Identity()).inverse();
      info_p += W[i];
    }
  }
  // Eq. 13: u_i = z_i + H_i b_lin_i = p + H_i b_i + v_i with H_i = -dz_i/db_i.
  SmallVec<Eigen::Matrix<double, kBiasDim, 3>> L_bp(k);  // Lambda_bp, block i
  Vec3 eta_p = Vec3::Zero();
  double cost = 0.0;  // eq. 33c: u' W u before the position is eliminated
  if (reference) {
    const double w = 1.0 / (reference->sigma_m * reference->sigma_m);
    eta_p = w * reference->position;
    cost = w * reference->position.squaredNorm();
  }
  for (int i = 0; i < k; ++i) {
    const BiasVec b = b_lin.segment<kBiasDim>(biasOffset(reports[i]->radar));
    const Mat3B H = -J[i] * Jcb[i];
    const Vec3 u = z[i] + H * b;
    const Eigen::Matrix<double, kBiasDim, 3> HtW = H.transpose() * W[i];
    out.Y.block<kBiasDim, kBiasDim>(kBiasDim * i, kBiasDim * i) += HtW * H;
    L_bp[i] = HtW;
    out.y.segment<kBiasDim>(kBiasDim * i) += HtW * u;  // eta_b
    eta_p += W[i] * u;
    cost += u.dot(W[i] * u);
  }
  // Y -= L_bp Lpp^-1 L_bp', y -= L_bp Lpp^-1 eta_p, block by block. Lpp is a well-conditioned
  // 3x3 (the position information): its closed-form inverse avoids Eigen's general
  // matrix-RHS triangular solves, which dominate at this size.
  const Mat3 P = info_p.inverse();
  const Vec3 p_hat = P * eta_p;
  for (int j = 0; j < k; ++j) {
    const Eigen::Matrix<double, 3, kBiasDim> G = P * L_bp[j].transpose();
    for (int i = 0; i < k; ++i)
      out.Y.block<kBiasDim, kBiasDim>(kBiasDim * i, kBiasDim * j).noalias() -= L_bp[i] * G;
    out.y.segment<kBiasDim>(kBiasDim * j) -= L_bp[j] * p_hat;
  }
  out.cost += cost - eta_p.dot(p_hat);
  out.residual_dof += 3 * k - 3 + (reference ? 3 : 0);
  out.measurements += 1;
}

void mergeLocal(const LocalInformation& local, BiasInformation& info, double sign) {
  const int k = static_cast<int>(local.radars.size());
  for (int i = 0; i < k; ++i) {
    const int oi = biasOffset(local.radars[i]);
    info.y.segment<kBiasDim>(oi) += sign * local.y.segment<kBiasDim>(kBiasDim * i);
    for (int j = 0; j < k; ++j)
      info.Y.block<kBiasDim, kBiasDim>(oi, biasOffset(local.radars[j])) +=
          sign * local.Y.block<kBiasDim, kBiasDim>(kBiasDim * i, kBiasDim * j);
  }
  info.measurements += sign > 0 ? local.measurements : -local.measurements;
}

}  // namespace radreg
