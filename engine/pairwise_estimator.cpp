#include "radreg/engine/pairwise_estimator.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <cassert>
#include <cmath>

#include "radreg/engine/divergence.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"

namespace radreg {

const char* toString(JacobianPoint p) { return p == JacobianPoint::kFused ? "fused" : "measured"; }

PairwiseOptions PairwiseOptions::seedLiteral() {
  PairwiseOptions o;
  o.jacobian = JacobianPoint::kMeasured;
  o.relinearize = false;
  o.unbiased_conversion = false;
  return o;
}

void PairwiseOptions::validate() const {
  if (max_iterations < 1)
    throw InputError("max_iterations", "must be >= 1, got " + std::to_string(max_iterations));
  if (!(iteration_step > 0.0))
    throw InputError("iteration_step", "must be > 0, got " + std::to_string(iteration_step));
  residuals.validate();
  observability.validate();
}

PairwiseEstimator::PairwiseEstimator(std::vector<RadarSite> sites,
                                     std::pair<RadarIndex, RadarIndex> pair,
                                     std::shared_ptr<const BiasModel> model,
                                     PairwiseOptions options)
    : sites_(std::move(sites)),
      a_(pair.first),
      b_(pair.second),
      model_(std::move(model)),
      options_(options) {
  validateSites(sites_);
  refuseAtmosphereBlock(sites_, "pairwise estimator");
  options_.validate();
  const auto n = static_cast<RadarIndex>(sites_.size());
  if (a_ < 0 || a_ >= n || b_ < 0 || b_ >= n || a_ == b_)
    throw InputError("pair", "radar indices (" + std::to_string(a_) + ", " + std::to_string(b_) +
                                 ") must be two different radars of " + std::to_string(n));
  if (!model_) throw InputError("model", "a bias model is required");
}

PairLinearization linearizePair(const RadarSite& sa, const RadarSite& sb, const BiasModel& model,
                                const Vec3& polar_a, const Vec3& polar_b, const PairVec& b_lin,
                                JacobianPoint point, bool unbiased_conversion, double extra_var_a,
                                double extra_var_b) {
  // Eq. 4: converted, bias-corrected reports at the linearisation point.
  Mat3B J_ca_b, J_cb_b;
  const Vec3 ca = model.correct(polar_a, b_lin.head<kBiasDim>(), &J_ca_b);
  const Vec3 cb = model.correct(polar_b, b_lin.tail<kBiasDim>(), &J_cb_b);
  Mat3 Ja, Jb;
  const Vec3 pa =
      unbiased_conversion ? unbiasedCommonFromPolar(sa, ca, &Ja) : commonFromPolar(sa, ca, &Ja);
  const Vec3 pb =
      unbiased_conversion ? unbiasedCommonFromPolar(sb, cb, &Jb) : commonFromPolar(sb, cb, &Jb);
  const Mat3 Ea = extra_var_a * Mat3::Identity(), Eb = extra_var_b * Mat3::Identity();
  Mat3 Ra = convertedCovariance(Ja, sa.sigma) + Ea;
  Mat3 Rb = convertedCovariance(Jb, sb.sigma) + Eb;
  if (point == JacobianPoint::kFused) {
    // Eq. 7: the fused position's error is uncorrelated with z_a - z_b, so Jacobians taken
    // there do not correlate H with the pseudo-measurement noise (docs/model.md sec. 4, "the
    // evaluation point").
    const Vec3 pf = pa + Ra * ((Ra + Rb).inverse() * (pb - pa));
    Ja = jacobianCommonPolarAt(sa, pf);
    Jb = jacobianCommonPolarAt(sb, pf);
    Ra = convertedCovariance(Ja, sa.sigma) + Ea;
    Rb = convertedCovariance(Jb, sb.sigma) + Eb;
  }
  // Eq. 5: H = [-dz_a/db_a, dz_b/db_b], which is [J_a, -J_b] for additive biases.
  PairLinearization lin;
  lin.residual = pa - pb;
  lin.H.leftCols<kBiasDim>().noalias() = -Ja * J_ca_b;
  lin.H.rightCols<kBiasDim>().noalias() = Jb * J_cb_b;
  lin.R = Ra + Rb;
  return lin;
}

void PairwiseEstimator::accumulate(const Report& ra, const Report& rb, Block& Y, BlockVec& y,
                                   double& cost) const {
  const PairLinearization lin =
      linearizePair(sites_[a_], sites_[b_], *model_, ra.polar, rb.polar, b_lin_, options_.jacobian,
                    options_.unbiased_conversion, ra.extra_sigma_m * ra.extra_sigma_m,
                    rb.extra_sigma_m * rb.extra_sigma_m);
  addPseudoMeasurement<kWidth>(lin, b_lin_, Y, y, &cost);
}

void PairwiseEstimator::accumulatePairs(const Scan& scan, Block& Y, BlockVec& y,
                                        double& cost) const {
  for (const auto& [ia, ib] : pairs_) accumulate(scan.reports[ia], scan.reports[ib], Y, y, cost);
}

void PairwiseEstimator::addScan(const Scan& scan) {
  order_.clear();
  for (std::size_t i = 0; i < scan.reports.size(); ++i) {
    const Report& rep = scan.reports[i];
    ++intake_.received;
    if (const ReportFault f = checkReport(rep, sites_); f != ReportFault::kNone) {
      intake_.reject(f);
    } else if (rep.radar != a_ && rep.radar != b_) {
      ++intake_.rejected_not_in_unit;
    } else {
      order_.emplace_back(rep.target, static_cast<std::int32_t>(i));
    }
  }
  std::sort(order_.begin(), order_.end());
  pairs_.clear();
  for (std::size_t g = 0; g < order_.size();) {
    std::size_t end = g;
    int count_a = 0, count_b = 0, ia = -1, ib = -1;
    while (end < order_.size() && order_[end].first == order_[g].first) {
      const int idx = order_[end].second;
      if (scan.reports[idx].radar == a_) {
        ++count_a;
        ia = idx;
      } else {
        ++count_b;
        ib = idx;
      }
      ++end;
    }
    const auto group = static_cast<std::int64_t>(end - g);
    if (count_a > 1 || count_b > 1) {
      intake_.rejected_duplicate += group;  // ambiguous: which report is the target?
    } else if (count_a == 1 && count_b == 1) {
      pairs_.emplace_back(ia, ib);
      intake_.used += 2;
    } else {
      intake_.rejected_unpaired += group;
    }
    g = end;
  }
  measurements_ += static_cast<std::int64_t>(pairs_.size());
  if (pairs_.empty()) return;
  if (!options_.relinearize) {
    accumulatePairs(scan, Y_, y_, cost_);
    return;
  }
  // Iterated update: linearise this scan at the estimate that includes it (docs/model.md sec. 4,
  // "nonlinearity").
  PairVec sigma;
  sigma << biasScale(sites_[a_]), biasScale(sites_[b_]);
  for (int iter = 1;; ++iter) {
    Block Ys = Y_;
    BlockVec ys = y_;
    double cs = cost_;
    accumulatePairs(scan, Ys, ys, cs);
    PairVec b_new;
    const bool solved = solvePair(Ys, ys, b_new);
    const double step = solved ? (b_new - b_lin_).cwiseQuotient(sigma).cwiseAbs().maxCoeff() : 0.0;
    if (!solved || step <= options_.iteration_step || iter >= options_.max_iterations) {
      Y_ = Ys;
      y_ = ys;
      cost_ = cs;
      if (solved) b_lin_ = b_new;
      return;
    }
    b_lin_ = b_new;
  }
}

void PairwiseEstimator::restore(const State& state) {
  constexpr int d = 2 * kBiasDim;
  checkMatrix("Y", state.Y, d, d);
  checkSymmetric("Y", state.Y);
  checkSemiDefinite("Y", state.Y, noiseScale({sites_[a_], sites_[b_]}));
  checkVector("y", state.y, d);
  checkVector("linearization_point", state.linearization_point, d);
  if (state.measurements < 0)
    throw InputError("measurements", "must be >= 0, got " + std::to_string(state.measurements));
  if (!(std::isnan(state.cost) || (std::isfinite(state.cost) && state.cost >= 0.0)))
    throw InputError("cost", "must be finite and >= 0, got " + std::to_string(state.cost));
  state.intake.validate("intake");
  // The range gains' and time offsets' rows are not kept: this estimator never estimates them
  // (and saves zeros).
  Y_ = compactPair<kWidth>(state.Y);
  y_ = compactPair<kWidth>(state.y);
  measurements_ = state.measurements;
  cost_ = state.cost;
  b_lin_ = state.linearization_point;
  intake_ = state.intake;
}

bool PairwiseEstimator::solvePair(const Block& Y, const BlockVec& y, PairVec& b) const {
  BiasInformation pair_info(2);
  pair_info.Y = expandPair<kWidth>(Y);
  pair_info.y = expandPair<kWidth>(y);
  const BiasEstimate est = solveBias(pair_info, {sites_[a_], sites_[b_]}, options_.observability);
  if (est.status == SolveStatus::kNoData) return false;
  b = est.mean;  // minimum-norm where a direction is unobservable
  return true;
}

BiasInformation PairwiseEstimator::information() const {
  BiasInformation info(static_cast<int>(sites_.size()));
  const int oa = biasOffset(a_), ob = biasOffset(b_);
  constexpr int w = kWidth;
  info.Y.block<w, w>(oa, oa) = Y_.topLeftCorner<w, w>();
  info.Y.block<w, w>(oa, ob) = Y_.topRightCorner<w, w>();
  info.Y.block<w, w>(ob, oa) = Y_.bottomLeftCorner<w, w>();
  info.Y.block<w, w>(ob, ob) = Y_.bottomRightCorner<w, w>();
  info.y.segment<w>(oa) = y_.head<w>();
  info.y.segment<w>(ob) = y_.tail<w>();
  info.measurements = measurements_;
  return info;
}

BiasEstimate PairwiseEstimator::solveChecked(std::string* reason, ResidualFit* fit) const {
  BiasEstimate e = solveBias(information(), sites_, options_.observability);
  if (e.status == SolveStatus::kNoData) return e;
  PairVec b;
  b << e.radarBias(a_), e.radarBias(b_);
  // eq. 33c over the pair: 3 scalar residuals per pseudo-measurement.
  const double chi2 =
      cost_ - 2.0 * b.dot(expandPair<kWidth>(y_)) + b.dot(expandPair<kWidth>(Y_) * b);
  const double dof = 3.0 * static_cast<double>(measurements_) - e.rank;
  if (fit) *fit = {chi2, dof};
  std::string why = residualTest(e, chi2, dof, options_.residuals);
  if (reason) *reason = std::move(why);
  return e;
}

BiasEstimate PairwiseEstimator::estimate() const { return solveChecked(nullptr); }

VecX PairwiseEstimator::biasLinearization() const {
  VecX b = VecX::Zero(kBiasDim * static_cast<int>(sites_.size()));
  b.segment<kBiasDim>(biasOffset(a_)) = b_lin_.head<kBiasDim>();
  b.segment<kBiasDim>(biasOffset(b_)) = b_lin_.tail<kBiasDim>();
  return b;
}

ResidualFit PairwiseEstimator::residualFit() const {
  ResidualFit fit;
  solveChecked(nullptr, &fit);
  return fit;
}

std::string PairwiseEstimator::divergenceReason() const {
  std::string why;
  solveChecked(&why);
  return why;
}

}  // namespace radreg
