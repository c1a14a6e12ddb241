// TargetInformation: one target's joint information over its state and the biases of the radars
// that saw it (docs/model.md sec. 12).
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

void TargetInformation::addRadarObservation(int slot, int atm_slot, const Mat3& J_y_p,
                                            const Mat3B& J_y_b, const Mat3B& J_y_a, const Mat3& W,
                                            const Vec3& y, double tau) {
  // A += G' W G, G = [J_y_p, -tau J_y_p at the state, J_y_b and J_y_a at their slots, y].
  MatX G = MatX::Zero(3, A_.cols());
  G.block<3, 3>(0, kPos) = J_y_p;
  G.block<3, 3>(0, kVel) = -tau * J_y_p;
  G.block<3, kBiasDim>(0, biasRow(slot)) = J_y_b;
  G.block<3, kBiasDim>(0, biasRow(atm_slot)) += J_y_a;
  G.col(residualRow()) = y;
  A_.noalias() += G.transpose() * W * G;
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

TargetInformation::StateInverse TargetInformation::stateInverse() const {
  StateInverse s;
  s.inverse = stateBlockInverse(A_.topLeftCorner<kStateDim, kStateDim>(), &s.rank);
  return s;
}

LocalInformation TargetInformation::marginal(const VecX& b_local, Vec6& x, bool& determined) const {
  return marginal(stateInverse(), b_local, x, determined);
}

LocalInformation TargetInformation::marginal(const StateInverse& si, const VecX& b_local, Vec6& x,
                                             bool& determined) const {
  const int nb = kBiasDim * static_cast<int>(radars_.size());
  const int r = residualRow();
  const Mat6& inv = si.inverse;
  determined = si.rank == kStateDim;
  if (determined)
    x = inv * (A_.block<kStateDim, 1>(0, r) - A_.block(0, kStateDim, kStateDim, nb) * b_local);
  const auto Ybx = A_.block(kStateDim, 0, nb, kStateDim);
  const MatX G = Ybx * inv;  // nb x 6
  LocalInformation out;
  out.radars = radars_;
  // Eq. 17: the Schur complement of the state, made exactly symmetric in place.
  out.Y = A_.block(kStateDim, kStateDim, nb, nb);
  out.Y.noalias() -= G * Ybx.transpose();
  for (int j = 0; j < nb; ++j)
    for (int i = 0; i < j; ++i) out.Y(i, j) = out.Y(j, i) = 0.5 * (out.Y(i, j) + out.Y(j, i));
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
  return conditionalCost(stateInverse(), b_local, state_rank);
}

double TargetInformation::conditionalCost(const StateInverse& si, const VecX& b_local,
                                          int* state_rank) const {
  const int nb = kBiasDim * static_cast<int>(radars_.size());
  VecX u(nb + 1);
  u << b_local, -1.0;
  const Vec6 a = A_.block(0, kStateDim, kStateDim, nb + 1) * u;
  const Mat6& inv = si.inverse;
  if (state_rank) *state_rank = si.rank;
  const double c = u.dot(A_.block(kStateDim, kStateDim, nb + 1, nb + 1) * u) - a.dot(inv * a);
  return std::max(c, 0.0);
}

}  // namespace radreg
