#include "radreg/engine/dynamic_estimator.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cassert>
#include <cmath>
#include <limits>
#include <sstream>

#include "detail/clock_gauge.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/engine/target_scan.hpp"

namespace radreg {

// ---------------------------------------------------------------------------------------------
// TargetInformation

TargetInformation::TargetInformation(double time_s)
    : A_(MatX::Zero(kStateDim + 1, kStateDim + 1)), time_(time_s) {}

int TargetInformation::slot(RadarIndex r) {
  const auto it = std::lower_bound(radars_.begin(), radars_.end(), r);
  const int pos = static_cast<int>(it - radars_.begin());
  if (it != radars_.end() && *it == r) return pos;
  // Insert three zero rows and columns at the radar's sorted place.
  const int at = biasRow(pos);
  const int n = static_cast<int>(A_.rows());
  MatX B = MatX::Zero(n + kBiasDim, n + kBiasDim);
  auto map = [&](int i) { return i < at ? i : i + kBiasDim; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) B(map(i), map(j)) = A_(i, j);
  A_ = std::move(B);
  radars_.insert(it, r);
  return pos;
}

TargetInformation TargetInformation::fromParts(Parts parts, int num_radars,
                                               const std::string& field) {
  checkRadarList(field + ".radars", parts.radars, num_radars);
  const int n = kStateDim + kBiasDim * static_cast<int>(parts.radars.size()) + 1;
  checkMatrix(field + ".A", parts.A, n, n);
  checkSymmetric(field + ".A", parts.A);
  if (!std::isfinite(parts.time_s)) throw InputError(field + ".time_s", "must be finite");
  if (parts.observations < 0)
    throw InputError(field + ".observations",
                     "must be >= 0, got " + std::to_string(parts.observations));
  TargetInformation t(parts.time_s);
  t.A_ = std::move(parts.A);
  t.radars_ = std::move(parts.radars);
  t.scalars_ = parts.observations;
  return t;
}

void TargetInformation::predictTo(double time_s, double sigma_mps2, const Vec6& shift) {
  assert(time_s >= time_);
  if (time_s > time_) {
    predictInformation(A_, time_s - time_, sigma_mps2);
    if (shift != Vec6::Zero()) shiftInformation(A_, kPos, residualRow(), shift);
  }
  time_ = time_s;
}

namespace {

// A += [H, y]' W [H, y] with H = [J_y_s at the N state rows from p, J_y_b at b].
template <int N>
void addBlocks(MatX& A, int p, int b, int r, const Eigen::Matrix<double, 3, N>& J_y_s,
               const Mat3B& J_y_b, const Mat3& W, const Vec3& y) {
  const Eigen::Matrix<double, N, 3> StW = J_y_s.transpose() * W;
  const Eigen::Matrix<double, kBiasDim, 3> BtW = J_y_b.transpose() * W;
  A.block<N, N>(p, p) += StW * J_y_s;
  const Eigen::Matrix<double, N, kBiasDim> sb = StW * J_y_b;
  A.block<N, kBiasDim>(p, b) += sb;
  A.block<kBiasDim, N>(b, p) += sb.transpose();
  A.block<kBiasDim, kBiasDim>(b, b) += BtW * J_y_b;
  const Eigen::Matrix<double, N, 1> sy = StW * y;
  const BiasVec by = BtW * y;
  A.block<N, 1>(p, r) += sy;
  A.block<1, N>(r, p) += sy.transpose();
  A.block<kBiasDim, 1>(b, r) += by;
  A.block<1, kBiasDim>(r, b) += by.transpose();
  A(r, r) += y.dot(W * y);
}

}  // namespace

void addObservationBlocks(MatX& A, int p, int b, int r, const Mat3& J_y_p, const Mat3B& J_y_b,
                          const Mat3& W, const Vec3& y, double tau) {
  static_assert(kVel == kPos + 3, "the velocity follows the position");
  if (tau == 0.0) {
    addBlocks<3>(A, p, b, r, J_y_p, J_y_b, W, y);
    return;
  }
  // Eq. 4c: the report saw the target tau earlier, at p - tau v.
  Mat36 J_y_x;
  J_y_x << J_y_p, -tau * J_y_p;
  addBlocks<6>(A, p, b, r, J_y_x, J_y_b, W, y);
}

void addPositionBlocks(MatX& A, int p, int r, const Mat3& W, const Vec3& position) {
  A.block<3, 3>(p, p) += W;
  const Vec3 wp = W * position;
  A.block<3, 1>(p, r) += wp;
  A.block<1, 3>(r, p) += wp.transpose();
  A(r, r) += position.dot(wp);
}

void TargetInformation::addRadarObservation(int slot, const Mat3& J_y_p, const Mat3B& J_y_b,
                                            const Mat3& W, const Vec3& y, double tau) {
  addObservationBlocks(A_, kPos, biasRow(slot), residualRow(), J_y_p, J_y_b, W, y, tau);
  scalars_ += 3;
}

void TargetInformation::addPositionObservation(const Vec3& position, double sigma_m) {
  addPositionBlocks(A_, kPos, residualRow(), Mat3::Identity() / (sigma_m * sigma_m), position);
  scalars_ += 3;
}

Mat6 stateBlockInverse(const Mat6& Y, int* rank) {
  // Scaled by the diagonal so that metres and metres per second compare fairly; eigenvalues
  // below 1e-10 of the largest are the state directions the data do not fix.
  Vec6 s;
  for (int i = 0; i < kStateDim; ++i) s[i] = Y(i, i) > 0.0 ? 1.0 / std::sqrt(Y(i, i)) : 0.0;
  const Mat6 B = s.asDiagonal() * Y * s.asDiagonal();
  // Fast path for a well-conditioned block (every target after its second scan): the Cholesky
  // inverse, accepted when the 1-norm condition number it gives is below 1e10. A singular one
  // (a target seen once: its velocity is unknown) fails it and takes the rank-revealing eigen
  // path.
  if (s.minCoeff() > 0.0) {
    const Eigen::LLT<Mat6> llt(B);
    if (llt.info() == Eigen::Success) {
      const Mat6 Binv = llt.solve(Mat6::Identity());
      const double cond =
          B.cwiseAbs().colwise().sum().maxCoeff() * Binv.cwiseAbs().colwise().sum().maxCoeff();
      if (cond < 1e10) {
        if (rank) *rank = kStateDim;
        return s.asDiagonal() * Binv * s.asDiagonal();
      }
    }
  }
  const Eigen::SelfAdjointEigenSolver<Mat6> eig(B);
  const Vec6& lam = eig.eigenvalues();
  const double top = lam.maxCoeff();
  Vec6 inv = Vec6::Zero();
  int k = 0;
  for (int i = 0; i < kStateDim; ++i)
    if (top > 0.0 && lam[i] > 1e-10 * top) {
      inv[i] = 1.0 / lam[i];
      ++k;
    }
  if (rank) *rank = k;
  const Mat6 V = s.asDiagonal() * eig.eigenvectors();
  return V * inv.asDiagonal() * V.transpose();
}

LocalInformation TargetInformation::marginal() const {
  Vec6 x;
  bool determined = false;
  return marginal(VecX::Zero(kBiasDim * static_cast<int>(radars_.size())), x, determined);
}

LocalInformation TargetInformation::marginal(const VecX& b_local, Vec6& x, bool& determined) const {
  const int nb = kBiasDim * static_cast<int>(radars_.size());
  const int r = residualRow();
  const Mat6 Yxx = A_.topLeftCorner<kStateDim, kStateDim>();
  int rank = 0;
  const Mat6 inv = stateBlockInverse(Yxx, &rank);
  determined = rank == kStateDim;
  if (determined)
    x = inv * (A_.block<kStateDim, 1>(0, r) - A_.block(0, kStateDim, kStateDim, nb) * b_local);
  const MatX Ybx = A_.block(kStateDim, 0, nb, kStateDim);
  const MatX G = Ybx * inv;  // nb x 6
  LocalInformation out;
  out.radars = radars_;
  // Eq. 17: the Schur complement of the state.
  out.Y = A_.block(kStateDim, kStateDim, nb, nb) - G * Ybx.transpose();
  out.Y = 0.5 * (out.Y + out.Y.transpose()).eval();
  out.y = A_.block(kStateDim, r, nb, 1) - G * A_.block<kStateDim, 1>(0, r);
  out.measurements = scalars_ / 3;
  return out;
}

bool TargetInformation::conditionalState(const VecX& b_local, Vec6& x) const {
  int rank = 0;
  const Mat6 inv = stateBlockInverse(A_.topLeftCorner<kStateDim, kStateDim>(), &rank);
  if (rank < kStateDim) return false;
  const int nb = kBiasDim * static_cast<int>(radars_.size());
  x = inv *
      (A_.block<kStateDim, 1>(0, residualRow()) - A_.block(0, kStateDim, kStateDim, nb) * b_local);
  return true;
}

Mat6 TargetInformation::stateCovariance() const {
  return stateBlockInverse(A_.topLeftCorner<kStateDim, kStateDim>(), nullptr);
}

double TargetInformation::conditionalCost(const VecX& b_local, int* state_rank) const {
  const int nb = kBiasDim * static_cast<int>(radars_.size());
  VecX u(nb + 1);
  u << b_local, -1.0;
  const Vec6 a = A_.block(0, kStateDim, kStateDim, nb + 1) * u;
  const Mat6 inv = stateBlockInverse(A_.topLeftCorner<kStateDim, kStateDim>(), state_rank);
  const double c = u.dot(A_.block(kStateDim, kStateDim, nb + 1, nb + 1) * u) - a.dot(inv * a);
  return std::max(c, 0.0);
}

// ---------------------------------------------------------------------------------------------
// Options and consistency

void DynamicOptions::validate(std::size_t num_radars) const {
  auto bad = [](const std::string& field, double v, const char* what) {
    std::ostringstream os;
    os << what << ", got " << v;
    throw InputError(field, os.str());
  };
  process_noise.validate();
  if (!(relinearize_step > 0.0)) bad("relinearize_step", relinearize_step, "must be > 0");
  if (max_iterations < 0) bad("max_iterations", max_iterations, "must be >= 0");
  if (!(consistency_alpha > 0.0 && consistency_alpha < 1.0))
    bad("consistency_alpha", consistency_alpha, "must be in (0, 1)");
  if (!(retire_after_s > 0.0)) bad("retire_after_s", retire_after_s, "must be > 0");
  if (max_open_targets < 1)
    bad("max_open_targets", static_cast<double>(max_open_targets), "must be >= 1");
  observability.validate();
  divergence.validate();
  validatePriors(priors, num_radars);
  prior.validate(kBiasDim * static_cast<int>(num_radars));
  if (earth_centre_m && !earth_centre_m->allFinite())
    throw InputError("earth_centre_m", "must be finite");
}

std::string MotionConsistency::briefReport() const {
  std::ostringstream os;
  os << "motion model " << (flagged ? "REJECTED" : "consistent") << ": chi2 " << chi2 << " on "
     << dof << " dof, p " << p_value << " (alpha " << alpha << "); " << targets_flagged << " of "
     << targets << " targets fail alone";
  return os.str();
}

// ---------------------------------------------------------------------------------------------
// DynamicEstimator

namespace {

// One stored observation: a radar report, or (radar kOwnPosition) a cooperative target's own
// position report, kept so that the target can be linearised again.
constexpr RadarIndex kOwnPosition = -1;
struct Entry {
  RadarIndex radar = 0;
  Vec3 value = Vec3::Zero();  // polar report, or ENU position
  double var = 0.0;           // extra isotropic ENU variance, or the position's variance
};

// Information-weighted fusion of bias-corrected reports (eq. 7 for any number of radars).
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

}  // namespace

std::vector<TargetObservations> groupByTarget(const Scan& scan, const std::vector<RadarSite>& sites,
                                              IntakeCounts& intake) {
  const std::size_t nr = scan.reports.size();
  intake.received += static_cast<std::int64_t>(nr);
  std::vector<const Report*> keep;
  keep.reserve(nr);
  for (const Report& r : scan.reports) {
    if (const ReportFault f = checkReport(r, sites); f != ReportFault::kNone)
      intake.reject(f);
    else
      keep.push_back(&r);
  }
  std::stable_sort(keep.begin(), keep.end(), [](const Report* a, const Report* b) {
    return a->target != b->target ? a->target < b->target : a->radar < b->radar;
  });
  std::vector<const ReferenceReport*> refs;
  intake.references_received += static_cast<std::int64_t>(scan.references.size());
  for (const ReferenceReport& r : scan.references) {
    if (r.position.allFinite() && r.sigma_m > 0.0)
      refs.push_back(&r);
    else
      ++intake.references_rejected_invalid;
  }
  std::stable_sort(
      refs.begin(), refs.end(),
      [](const ReferenceReport* a, const ReferenceReport* b) { return a->target < b->target; });
  std::vector<TargetObservations> out;
  constexpr std::uint64_t kEnd = std::numeric_limits<std::uint64_t>::max();
  std::size_t i = 0, j = 0;
  while (i < keep.size() || j < refs.size()) {
    TargetObservations o;
    o.target = std::min(i < keep.size() ? keep[i]->target : kEnd,
                        j < refs.size() ? refs[j]->target : kEnd);
    for (; i < keep.size() && keep[i]->target == o.target; ++i) {
      if (!o.reports.empty() && o.reports.back()->radar == keep[i]->radar) {
        ++intake.rejected_duplicate;  // a second report of one radar for one target
        continue;
      }
      o.reports.push_back(keep[i]);
      ++intake.used;
    }
    for (; j < refs.size() && refs[j]->target == o.target; ++j) {
      if (o.reference) {
        ++intake.references_rejected_duplicate;
        continue;
      }
      o.reference = refs[j];
      ++intake.references_used;
    }
    out.push_back(std::move(o));
  }
  return out;
}

LinearizedReport linearizeReport(const RadarSite& s, const BiasModel& model, const Vec3& polar,
                                 double extra_var, const Vec6& x0, const BiasVec& b0) {
  LinearizedReport l;
  const Vec3 p0 = x0.segment<3>(kPos), v0 = x0.segment<3>(kVel);
  l.tau = b0[kTimeOffset];
  // Eq. 4c: the radar measured the target where it was tau before the stamp.
  Mat3 J_polar_p, J_y_polar;
  const Vec3 polar0 = polarFromCommon(s, measuredPosition(p0, v0, l.tau), &J_polar_p);
  const Vec3 predicted = model.distort(polar0, b0, &l.J_y_b, &J_y_polar);
  l.J_y_p = J_y_polar * J_polar_p;
  l.J_y_b.col(kTimeOffset) = -l.J_y_p * v0;
  Vec3 res = polar - predicted;
  res[kAzimuth] = wrapAngle(res[kAzimuth]);
  // Absolute form (eq. 19): y~ = res + H_x x0 + H_b b0 = H_x x + H_b b + w, with
  // H_x x = J_y_p (p - tau v).
  l.y = res + l.J_y_p * measuredPosition(p0, v0, l.tau) + l.J_y_b * b0;
  l.W = s.sigma.cwiseAbs2().cwiseInverse().asDiagonal();
  if (extra_var > 0.0) {
    // A time-aligned track report's extra ENU noise, carried into polar.
    Mat3 R = s.sigma.cwiseAbs2().asDiagonal();
    R += extra_var * l.J_y_p * l.J_y_p.transpose();
    l.W = R.inverse();
  }
  return l;
}

void checkScanTime(double time_s, double& last_time_s) {
  if (!std::isfinite(time_s)) throw InputError("scan.time_s", "must be finite");
  if (time_s < last_time_s) {
    std::ostringstream os;
    os << "scans must come in time order (the motion model runs forward): " << time_s << " s after "
       << last_time_s << " s";
    throw InputError("scan.time_s", os.str());
  }
  last_time_s = time_s;
}

Vec3 fusedPosition(const std::vector<RadarSite>& sites, const BiasModel& model,
                   const TargetObservations& obs, const VecX& b, Mat3* covariance) {
  PositionFusion f;
  for (const Report* r : obs.reports)
    f.addRadar(sites[static_cast<std::size_t>(r->radar)], model, r->polar,
               b.segment<kBiasDim>(biasOffset(r->radar)), r->extra_sigma_m * r->extra_sigma_m);
  if (obs.reference)
    f.addPosition(obs.reference->position, obs.reference->sigma_m * obs.reference->sigma_m);
  if (covariance) *covariance = f.W_sum.inverse();
  return f.solve();
}

struct DynamicEstimator::Target {
  std::uint64_t label = 0;
  ProcessNoiseProfile profile;
  std::vector<Entry> entries;
  std::vector<double> times;          // per scan of this target
  std::vector<std::uint32_t> starts;  // first entry of each scan; one past the end at back
  TargetInformation info;
  LocalInformation local;              // info.marginal(), refreshed after every change
  std::vector<RadarIndex> lin_radars;  // biases at the last (re)linearisation
  VecX lin_b;
  Vec6 state = Vec6::Zero();  // the state at info.time() given the biases then
  bool has_state = false;
  std::vector<Vec6> smooth;    // with process noise: last smoothed states
  std::optional<Vec3> centre;  // of a curved earth: the targets fly level (eq. 16b)
  std::vector<Vec6> shifts;    // the known state change into each scan, at its last prediction
  // Some radar estimates its time offset: the velocity enters the linearisation only once it
  // is significant (moving), else a target at rest would show the offsets its velocity noise
  // makes up (eq. 4c).
  bool gate = false;
  bool moving = true;

  // Whether the velocity of the state x at info.time() differs from zero beyond its noise:
  // v' P_vv^-1 v above the chi-square 3-dof quantile at 1e-3.
  void noteMotion(const Vec6& x, bool determined) {
    if (!gate) return;
    moving = false;
    if (!determined) return;
    const Mat3 P = info.stateCovariance().block<3, 3>(kVel, kVel);
    const Eigen::LDLT<Mat3> ldlt(P);
    const Vec3 v = x.segment<3>(kVel);
    moving = ldlt.info() == Eigen::Success && v.dot(ldlt.solve(v)) > kMovingChi2;
  }
  static constexpr double kMovingChi2 = 16.27;

  // The known state change from the state at info.time() to `t` (level flight), or zero.
  Vec6 shiftTo(double t) const {
    if (!centre || !has_state) return Vec6::Zero();
    return accelerationShift(levelFlightAcceleration(state, *centre), t - info.time());
  }

  void refresh(const VecX& b) {
    local = info.marginal(localBias(b), state, has_state);
    noteMotion(state, has_state);
  }

  VecX localBias(const VecX& b) const {
    VecX out(kBiasDim * info.radars().size());
    for (std::size_t i = 0; i < info.radars().size(); ++i)
      out.segment<kBiasDim>(kBiasDim * static_cast<int>(i)) =
          b.segment<kBiasDim>(biasOffset(info.radars()[i]));
    return out;
  }

  void snapshot(const VecX& b) {
    lin_radars = info.radars();
    lin_b = localBias(b);
  }

  // Information-weighted fusion of scan g's bias-corrected reports: the linearisation point of
  // a target whose state the data do not fix yet.
  Vec3 fusedPosition(std::size_t g, const VecX& b, const std::vector<RadarSite>& sites,
                     const BiasModel& model) const {
    PositionFusion f;
    for (std::uint32_t e = starts[g]; e < starts[g + 1]; ++e) {
      const Entry& en = entries[e];
      if (en.radar == kOwnPosition)
        f.addPosition(en.value, en.var);
      else
        f.addRadar(sites[static_cast<std::size_t>(en.radar)], model, en.value,
                   b.segment<kBiasDim>(biasOffset(en.radar)), en.var);
    }
    return f.solve();
  }

  // Predicts to scan g and adds its observations, each linearised at x0 (eq. 19): `given`
  // if set, else the last scan's state predicted, else the fused reports at rest (the velocity
  // is not known yet: the time offsets go unseen until the target is linearised again).
  void addScanObservations(std::size_t g, const VecX& b, const std::vector<RadarSite>& sites,
                           const BiasModel& model, const Vec6* given) {
    const Vec6 shift = g > 0 ? shiftTo(times[g]) : Vec6::Zero();
    if (shifts.size() < times.size()) shifts.resize(times.size(), Vec6::Zero());
    shifts[g] = shift;
    info.predictTo(times[g], profile.over(info.time(), times[g]), shift);
    for (std::uint32_t e = starts[g]; e < starts[g + 1]; ++e)
      if (entries[e].radar != kOwnPosition) info.slot(entries[e].radar);
    Vec6 x0 = Vec6::Zero();
    if (given) {
      x0 = *given;
    } else if (has_state && g > 0) {
      // The last scan's state, predicted (the mean moves with F whatever the process noise).
      x0.segment<3>(kPos) = state.segment<3>(kPos) +
                            state.segment<3>(kVel) * (times[g] - times[g - 1]) +
                            shift.segment<3>(kPos);
      x0.segment<3>(kVel) = state.segment<3>(kVel) + shift.segment<3>(kVel);
    } else {
      x0.segment<3>(kPos) = fusedPosition(g, b, sites, model);
    }
    if (!moving) x0.segment<3>(kVel).setZero();
    for (std::uint32_t e = starts[g]; e < starts[g + 1]; ++e) {
      const Entry& en = entries[e];
      if (en.radar == kOwnPosition) {
        info.addPositionObservation(en.value, std::sqrt(en.var));
        continue;
      }
      const LinearizedReport l =
          linearizeReport(sites[static_cast<std::size_t>(en.radar)], model, en.value, en.var, x0,
                          b.segment<kBiasDim>(biasOffset(en.radar)));
      info.addRadarObservation(info.slot(en.radar), l.J_y_p, l.J_y_b, l.W, l.y, l.tau);
    }
  }

  // One forward pass over the stored scans at `b`, linearised at the states `points` where
  // given (NaN: not given). With `smoothed`, also the fixed-interval smoothed states given `b`
  // (Rauch-Tung-Striebel on the state conditional on the biases, eq. 21), NaN where the
  // state is not yet determined.
  void forward(const VecX& b, const std::vector<RadarSite>& sites, const BiasModel& model,
               const std::vector<Vec6>* points, std::vector<Vec6>* smoothed) {
    info = TargetInformation(times.front());
    has_state = false;
    const std::size_t n = times.size();
    std::vector<Vec6> xf(smoothed ? n : 0);
    std::vector<Mat6> Pf(smoothed ? n : 0);
    std::vector<char> ok(smoothed ? n : 0, 0);
    for (std::size_t g = 0; g < n; ++g) {
      const Vec6* given = points && (*points)[g].allFinite() ? &(*points)[g] : nullptr;
      addScanObservations(g, b, sites, model, given);
      // The state is needed to smooth, or to predict the next scan's point when not given;
      // the marginal at the end is the caller's.
      const bool next_given = g + 1 < n && points && (*points)[g + 1].allFinite();
      // Level flight needs the state at every scan for the next one's known acceleration.
      if (!smoothed && (g + 1 == n || (next_given && !centre))) continue;
      has_state = info.conditionalState(localBias(b), state);
      if (smoothed && has_state) {
        xf[g] = state;
        Pf[g] = info.stateCovariance();
        ok[g] = 1;
      }
    }
    if (!smoothed) return;
    smoothed->assign(n, Vec6::Constant(std::numeric_limits<double>::quiet_NaN()));
    if (!ok[n - 1]) return;
    Vec6 xs = xf[n - 1];
    smoothed->back() = xs;
    for (std::size_t g = n - 1; g-- > 0;) {
      if (!ok[g]) break;
      const double dt = times[g + 1] - times[g];
      Mat6 F = Mat6::Identity();
      F.block<3, 3>(kPos, kVel) = dt * Mat3::Identity();
      const auto G = processNoiseInput(dt);
      const double q = profile.over(times[g], times[g + 1]);
      const Mat6 Pp = F * Pf[g] * F.transpose() + q * q * G * G.transpose();
      const Mat6 C = Pf[g] * F.transpose() * Pp.ldlt().solve(Mat6::Identity());
      xs = xf[g] + C * (xs - (F * xf[g] + shifts[g + 1]));
      (*smoothed)[g] = xs;
    }
  }

  // Rebuilds the filter from the stored reports at `b`, linearised at the target's smoothed
  // states given `b`: on a straight line, the line the filter ends with; with process noise,
  // a forward pass and its RTS smoother, then the pass that is kept.
  void replay(const VecX& b, const std::vector<RadarSite>& sites, const BiasModel& model) {
    std::vector<Vec6> points;
    Vec6 x;
    if (profile.isZero() && info.conditionalState(localBias(b), x)) {
      noteMotion(x, true);
      // The line (or, in level flight, the parabola) the filter ends with.
      const Vec3 a = centre ? levelFlightAcceleration(x, *centre) : Vec3::Zero();
      points.resize(times.size());
      for (std::size_t g = 0; g < times.size(); ++g) {
        const double dt = times[g] - info.time();
        points[g] << x.segment<3>(kPos) + x.segment<3>(kVel) * dt + 0.5 * dt * dt * a,
            x.segment<3>(kVel) + dt * a;
      }
    } else if (!profile.isZero()) {
      forward(b, sites, model, smooth.size() == times.size() ? &smooth : nullptr, &points);
      smooth = points;
    }
    forward(b, sites, model, points.empty() ? nullptr : &points, nullptr);
    refresh(b);
    snapshot(b);
  }
};

DynamicEstimator::DynamicEstimator(std::vector<RadarSite> sites,
                                   std::shared_ptr<const BiasModel> model, DynamicOptions options,
                                   const Parallel& parallel)
    : sites_(std::move(sites)),
      model_(std::move(model)),
      options_(std::move(options)),
      parallel_(parallel),
      guard_(options_.divergence) {
  validateSites(sites_);
  options_.validate(sites_.size());
  const int dim = kBiasDim * static_cast<int>(sites_.size());
  noise_ = noiseScale(sites_);
  prior_ = priorTerm(options_.priors, options_.prior, dim);
  fixed_ = referenceMask(options_.priors, dim);
  for (int i = kTimeOffset; i < dim; i += kBiasDim) time_offsets_ = time_offsets_ || !fixed_[i];
  total_ = BiasInformation(static_cast<int>(sites_.size()));
  retired_ = total_;
  b_lin_ = VecX::Zero(dim);
  solve();
}

bool DynamicEstimator::jumped(const Target& t, const TargetObservations& obs, double time_s) const {
  if (!t.has_state || t.times.size() < 2) return false;
  Mat3 P_fused;
  const Vec3 fused = fusedPosition(sites_, *model_, obs, b_lin_, &P_fused);
  const Vec3 last = t.fusedPosition(t.times.size() - 1, b_lin_, sites_, *model_);
  const double dt = std::max(0.0, time_s - t.times.back());
  // However it turns, a target covers at most its speed (plus what the hardest acceleration
  // adds, plus six sigmas of the speed) times the time, between two fused positions known to
  // six sigmas each. A straight-line fit of a turning target keeps its speed, not its line.
  const Mat3 P_vv = t.info.stateCovariance().block<3, 3>(kVel, kVel);
  const auto sd = [](double trace) {
    return std::isfinite(trace) && trace > 0.0 ? std::sqrt(trace) : 0.0;
  };
  const double speed = t.state.segment<3>(kVel).norm() + 6.0 * sd(P_vv.trace());
  const double reach = (speed + kMaxTargetAccelerationMps2 * dt) * dt + 12.0 * sd(P_fused.trace());
  const double d = (fused - last).norm();
  return std::isfinite(d) && std::isfinite(speed) && d > reach;
}

void DynamicEstimator::retire(double now_s, const std::vector<char>* also) {
  // Which go: the targets silent for retire_after_s, then, past max_open_targets, those of the
  // rest silent the longest (ties by label: the same choice on any schedule).
  std::vector<char> go(targets_.size(), 0);
  std::vector<std::size_t> open;
  for (std::size_t k = 0; k < targets_.size(); ++k) {
    if (now_s - targets_[k]->times.back() > options_.retire_after_s || (also && (*also)[k]))
      go[k] = 1;
    else
      open.push_back(k);
  }
  const auto limit = static_cast<std::size_t>(options_.max_open_targets);
  if (open.size() > limit) {
    const std::size_t excess = open.size() - limit;
    std::nth_element(open.begin(), open.begin() + static_cast<std::ptrdiff_t>(excess - 1),
                     open.end(), [&](std::size_t a, std::size_t b) {
                       const Target &ta = *targets_[a], &tb = *targets_[b];
                       return ta.times.back() != tb.times.back() ? ta.times.back() < tb.times.back()
                                                                 : ta.label < tb.label;
                     });
    for (std::size_t i = 0; i < excess; ++i) go[open[i]] = 1;
    retired_for_limit_ += static_cast<std::int64_t>(excess);
  }
  // Targets in index order; each retired one's information joins retired_ in that order, so
  // the sums do not depend on the schedule.
  std::size_t kept = 0;
  bool any = false;
  for (std::size_t k = 0; k < targets_.size(); ++k) {
    Target& t = *targets_[k];
    if (go[k]) {
      mergeLocal(t.local, retired_);
      int rank = 0;
      const double c = t.info.conditionalCost(t.localBias(b_lin_), &rank);
      const double dof = static_cast<double>(t.info.observations() - rank);
      if (dof > 0.0) {
        retired_chi2_ += c;
        retired_dof_ += dof;
        ++retired_tested_;
        const boost::math::chi_squared d(dof);
        if (boost::math::cdf(boost::math::complement(d, c)) < options_.consistency_alpha)
          ++retired_flagged_;
      }
      index_.erase(t.label);
      ++retired_targets_;
      any = true;
      continue;
    }
    if (kept != k) {
      targets_[kept] = std::move(targets_[k]);
      index_[targets_[kept]->label] = kept;
    }
    ++kept;
  }
  targets_.resize(kept);
  if (any) targets_.shrink_to_fit();
}

DynamicEstimator::~DynamicEstimator() = default;

std::size_t DynamicEstimator::numTargets() const { return targets_.size(); }

BiasInformation DynamicEstimator::information() const { return total_; }

void DynamicEstimator::solve() {
  // The sum over targets in target order (eq. 20): the same bits for any schedule.
  total_ = retired_;
  for (const auto& t : targets_) mergeLocal(t->local, total_);
  // Cooperative targets' own reports carry the network's time: no gauge then.
  std::vector<bool> anchors;
  const std::vector<bool> relative =
      time_offsets_ && intake_.references_used == 0
          ? detail::removeClockGauge(total_, fixed_, noise_, anchors)
          : std::vector<bool>(static_cast<std::size_t>(total_.dim()), false);
  BiasInformation with_prior = total_;
  with_prior.Y += prior_.Y;
  with_prior.y += prior_.y;
  estimate_ = solveBias(with_prior, sites_, fixed_, options_.observability);
  // Linearised only at components that passed the observability test: a minimum-norm value of
  // one that did not is no estimate (docs/model.md sec. 5).
  for (int i = 0; i < b_lin_.size(); ++i)
    if (estimate_.observable[i] && std::isfinite(estimate_.mean[i])) b_lin_[i] = estimate_.mean[i];
  // The relative clocks (eq. 4d) are linearised in the gauge where each group's first clock
  // stays at zero, where the difference to it is observable: every point along the gauge is
  // the same network, and this one keeps the clocks' differences, which the data fix (left at
  // zero, the targets' states and the residual test of sec. 21 would carry a misfit of those
  // differences times the targets' speeds). The other components are the same in either gauge.
  if (std::find(relative.begin(), relative.end(), true) != relative.end()) {
    std::vector<bool> anchored = fixed_;
    for (std::size_t i = 0; i < anchored.size(); ++i) anchored[i] = anchored[i] || anchors[i];
    const BiasEstimate rel = solveBias(with_prior, sites_, anchored, options_.observability);
    for (std::size_t i = 0; i < relative.size(); ++i)
      if (relative[i] && !anchors[i] && !estimate_.observable[i]) {  // (a prior fixes it)
        const auto k = static_cast<Eigen::Index>(i);
        b_lin_[k] = rel.observable[i] && std::isfinite(rel.mean[k]) ? rel.mean[k] : b_lin_[k];
      }
  }
}

void DynamicEstimator::addScan(const Scan& scan) {
  checkScanTime(scan.time_s, last_time_);
  if (std::isfinite(options_.retire_after_s) ||
      targets_.size() > static_cast<std::size_t>(options_.max_open_targets))
    retire(scan.time_s);
  // Intake: every report is used or counted as rejected with its reason. Each target's
  // observations become one new scan of that target.
  const std::vector<TargetObservations> groups = groupByTarget(scan, sites_, intake_);
  if (options_.split_jumps) {
    // A label that jumped is another aircraft: its old target is retired before the scan.
    // One task per group (each reads its own target), flags written by index.
    std::vector<char> jump(groups.size(), 0);
    parallel_.forRange(groups.size(), 16, [&](std::size_t b0, std::size_t b1) {
      for (std::size_t g = b0; g < b1; ++g) {
        const auto it = index_.find(groups[g].target);
        jump[g] = it != index_.end() && jumped(*targets_[it->second], groups[g], scan.time_s);
      }
    });
    std::vector<char> split(targets_.size(), 0);
    std::int64_t splits = 0;
    for (std::size_t g = 0; g < groups.size(); ++g)
      if (jump[g]) {
        split[index_.at(groups[g].target)] = 1;
        ++splits;
      }
    if (splits > 0) {
      retire(scan.time_s, &split);
      label_splits_ += splits;
    }
  }
  std::vector<std::size_t> touched;
  touched.reserve(groups.size());
  for (const TargetObservations& o : groups) {
    auto [it, fresh] = index_.try_emplace(o.target, targets_.size());
    if (fresh) {
      auto t = std::make_unique<Target>();
      t->label = o.target;
      t->profile = options_.process_noise.of(o.target);
      t->centre = options_.earth_centre_m;
      t->gate = time_offsets_;
      t->info = TargetInformation(scan.time_s);
      t->starts.push_back(0);
      targets_.push_back(std::move(t));
    }
    Target& t = *targets_[it->second];
    for (const Report* r : o.reports)
      t.entries.push_back({r->radar, r->polar, r->extra_sigma_m * r->extra_sigma_m});
    if (o.reference)
      t.entries.push_back(
          {kOwnPosition, o.reference->position, o.reference->sigma_m * o.reference->sigma_m});
    if (!t.times.empty() && t.times.back() == scan.time_s) {
      t.starts.back() = static_cast<std::uint32_t>(t.entries.size());  // same time: one scan
    } else {
      t.times.push_back(scan.time_s);
      t.starts.push_back(static_cast<std::uint32_t>(t.entries.size()));
    }
    touched.push_back(it->second);
  }
  // Each target's filter step is independent of the others: one task per target, each writing
  // only its own filter (eqs. 17-20).
  const VecX b = b_lin_;
  parallel_.forRange(touched.size(), 4, [&](std::size_t b0, std::size_t b1) {
    for (std::size_t k = b0; k < b1; ++k) {
      Target& t = *targets_[touched[k]];
      if (t.times.size() == 1 && t.lin_b.size() == 0) {
        t.addScanObservations(0, b, sites_, *model_, nullptr);
        t.snapshot(b);
      } else {
        // A second report group at the same time was merged into the last scan: replay it.
        if (t.info.time() == t.times.back() && t.info.observations() > 0) {
          t.replay(b, sites_, *model_);
          continue;
        }
        t.addScanObservations(t.times.size() - 1, b, sites_, *model_, nullptr);
      }
      t.refresh(b);
    }
  });
  solve();
  if (!options_.relinearize) {
    checkDivergence();
    return;
  }
  // Re-linearisation: replay the targets whose biases have moved since they were linearised.
  for (int it = 0; it < options_.max_iterations; ++it) {
    std::vector<std::size_t> moved;
    for (std::size_t k = 0; k < targets_.size(); ++k) {
      const Target& t = *targets_[k];
      double step = 0.0;
      for (std::size_t r = 0; r < t.lin_radars.size(); ++r)
        for (int c = 0; c < kBiasDim; ++c) {
          const int gi = biasOffset(t.lin_radars[r]) + c;
          step = std::max(step, std::abs(b_lin_[gi] - t.lin_b[kBiasDim * static_cast<int>(r) + c]) /
                                    noise_[gi]);
        }
      if (step > options_.relinearize_step) moved.push_back(k);
    }
    if (moved.empty()) break;
    const VecX bb = b_lin_;
    parallel_.forRange(moved.size(), 4, [&](std::size_t b0, std::size_t b1) {
      for (std::size_t k = b0; k < b1; ++k) targets_[moved[k]]->replay(bb, sites_, *model_);
    });
    replays_ += static_cast<std::int64_t>(moved.size());
    solve();
  }
  checkDivergence();
}

void DynamicEstimator::checkDivergence() {
  // Once per scan, after the last re-linearisation: the step from the last scan's estimate
  // and the data's cost at this one (eqs. 22, 33).
  const MotionConsistency c = consistency();
  guard_.check(estimate_, c.chi2, c.dof, &sites_);
}

DynamicEstimator::State DynamicEstimator::state() const {
  State s;
  for (const auto& tp : targets_) {
    const Target& t = *tp;
    TargetState ts;
    ts.label = t.label;
    for (const Entry& e : t.entries) ts.observations.push_back({e.radar, e.value, e.var});
    ts.times = t.times;
    ts.starts = t.starts;
    ts.filter = t.info.parts();
    ts.local = t.local;
    ts.lin_radars = t.lin_radars;
    ts.lin_b = t.lin_b;
    ts.state = t.state;
    ts.has_state = t.has_state;
    ts.smooth = t.smooth;
    s.targets.push_back(std::move(ts));
  }
  s.retired = retired_;
  s.retired_targets = retired_targets_;
  s.retired_for_limit = retired_for_limit_;
  s.label_splits = label_splits_;
  s.retired_chi2 = retired_chi2_;
  s.retired_dof = retired_dof_;
  s.retired_tested = retired_tested_;
  s.retired_flagged = retired_flagged_;
  s.linearization_point = b_lin_;
  s.intake = intake_;
  s.replays = replays_;
  s.last_time_s = last_time_;
  s.divergence = guard_.state();
  return s;
}

void DynamicEstimator::restore(const State& s) {
  const int m = static_cast<int>(sites_.size());
  checkBiasInformation("retired", s.retired, m, noise_);
  checkVector("linearization_point", s.linearization_point, kBiasDim * m);
  s.intake.validate("intake");
  if (!(std::isfinite(s.last_time_s) ||
        (s.last_time_s < 0 && std::isinf(s.last_time_s) && s.targets.empty())))
    throw InputError("last_time_s", "must be finite (or -inf before the first scan)");
  if (s.retired_for_limit < 0 || s.retired_for_limit > s.retired_targets)
    throw InputError("retired_for_limit", "must be in [0, retired_targets]");
  if (s.label_splits < 0 || s.label_splits > s.retired_targets)
    throw InputError("label_splits", "must be in [0, retired_targets]");
  for (const std::int64_t n : {s.retired_targets, s.replays, std::int64_t{s.retired_tested},
                               std::int64_t{s.retired_flagged}})
    if (n < 0) throw InputError("retired_targets", "counts must be >= 0");
  if (!(std::isfinite(s.retired_chi2) && s.retired_chi2 >= 0.0 && std::isfinite(s.retired_dof) &&
        s.retired_dof >= 0.0))
    throw InputError("retired_chi2", "must be finite and >= 0");
  std::vector<std::unique_ptr<Target>> targets;
  std::unordered_map<std::uint64_t, std::size_t> index;
  for (std::size_t k = 0; k < s.targets.size(); ++k) {
    const TargetState& ts = s.targets[k];
    const std::string f = "targets[" + std::to_string(k) + "]";
    if (!index.emplace(ts.label, k).second)
      throw InputError(f + ".label", "label " + std::to_string(ts.label) + " given twice");
    auto t = std::make_unique<Target>();
    t->label = ts.label;
    t->profile = options_.process_noise.of(ts.label);
    t->centre = options_.earth_centre_m;
    t->gate = time_offsets_;
    for (const auto& o : ts.observations) {
      if (o.radar < kOwnPosition || o.radar >= m)
        throw InputError(f + ".observations.radar",
                         "radar index " + std::to_string(o.radar) + " is outside the network");
      if (!(o.value.allFinite() && std::isfinite(o.var) && o.var >= 0.0))
        throw InputError(f + ".observations", "values must be finite, variances >= 0");
      t->entries.push_back({o.radar, o.value, o.var});
    }
    if (ts.times.empty()) throw InputError(f + ".times", "a target has at least one scan");
    for (std::size_t g = 0; g < ts.times.size(); ++g)
      if (!std::isfinite(ts.times[g]) || (g > 0 && ts.times[g] <= ts.times[g - 1]) ||
          ts.times[g] > s.last_time_s)
        throw InputError(f + ".times", "must be finite, increasing and not after last_time_s");
    if (ts.starts.size() != ts.times.size() + 1 || ts.starts.front() != 0 ||
        ts.starts.back() != ts.observations.size() ||
        !std::is_sorted(ts.starts.begin(), ts.starts.end()))
      throw InputError(f + ".starts",
                       "must rise from 0 to the number of observations, one per scan and the end");
    t->times = ts.times;
    t->starts = ts.starts;
    t->info = TargetInformation::fromParts(ts.filter, m, f + ".filter");
    checkLocalInformation(f + ".local", ts.local, m, noise_);
    if (ts.local.radars != t->info.radars())
      throw InputError(f + ".local.radars", "must be the filter's radars");
    for (const auto& o : ts.observations)
      if (o.radar != kOwnPosition &&
          !std::binary_search(t->info.radars().begin(), t->info.radars().end(), o.radar))
        throw InputError(f + ".observations.radar",
                         "radar " + std::to_string(o.radar) + " has no block in the filter");
    checkRadarList(f + ".lin_radars", ts.lin_radars, m);
    checkVector(f + ".lin_b", ts.lin_b, kBiasDim * static_cast<int>(ts.lin_radars.size()));
    if (ts.has_state && !ts.state.allFinite())
      throw InputError(f + ".state", "must be finite when has_state");
    if (ts.smooth.size() > ts.times.size())  // of the scans at the last replay
      throw InputError(f + ".smooth", "must have at most one position per scan");
    for (const Vec6& p : ts.smooth)  // NaN: not determined yet (all six)
      if (!p.allFinite() && !p.array().isNaN().all())
        throw InputError(f + ".smooth", "a state is finite, or not determined (all NaN)");
    t->local = ts.local;
    t->lin_radars = ts.lin_radars;
    t->lin_b = ts.lin_b;
    t->state = ts.state;
    t->has_state = ts.has_state;
    t->smooth = ts.smooth;
    t->noteMotion(t->state, t->has_state);
    targets.push_back(std::move(t));
  }
  targets_ = std::move(targets);
  index_ = std::move(index);
  retired_ = s.retired;
  retired_targets_ = s.retired_targets;
  retired_for_limit_ = s.retired_for_limit;
  label_splits_ = s.label_splits;
  retired_chi2_ = s.retired_chi2;
  retired_dof_ = s.retired_dof;
  retired_tested_ = s.retired_tested;
  retired_flagged_ = s.retired_flagged;
  b_lin_ = s.linearization_point;
  intake_ = s.intake;
  replays_ = s.replays;
  last_time_ = s.last_time_s;
  guard_.restore(s.divergence, kBiasDim * m);
  solve();
  if (!guard_.state().reason.empty()) markDiverged(estimate_);
}

MotionConsistency DynamicEstimator::consistency() const {
  MotionConsistency out;
  out.alpha = options_.consistency_alpha;
  out.chi2 = retired_chi2_;
  out.dof = retired_dof_;
  out.targets = retired_tested_;
  out.targets_flagged = retired_flagged_;
  const VecX& b = b_lin_;
  for (const auto& tp : targets_) {
    const Target& t = *tp;
    int rank = 0;
    const double c = t.info.conditionalCost(t.localBias(b), &rank);
    const double dof = static_cast<double>(t.info.observations() - rank);
    if (dof <= 0.0) continue;
    ++out.targets;
    out.chi2 += c;
    out.dof += dof;
    const boost::math::chi_squared d(dof);
    if (boost::math::cdf(boost::math::complement(d, c)) < out.alpha) ++out.targets_flagged;
  }
  // The biases are fitted to the same data: their observable components use up degrees of
  // freedom too.
  out.dof -= estimate_.rank;
  if (out.dof > 0.0) {
    const boost::math::chi_squared d(out.dof);
    out.p_value = boost::math::cdf(boost::math::complement(d, out.chi2));
  }
  out.flagged = out.p_value < out.alpha;
  return out;
}

}  // namespace radreg
