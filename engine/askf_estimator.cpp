#include "radreg/engine/askf_estimator.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <sstream>

#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/engine/solver.hpp"

namespace radreg {

void AskfOptions::validate(std::size_t num_radars) const {
  process_noise.validate();
  auto positive = [](const char* field, double v) {
    if (!(std::isfinite(v) && v > 0.0)) {
      std::ostringstream os;
      os << "must be positive and finite, got " << v;
      throw InputError(field, os.str());
    }
  };
  positive("initial_position_sigma_m", initial_position_sigma_m);
  positive("initial_velocity_sigma_mps", initial_velocity_sigma_mps);
  positive("initial_bias_sigma_over_noise", initial_bias_sigma_over_noise);
  positive("relinearize_step", relinearize_step);
  residuals.validate();
  if (max_iterations < 0)
    throw InputError("max_iterations", "must be >= 0, got " + std::to_string(max_iterations));
  observability.validate();
  validatePriors(priors, num_radars);
  if (hasGeneralPrior(priors, BiasPrior{}))
    throw InputError("priors", "the ASKF takes zero-mean priors only (prior_mean given)");
  for (std::size_t r = 0; r < priors.size(); ++r)
    if (priors[r].estimate[kTimeOffset] && !priors[r].reference)
      throw InputError("priors[" + std::to_string(r) + "].estimate",
                       "lists time_offset_s, which the ASKF baseline does not model; use the "
                       "dynamic estimator");
}

AskfEstimator::AskfEstimator(std::vector<RadarSite> sites, std::shared_ptr<const BiasModel> model,
                             AskfOptions options)
    : sites_(std::move(sites)), model_(std::move(model)), options_(std::move(options)) {
  validateSites(sites_);
  refuseAtmosphereBlock(sites_, "ASKF");
  options_.validate(sites_.size());
  const int nb = kBiasDim * static_cast<int>(sites_.size());
  x_ = VecX::Zero(nb);
  fixed_ = referenceMask(options_.priors, nb);
  const VecX declared = priorInformation(options_.priors, nb);
  noise_ = noiseScale(sites_);
  // Starting information on the biases: the declared priors, a diffuse one elsewhere, and a
  // reference radar's bias known (infinite information: zero variance, or a row held at 0).
  start_info_ = VecX::Zero(nb);
  VecX info0 = VecX::Zero(nb);
  for (int i = 0; i < nb; ++i) {
    if (fixed_[i]) continue;
    if (declared[i] > 0.0) {
      info0[i] = declared[i];
    } else {
      const double s = options_.initial_bias_sigma_over_noise * noise_[i];
      info0[i] = start_info_[i] = 1.0 / (s * s);
    }
  }
  info0_ = info0;
  b_lin_ = VecX::Zero(nb);
  if (options_.form == AskfForm::kCovariance) {
    P_ = MatX::Zero(nb, nb);
    for (int i = 0; i < nb; ++i)
      if (!fixed_[i]) P_(i, i) = 1.0 / info0[i];
  } else {
    A_ = MatX::Zero(nb + 1, nb + 1);
    for (int i = 0; i < nb; ++i) A_(i, i) = fixed_[i] ? 1.0 : info0[i];  // fixed: held at 0
  }
}

void AskfEstimator::addPrior(const TargetState& t) {
  const int r = static_cast<int>(A_.rows()) - 1;
  Vec6 w;
  const double sp = options_.initial_position_sigma_m, sv = options_.initial_velocity_sigma_mps;
  w << Vec3::Constant(1.0 / (sp * sp)), Vec3::Constant(1.0 / (sv * sv));
  const int n = t.offset;
  A_.block<kStateDim, kStateDim>(n, n) += w.asDiagonal();
  A_.block<kStateDim, 1>(n, r) += w.cwiseProduct(t.x0);
  A_.block<1, kStateDim>(r, n) += w.cwiseProduct(t.x0).transpose();
  A_(r, r) += t.x0.dot(w.cwiseProduct(t.x0));
}

void AskfEstimator::addObservations(const TargetState& t, const ScanRecord& s) {
  // Linearised at s.p0 and the current biases (eq. 19), added to the joint information.
  const int r = static_cast<int>(A_.rows()) - 1;
  for (const Report& rep : s.reports) {
    const int bo = biasOffset(rep.radar);
    // At rest: the ASKF has no time offsets (validate), so the velocity does not enter.
    Vec6 x0 = Vec6::Zero();
    x0.segment<3>(kPos) = s.p0;
    const LinearizedReport l =
        linearizeReport(sites_[static_cast<std::size_t>(rep.radar)], *model_, rep.polar,
                        rep.extra_sigma_m * rep.extra_sigma_m, x0, x_.segment<kBiasDim>(bo));
    addObservationBlocks(A_, t.offset + kPos, bo, r, l.J_y_p, l.J_y_b, l.W, l.y);
  }
  if (s.reference)
    addPositionBlocks(A_, t.offset + kPos, r,
                      Mat3::Identity() / (s.reference->sigma_m * s.reference->sigma_m),
                      s.reference->position);
}

void AskfEstimator::solveJoint() {
  // A reference radar's bias rows stay decoupled (held at zero).
  for (int i = 0; i < kBiasDim * static_cast<int>(sites_.size()); ++i)
    if (fixed_[i]) {
      A_.row(i).setZero();
      A_.col(i).setZero();
      A_(i, i) = 1.0;
    }
  // The joint solve of the whole augmented state: what the classical filter costs.
  const int n = static_cast<int>(x_.size());
  const Eigen::LDLT<MatX> ldlt(A_.topLeftCorner(n, n));
  x_ = ldlt.solve(A_.block(0, n, n, 1));
}

void AskfEstimator::rebuild() {
  // Every target's scans again, target by target: a target's prediction touches only its own
  // rows and its coupling to the biases, so this order gives the time-ordered result.
  const int nb = kBiasDim * static_cast<int>(sites_.size());
  A_.setZero();
  for (int i = 0; i < nb; ++i) A_(i, i) = fixed_[i] ? 1.0 : info0_[i];
  for (std::uint64_t label : order_) {
    TargetState& t = targets_.at(label);
    const Vec6 line = x_.segment<kStateDim>(t.offset);
    const bool straight = t.profile.isZero();
    addPrior(t);  // at the first scan's time, where the block starts
    for (std::size_t g = 0; g < t.scans.size(); ++g) {
      ScanRecord& s = t.scans[g];
      if (g > 0)
        predictInformation(A_, t.offset, s.time_s - t.scans[g - 1].time_s,
                           t.profile.over(t.scans[g - 1].time_s, s.time_s));
      if (straight) s.p0 = line.segment<3>(kPos) + line.segment<3>(kVel) * (s.time_s - t.time_s);
      addObservations(t, s);
    }
  }
  b_lin_ = x_.head(nb);
  ++rebuilds_;
  solveJoint();
}

void AskfEstimator::addTarget(const TargetObservations& obs, TargetState& t, double time_s) {
  // Augment the state: the target starts at its fused reports with a diffuse prior,
  // uncorrelated with the rest.
  const int n = static_cast<int>(x_.size());
  const int nb = kBiasDim * static_cast<int>(sites_.size());
  t.offset = n;
  t.time_s = time_s;
  t.profile = options_.process_noise.of(obs.target);
  Vec6 x0;
  x0 << fusedPosition(sites_, *model_, obs, x_.head(nb)), Vec3::Zero();
  x_.conservativeResize(n + kStateDim);
  x_.segment<kStateDim>(n) = x0;
  Vec6 var;
  const double sp = options_.initial_position_sigma_m, sv = options_.initial_velocity_sigma_mps;
  var << Vec3::Constant(sp * sp), Vec3::Constant(sv * sv);
  if (options_.form == AskfForm::kCovariance) {
    P_.conservativeResize(n + kStateDim, n + kStateDim);
    P_.rightCols<kStateDim>().setZero();
    P_.bottomRows<kStateDim>().setZero();
    P_.block<kStateDim, kStateDim>(n, n) = var.asDiagonal();
    return;
  }
  // Six new rows and columns before the residual one.
  MatX B = MatX::Zero(n + kStateDim + 1, n + kStateDim + 1);
  B.topLeftCorner(n, n) = A_.topLeftCorner(n, n);
  B.block(0, n + kStateDim, n, 1) = A_.block(0, n, n, 1);
  B.block(n + kStateDim, 0, 1, n) = A_.block(n, 0, 1, n);
  B(n + kStateDim, n + kStateDim) = A_(n, n);
  A_ = std::move(B);
  t.x0 = x0;
  addPrior(t);
  order_.push_back(obs.target);
}

void AskfEstimator::addScan(const Scan& scan) {
  checkScanTime(scan.time_s, last_time_);
  const bool info = options_.form == AskfForm::kInformation;
  for (const TargetObservations& obs : groupByTarget(scan, sites_, intake_)) {
    auto [it, fresh] = targets_.try_emplace(obs.target);
    TargetState& t = it->second;
    if (fresh) {
      addTarget(obs, t, scan.time_s);
    } else if (scan.time_s > t.time_s) {
      // Each target is predicted when it is next seen: its transition touches only its own
      // rows and columns, so this is the full filter's prediction, done lazily.
      const double dt = scan.time_s - t.time_s;
      const double sigma = t.profile.over(t.time_s, scan.time_s);
      if (info)
        predictInformation(A_, t.offset, dt, sigma);
      else
        predictCovariance(P_, t.offset, dt, sigma);
      x_.segment<3>(t.offset + kPos) += dt * x_.segment<3>(t.offset + kVel);
      t.time_s = scan.time_s;
    }
    if (!info) {
      updateCovariance(obs, t);
      continue;
    }
    ScanRecord rec;
    rec.time_s = scan.time_s;
    for (const Report* r : obs.reports) rec.reports.push_back(*r);
    if (obs.reference) rec.reference = *obs.reference;
    rec.p0 = x_.segment<3>(t.offset + kPos);  // the predicted position (EKF)
    addObservations(t, rec);
    measurements_ += static_cast<std::int64_t>(rec.reports.size());
    t.scans.push_back(std::move(rec));
  }
  if (!info || targets_.empty()) return;
  solveJoint();
  if (!options_.relinearize) return;
  const int nb = kBiasDim * static_cast<int>(sites_.size());
  for (int it = 0; it < options_.max_iterations; ++it) {
    const double moved = ((x_.head(nb) - b_lin_).cwiseAbs().cwiseQuotient(noise_)).maxCoeff();
    if (!(moved > options_.relinearize_step)) break;
    rebuild();
  }
}

void AskfEstimator::updateCovariance(const TargetObservations& obs, const TargetState& t) {
  // EKF update with the target's reports of this scan, linearised at the predicted state
  // and biases; H has non-zero blocks only at the target's position and the radars' biases.
  const int k = static_cast<int>(obs.reports.size());
  const int m = 3 * k + (obs.reference ? 3 : 0);
  const int n = static_cast<int>(x_.size());
  MatX PHt = MatX::Zero(n, m);
  VecX nu(m);
  MatX R = MatX::Zero(m, m);
  std::vector<Mat3> Jp(static_cast<std::size_t>(k));
  std::vector<Mat3B> Jb(static_cast<std::size_t>(k));
  const Vec3 p = x_.segment<3>(t.offset + kPos);
  for (int i = 0; i < k; ++i) {
    const Report& rep = *obs.reports[static_cast<std::size_t>(i)];
    const RadarSite& s = sites_[static_cast<std::size_t>(rep.radar)];
    const int bo = biasOffset(rep.radar);
    Mat3 J_polar_p, J_y_polar;
    const Vec3 polar = polarFromCommon(s, p, &J_polar_p);
    const Vec3 predicted = model_->distort(polar, x_.segment<kBiasDim>(bo), &Jb[i], &J_y_polar);
    Jp[i] = J_y_polar * J_polar_p;
    Vec3 res = rep.polar - predicted;
    res[kAzimuth] = wrapAngle(res[kAzimuth]);
    nu.segment<3>(3 * i) = res;
    Mat3 Ri = s.sigma.cwiseAbs2().asDiagonal();
    const double e = rep.extra_sigma_m;
    if (e > 0.0) Ri += e * e * Jp[i] * Jp[i].transpose();
    R.block<3, 3>(3 * i, 3 * i) = Ri;
    PHt.middleCols<3>(3 * i) = P_.middleCols<3>(t.offset + kPos) * Jp[i].transpose() +
                               P_.middleCols<kBiasDim>(bo) * Jb[i].transpose();
  }
  if (obs.reference) {
    const int r = 3 * k;
    nu.segment<3>(r) = obs.reference->position - p;
    R.block<3, 3>(r, r) = obs.reference->sigma_m * obs.reference->sigma_m * Mat3::Identity();
    PHt.middleCols<3>(r) = P_.middleCols<3>(t.offset + kPos);
  }
  // S = H P H' + R, row block i of H P H' read off PHt's rows.
  MatX S = R;
  for (int i = 0; i < k; ++i) {
    const int bo = biasOffset(obs.reports[static_cast<std::size_t>(i)]->radar);
    S.middleRows<3>(3 * i) +=
        Jp[i] * PHt.middleRows<3>(t.offset + kPos) + Jb[i] * PHt.middleRows<kBiasDim>(bo);
  }
  if (obs.reference) S.middleRows<3>(3 * k) += PHt.middleRows<3>(t.offset + kPos);
  S = 0.5 * (S + S.transpose()).eval();
  const Eigen::LLT<MatX> llt(S);
  if (llt.info() != Eigen::Success) return;    // cannot happen with R > 0; keep the state
  const MatX Kt = llt.solve(PHt.transpose());  // K' (m x n)
  x_.noalias() += Kt.transpose() * nu;
  P_.noalias() -= PHt * Kt;
  P_ = 0.5 * (P_ + P_.transpose()).eval();
  measurements_ += k;
}

BiasInformation AskfEstimator::information() const {
  const int nb = kBiasDim * static_cast<int>(sites_.size());
  BiasInformation info(static_cast<int>(sites_.size()));
  std::vector<int> free;
  for (int i = 0; i < nb; ++i)
    if (!fixed_[i]) free.push_back(i);
  const int nf = static_cast<int>(free.size());
  MatX Yf(nf, nf);
  if (options_.form == AskfForm::kCovariance) {
    MatX Pf(nf, nf);
    for (int a = 0; a < nf; ++a)
      for (int b = 0; b < nf; ++b) Pf(a, b) = P_(free[a], free[b]);
    Yf = Pf.ldlt().solve(MatX::Identity(nf, nf));
  } else {
    // The biases' marginal information: the Schur complement of all target states, dense.
    const int n = static_cast<int>(x_.size()), nt = n - nb;
    MatX Yb = A_.topLeftCorner(nb, nb);
    if (nt > 0) {
      const MatX Ybt = A_.block(0, nb, nb, nt);
      const Eigen::LDLT<MatX> ldlt(A_.block(nb, nb, nt, nt));
      Yb -= Ybt * ldlt.solve(Ybt.transpose());
    }
    for (int a = 0; a < nf; ++a)
      for (int b = 0; b < nf; ++b) Yf(a, b) = Yb(free[a], free[b]);
  }
  for (int a = 0; a < nf; ++a) {
    Yf(a, a) -= start_info_[free[a]];  // the diffuse start is not data
    for (int b = 0; b < nf; ++b) info.Y(free[a], free[b]) = Yf(a, b);
  }
  info.Y = 0.5 * (info.Y + info.Y.transpose()).eval();
  info.y = info.Y * x_.head(nb);
  info.measurements = measurements_;
  return info;
}

ResidualFit AskfEstimator::residualFit() const {
  // The augmented information's cost at the joint estimate (eq. 19): c - y'x; the diffuse
  // starts add as many pseudo-observations as they add unknowns, so the dof are the scalars
  // of the reports and reference positions.
  if (options_.form != AskfForm::kInformation || measurements_ == 0) return {};
  const auto n = static_cast<Eigen::Index>(x_.size());
  const double chi2 = A_(n, n) - A_.block(0, n, n, 1).col(0).dot(x_);
  return {chi2, 3.0 * static_cast<double>(measurements_ + intake_.references_used)};
}

std::string AskfEstimator::divergenceReason() const {
  BiasEstimate e = solveBias(information(), sites_, fixed_, options_.observability);
  const ResidualFit fit = residualFit();
  return residualTest(e, fit.chi2, fit.dof, options_.residuals);
}

BiasEstimate AskfEstimator::estimate() const {
  BiasEstimate e = solveBias(information(), sites_, fixed_, options_.observability);
  if (e.status == SolveStatus::kNoData) return e;
  const ResidualFit fit = residualFit();
  residualTest(e, fit.chi2, fit.dof, options_.residuals);
  return e;
}

}  // namespace radreg

namespace radreg {

AskfEstimator::State AskfEstimator::state() const {
  State s;
  for (const std::uint64_t label : order_) {
    const TargetState& t = targets_.at(label);
    s.targets.push_back({label, t.offset, t.time_s, t.x0, t.scans});
  }
  s.x = x_;
  s.P = P_;
  s.A = A_;
  s.linearization_point = b_lin_;
  s.measurements = measurements_;
  s.rebuilds = rebuilds_;
  s.intake = intake_;
  s.last_time_s = last_time_;
  return s;
}

void AskfEstimator::restore(const State& s) {
  const int m = static_cast<int>(sites_.size());
  const int nb = kBiasDim * m;
  const int n = nb + kStateDim * static_cast<int>(s.targets.size());
  checkVector("x", s.x, n);
  checkVector("linearization_point", s.linearization_point, nb);
  if (options_.form == AskfForm::kCovariance) {
    checkMatrix("P", s.P, n, n);
    checkSymmetric("P", s.P);
    if (s.A.size() != 0) throw InputError("A", "must be empty for the covariance form");
  } else {
    checkMatrix("A", s.A, n + 1, n + 1);
    checkSymmetric("A", s.A);
    if (s.P.size() != 0) throw InputError("P", "must be empty for the information form");
  }
  s.intake.validate("intake");
  if (s.measurements < 0) throw InputError("measurements", "must be >= 0");
  if (s.rebuilds < 0) throw InputError("rebuilds", "must be >= 0");
  if (!(std::isfinite(s.last_time_s) ||
        (s.last_time_s < 0 && std::isinf(s.last_time_s) && s.targets.empty())))
    throw InputError("last_time_s", "must be finite (or -inf before the first scan)");
  std::unordered_map<std::uint64_t, TargetState> targets;
  std::vector<std::uint64_t> order;
  for (std::size_t i = 0; i < s.targets.size(); ++i) {
    const State::Target& st = s.targets[i];
    const std::string f = "targets[" + std::to_string(i) + "]";
    if (st.offset != nb + kStateDim * static_cast<int>(i))
      throw InputError(f + ".offset", "must be " +
                                          std::to_string(nb + kStateDim * static_cast<int>(i)) +
                                          " (targets in the order of their offsets), got " +
                                          std::to_string(st.offset));
    if (!std::isfinite(st.time_s) || st.time_s > s.last_time_s)
      throw InputError(f + ".time_s", "must be finite and not after last_time_s");
    if (!st.x0.allFinite()) throw InputError(f + ".x0", "must be finite");
    if (options_.form == AskfForm::kCovariance && !st.scans.empty())
      throw InputError(f + ".scans", "must be empty for the covariance form");
    for (std::size_t k = 0; k < st.scans.size(); ++k) {
      const ScanRecord& rec = st.scans[k];
      const std::string fk = f + ".scans[" + std::to_string(k) + "]";
      if (!std::isfinite(rec.time_s) || !rec.p0.allFinite())
        throw InputError(fk, "must have a finite time and position");
      for (const Report& r : rec.reports)
        if (r.radar < 0 || r.radar >= m || !r.polar.allFinite() ||
            !(std::isfinite(r.extra_sigma_m) && r.extra_sigma_m >= 0.0))
          throw InputError(fk + ".reports", "a report of no radar of the network, or not finite");
      if (rec.reference && !(rec.reference->position.allFinite() && rec.reference->sigma_m > 0.0 &&
                             std::isfinite(rec.reference->sigma_m)))
        throw InputError(fk + ".reference", "must have a finite position and a sigma > 0");
    }
    TargetState t;
    t.offset = st.offset;
    t.time_s = st.time_s;
    t.profile = options_.process_noise.of(st.label);
    t.x0 = st.x0;
    t.scans = st.scans;
    if (!targets.emplace(st.label, std::move(t)).second)
      throw InputError(f + ".label", "a target given twice");
    order.push_back(st.label);
  }
  targets_ = std::move(targets);
  order_ = std::move(order);
  x_ = s.x;
  P_ = s.P;
  A_ = s.A;
  b_lin_ = s.linearization_point;
  measurements_ = s.measurements;
  rebuilds_ = s.rebuilds;
  intake_ = s.intake;
  last_time_ = s.last_time_s;
}

}  // namespace radreg
