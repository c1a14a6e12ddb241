#include "radreg/engine/target_scan.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <boost/container/small_vector.hpp>
#include <cassert>

#include "radreg/engine/geometry.hpp"
#include "radreg/engine/information.hpp"
#include "radreg/engine/target_grouping.hpp"

namespace radreg {
namespace {
template <class T>
using SmallVec = boost::container::small_vector<T, 12>;
}  // namespace

namespace {

using MatB3 = Eigen::Matrix<double, kBiasDim, 3>;

// A target-scan's reports linearised with the network's atmosphere block: converted (eqs. 3-4,
// each 2-D report read in its site's atmosphere shifted by the block's value), with their
// weights and their H of eq. 13 for their own radar (H) and for the atmosphere (HA, eq. 41a).
struct AtmosphereLinearization {
  SmallVec<Vec3> z;
  SmallVec<Mat3> W;
  SmallVec<Mat3B> H, HA;
  Mat3 info_p = Mat3::Zero();  // the position's information
  double w_ref = 0.0;          // a cooperative reference's weight
  int flight_levels = 0;       // 2-D reports, whose heights are one (their mean, eq. 41c)
};

AtmosphereLinearization linearizeWithAtmosphere(const std::vector<RadarSite>& sites,
                                                const BiasModel& model,
                                                std::span<const Report* const> reports,
                                                const std::optional<ReferencePosition>& reference,
                                                const VecX& b_lin, JacobianPoint point,
                                                RadarIndex atm) {
  const int k = static_cast<int>(reports.size());
  const AtmosphereVec da = atmosphereOf(b_lin.segment<kBiasDim>(biasOffset(atm)));
  AtmosphereLinearization lin;
  lin.z.resize(k);
  lin.W.assign(k, Mat3::Zero());
  lin.H.assign(k, Mat3B::Zero());
  lin.HA.assign(k, Mat3B::Zero());
  SmallVec<Mat3> J(k, Mat3::Zero());
  SmallVec<Mat3B> Jcb(k, Mat3B::Zero());
  SmallVec<Vec3> c(k);
  SmallVec<const RadarSite*> site(k);
  SmallVec<RadarSite> shifted(k);
  Vec3 info_pz = Vec3::Zero();
  auto weight = [&](int i) {
    const double e = reports[i]->extra_sigma_m;
    return (convertedCovariance(J[i], site[i]->sigma) + e * e * Mat3::Identity()).inverse().eval();
  };
  // One aircraft has one pressure altitude: every 2-D radar of the target-scan reads its flight
  // level, and their mean is the aircraft's (eq. 41c). Each radar's own reading would tie its
  // height noise to the atmosphere's columns, which are the height's own.
  double fl_sum = 0.0;
  int fl_count = 0;
  for (int i = 0; i < k; ++i) {
    const BiasVec b = b_lin.segment<kBiasDim>(biasOffset(reports[i]->radar));
    c[i] = model.correct(reports[i]->polar, b, &Jcb[i]);
    if (sites[reports[i]->radar].flight_level) {
      fl_sum += c[i][kHeight];
      ++fl_count;
    }
  }
  lin.flight_levels = fl_count;
  for (int i = 0; i < k; ++i) {
    site[i] = &sites[reports[i]->radar];
    if (site[i]->flight_level) {
      c[i][kHeight] = fl_sum / fl_count;
      shifted[i] = *site[i];
      shifted[i].atmosphere = site[i]->atmosphere.shifted(da);
      site[i] = &shifted[i];
    }
    lin.z[i] = unbiasedCommonFromPolar(*site[i], c[i], &J[i]);
    lin.W[i] = weight(i);
    lin.info_p += lin.W[i];
    info_pz += lin.W[i] * lin.z[i];
  }
  lin.w_ref = reference ? 1.0 / (reference->sigma_m * reference->sigma_m) : 0.0;
  if (reference) {
    lin.info_p += lin.w_ref * Mat3::Identity();
    info_pz += lin.w_ref * reference->position;
  }
  if (point == JacobianPoint::kFused) {
    const Vec3 pf = lin.info_p.ldlt().solve(info_pz);
    lin.info_p = lin.w_ref * Mat3::Identity();
    for (int i = 0; i < k; ++i) {
      J[i] = jacobianCommonPolarAt(*site[i], pf);
      lin.W[i] = weight(i);
      lin.info_p += lin.W[i];
    }
  }
  // H of eq. 13 for the atmosphere: d(converted)/d(atmosphere) = J_c_third / (dh/dthird)
  // dh/datm (eq. 41a), negated, in the block's kQnhSlot and kTemperatureSlot columns.
  for (int i = 0; i < k; ++i) {
    lin.H[i] = -J[i] * Jcb[i];
    if (!sites[reports[i]->radar].flight_level) continue;
    double dh = 1.0;
    AtmosphereRow dh_da;
    (void)reportHeight(sites[reports[i]->radar], c[i][kHeight], da, &dh, &dh_da);
    const Vec3 J_c_h = -J[i].col(kHeight) / dh;
    lin.HA[i].col(kQnhSlot) = J_c_h * dh_da[kQnh];
    lin.HA[i].col(kTemperatureSlot) = J_c_h * dh_da[kTemperatureDeviation];
  }
  return lin;
}

// Eq. 13 with the network's atmosphere block (the unit's last) beside the radars' blocks:
// every 2-D radar's report also depends on it through its height (docs/model.md sec. 22).
void addWithAtmosphere(const std::vector<RadarSite>& sites, const BiasModel& model,
                       std::span<const Report* const> reports,
                       const std::optional<ReferencePosition>& reference, const VecX& b_lin,
                       JacobianPoint point, LocalInformation& out) {
  const int k = static_cast<int>(reports.size());
  const int ka = k;  // the atmosphere's block
  const AtmosphereLinearization lin =
      linearizeWithAtmosphere(sites, model, reports, reference, b_lin, point, out.radars.back());
  const SmallVec<Vec3>& z = lin.z;
  const SmallVec<Mat3>& W = lin.W;
  const SmallVec<Mat3B>&H = lin.H, &HA = lin.HA;
  const double w_ref = lin.w_ref;
  SmallVec<MatB3> L_bp(k + 1, MatB3::Zero());
  Vec3 eta_p = w_ref * (reference ? reference->position : Vec3::Zero());
  double cost = reference ? w_ref * reference->position.squaredNorm() : 0.0;
  const BiasVec ba = b_lin.segment<kBiasDim>(biasOffset(out.radars.back()));
  for (int i = 0; i < k; ++i) {
    const BiasVec b = b_lin.segment<kBiasDim>(biasOffset(reports[i]->radar));
    const Vec3 u = z[i] + H[i] * b + HA[i] * ba;
    const MatB3 HtW = H[i].transpose() * W[i], AtW = HA[i].transpose() * W[i];
    out.Y.block<kBiasDim, kBiasDim>(kBiasDim * i, kBiasDim * i) += HtW * H[i];
    const MatB cross = HtW * HA[i];
    out.Y.block<kBiasDim, kBiasDim>(kBiasDim * i, kBiasDim * ka) += cross;
    out.Y.block<kBiasDim, kBiasDim>(kBiasDim * ka, kBiasDim * i) += cross.transpose();
    out.Y.block<kBiasDim, kBiasDim>(kBiasDim * ka, kBiasDim * ka) += AtW * HA[i];
    L_bp[i] = HtW;
    L_bp[ka] += AtW;
    out.y.segment<kBiasDim>(kBiasDim * i) += HtW * u;
    out.y.segment<kBiasDim>(kBiasDim * ka) += AtW * u;
    eta_p += W[i] * u;
    cost += u.dot(W[i] * u);
  }
  const Mat3 P = lin.info_p.inverse();
  const Vec3 p_hat = P * eta_p;
  for (int j = 0; j <= k; ++j) {
    const Eigen::Matrix<double, 3, kBiasDim> G = P * L_bp[j].transpose();
    for (int i = 0; i <= k; ++i)
      out.Y.block<kBiasDim, kBiasDim>(kBiasDim * i, kBiasDim * j).noalias() -= L_bp[i] * G;
    out.y.segment<kBiasDim>(kBiasDim * j) -= L_bp[j] * p_hat;
  }
  out.cost += cost - eta_p.dot(p_hat);
  // The shared heights are one measurement: their k - 1 differences are no residuals.
  out.residual_dof += 3 * k - 3 + (reference ? 3 : 0) - std::max(lin.flight_levels - 1, 0);
  out.measurements += 1;
}

}  // namespace

void appendAtmosphere(const std::vector<RadarSite>& sites, std::span<const RadarIndex> radars,
                      std::vector<RadarIndex>& unit) {
  unit.assign(radars.begin(), radars.end());
  const RadarIndex atm = atmosphereIndex(sites);
  if (atm < 0) return;
  for (const RadarIndex r : radars)
    if (sites[static_cast<std::size_t>(r)].flight_level) {
      unit.push_back(atm);
      return;
    }
}

namespace {

// Eq. 13 over the radars' blocks alone, on their first `Width` components (the model's
// jacobianWidth: the rest of H is zero, and so is their information).
template <int Width>
void addRadarsOnly(const std::vector<RadarSite>& sites, const BiasModel& model,
                   std::span<const Report* const> reports,
                   const std::optional<ReferencePosition>& reference, const VecX& b_lin,
                   JacobianPoint point, LocalInformation& out) {
  const int k = static_cast<int>(reports.size());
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
  using MatW3 = Eigen::Matrix<double, Width, 3>;
  SmallVec<MatW3> L_bp(k);  // Lambda_bp, block i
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
    assert(Width == kBiasDim || H.template rightCols<kBiasDim - Width>().isZero(0.0));
    const Vec3 u = z[i] + H * b;
    const auto Hw = H.template leftCols<Width>();
    const MatW3 HtW = Hw.transpose() * W[i];
    out.Y.template block<Width, Width>(kBiasDim * i, kBiasDim * i) += HtW * Hw;
    L_bp[i] = HtW;
    out.y.template segment<Width>(kBiasDim * i) += HtW * u;  // eta_b
    eta_p += W[i] * u;
    cost += u.dot(W[i] * u);
  }
  // Y -= L_bp Lpp^-1 L_bp', y -= L_bp Lpp^-1 eta_p, block by block. Lpp is a well-conditioned
  // 3x3 (the position information): its closed-form inverse avoids Eigen's general
  // matrix-RHS triangular solves, which dominate at this size.
  const Mat3 P = info_p.inverse();
  const Vec3 p_hat = P * eta_p;
  for (int j = 0; j < k; ++j) {
    const Eigen::Matrix<double, 3, Width> G = P * L_bp[j].transpose();
    for (int i = 0; i < k; ++i)
      out.Y.template block<Width, Width>(kBiasDim * i, kBiasDim * j).noalias() -= L_bp[i] * G;
    out.y.template segment<Width>(kBiasDim * j) -= L_bp[j] * p_hat;
  }
  out.cost += cost - eta_p.dot(p_hat);
  out.residual_dof += 3 * k - 3 + (reference ? 3 : 0);
  out.measurements += 1;
}

template <int Width>
void addTargetScans(const std::vector<RadarSite>& sites, const BiasModel& model,
                    const TargetScans& target_scans, std::span<const std::uint32_t> idx,
                    const VecX& b_lin, JacobianPoint point, LocalInformation& out) {
  for (const std::uint32_t t : idx)
    addRadarsOnly<Width>(sites, model, target_scans.reportsOf(t), target_scans.references[t], b_lin,
                         point, out);
}

}  // namespace

void addTargetScanInformation(const std::vector<RadarSite>& sites, const BiasModel& model,
                              std::span<const Report* const> reports,
                              const std::optional<ReferencePosition>& reference, const VecX& b_lin,
                              JacobianPoint point, LocalInformation& out) {
  assert(reports.size() >= 2 || (!reports.empty() && reference));
  if (out.radars.size() == reports.size() + 1) {
    assert(out.radars.back() == atmosphereIndex(sites));
    addWithAtmosphere(sites, model, reports, reference, b_lin, point, out);
    return;
  }
  if (model.jacobianWidth() == kNarrowBiasWidth)
    addRadarsOnly<kNarrowBiasWidth>(sites, model, reports, reference, b_lin, point, out);
  else
    addRadarsOnly<kBiasDim>(sites, model, reports, reference, b_lin, point, out);
}

void addTargetScanInformation(const std::vector<RadarSite>& sites, const BiasModel& model,
                              const TargetScans& target_scans, std::span<const std::uint32_t> idx,
                              const VecX& b_lin, JacobianPoint point, LocalInformation& out) {
  if (idx.empty()) return;
  if (out.radars.size() == target_scans.reportsOf(idx[0]).size() + 1) {
    for (const std::uint32_t t : idx)
      addTargetScanInformation(sites, model, target_scans.reportsOf(t), target_scans.references[t],
                               b_lin, point, out);
    return;
  }
  // The width once for the unit.
  if (model.jacobianWidth() == kNarrowBiasWidth)
    addTargetScans<kNarrowBiasWidth>(sites, model, target_scans, idx, b_lin, point, out);
  else
    addTargetScans<kBiasDim>(sites, model, target_scans, idx, b_lin, point, out);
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
