// The two-radar pseudo-measurement estimator z1 - z2, in information form, with the Jacobian
// at the fused position and re-linearisation (docs/model.md, eqs. 5-7).
#pragma once

#include <Eigen/LU>
#include <memory>
#include <utility>
#include <vector>

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/divergence.hpp"
#include "radreg/engine/estimator.hpp"

namespace radreg {

/// Where the conversion Jacobians of a pseudo-measurement are evaluated.
enum class JacobianPoint {
  kFused,     ///< At the covariance-weighted fusion of both bias-corrected reports (eq. 7).
  kMeasured,  ///< At each radar's own report: biased on short baselines (docs/model.md sec. 4).
};
const char* toString(JacobianPoint p);

/// One pseudo-measurement linearised at `b_lin` (eq. 5): residual = z_a - z_b of the
/// bias-corrected converted reports, residual = H (b - b_lin) + v with cov(v) = R.
struct PairLinearization {
  Vec3 residual;
  Mat3P H;
  Mat3 R;
};

/// Linearises the reports `polar_a`, `polar_b` of radars `a`, `b` for one target at one time
/// around the biases `b_lin` = [b_a; b_b], with Jacobians at `point` (eqs. 4-7), and the
/// reports converted without the conversion bias (eq. 2b) unless `unbiased_conversion` is false.
/// `extra_var_a`, `extra_var_b`: isotropic ENU variance (m^2) added to each report's converted
/// covariance (Report::extra_sigma_m squared).
PairLinearization linearizePair(const RadarSite& a, const RadarSite& b, const BiasModel& model,
                                const Vec3& polar_a, const Vec3& polar_b, const PairVec& b_lin,
                                JacobianPoint point, bool unbiased_conversion = true,
                                double extra_var_a = 0.0, double extra_var_b = 0.0);

/// Adds the pseudo-measurement `lin`, linearised at `b_lin`, to (Y, y) in the absolute form of
/// eq. 6: Y += H' W H, y += H' W u with u = r + H b_lin, W = R^-1; and, if `cost` is given,
/// u' W u to it (eq. 33c).
template <typename DerivedY, typename Derivedy>
void addPseudoMeasurement(const PairLinearization& lin, const PairVec& b_lin,
                          Eigen::MatrixBase<DerivedY>& Y, Eigen::MatrixBase<Derivedy>& y,
                          double* cost = nullptr) {
  const Mat3 W = lin.R.inverse();
  const MatP3 HtW = lin.H.transpose() * W;
  const Vec3 u = lin.residual + lin.H * b_lin;
  Y.derived().noalias() += HtW * lin.H;
  y.derived().noalias() += HtW * u;
  if (cost) *cost += u.dot(W * u);
}

/// A pair's information over the first `Width` components of each radar (biasWidth): radar
/// a's, then radar b's.
template <int Width>
using PairBlockMat = Eigen::Matrix<double, 2 * Width, 2 * Width>;
template <int Width>
using PairBlockVec = Eigen::Matrix<double, 2 * Width, 1>;

/// addPseudoMeasurement on the compact blocks of the first `Width` components of each radar:
/// (Y, y) over those, the rest left out (they are zero in `b_lin`, or never estimated by the
/// caller: their information is not kept). Each entry is the same sum, to the bit, as the
/// full-width one: a pair block has 2 Width rows, whole SSE2 packets, on which Eigen sums in
/// its general product's order; and below kBiasDim its product stays under Eigen's threshold
/// for a general matrix product, which the 10-column H passes.
template <int Width>
void addPseudoMeasurement(const PairLinearization& lin, const PairVec& b_lin,
                          PairBlockMat<Width>& Y, PairBlockVec<Width>& y, double* cost = nullptr) {
  static_assert(Width >= kPolarDim && Width <= kBiasDim);
  const Mat3 W = lin.R.inverse();
  const Vec3 u = lin.residual + lin.H * b_lin;
  Eigen::Matrix<double, 3, 2 * Width> H;
  H << lin.H.template leftCols<Width>(), lin.H.template middleCols<Width>(kBiasDim);
  const Eigen::Matrix<double, 2 * Width, 3> HtW = H.transpose() * W;
  Y.noalias() += HtW * H;
  y.noalias() += HtW * u;
  if (cost) *cost += u.dot(W * u);
}

/// The compact blocks of a full pair information (10 x 10) or vector (10).
template <int Width, typename Derived>
auto compactPair(const Eigen::MatrixBase<Derived>& full) {
  constexpr int w = Width, d = kBiasDim;
  if constexpr (Derived::ColsAtCompileTime == 1) {
    PairBlockVec<Width> c;
    c << full.template head<w>(), full.template segment<w>(d);
    return c;
  } else {
    PairBlockMat<Width> c;
    c << full.template topLeftCorner<w, w>(), full.template block<w, w>(0, d),
        full.template block<w, w>(d, 0), full.template block<w, w>(d, d);
    return c;
  }
}

/// The full pair information (time offsets zero) of compact blocks.
template <int Width>
PairMat expandPair(const PairBlockMat<Width>& Yc) {
  constexpr int w = Width, d = kBiasDim;
  PairMat Y = PairMat::Zero();
  Y.template block<w, w>(0, 0) = Yc.template topLeftCorner<w, w>();
  Y.template block<w, w>(0, d) = Yc.template topRightCorner<w, w>();
  Y.template block<w, w>(d, 0) = Yc.template bottomLeftCorner<w, w>();
  Y.template block<w, w>(d, d) = Yc.template bottomRightCorner<w, w>();
  return Y;
}
template <int Width>
PairVec expandPair(const PairBlockVec<Width>& yc) {
  PairVec y = PairVec::Zero();
  y.template head<Width>() = yc.template head<Width>();
  y.template segment<Width>(kBiasDim) = yc.template tail<Width>();
  return y;
}

struct PairwiseOptions {
  /// Default kFused: the literal kMeasured form is biased on short baselines.
  JacobianPoint jacobian = JacobianPoint::kFused;
  /// Default true: correct each scan's reports by the current estimate before linearising
  /// (docs/model.md sec. 4). false linearises every scan at zero bias.
  bool relinearize = true;
  /// With relinearize: a scan is re-linearised at the estimate that includes it (an iterated
  /// update) while that moves the estimate by more than `iteration_step` sensor sigmas in
  /// some component, at most `max_iterations` times. Only the first scans, or a scan after a
  /// jump, iterate. Defaults 5 and 0.1.
  int max_iterations = 5;
  double iteration_step = 0.1;
  /// Default true: reports converted without the bias of the nonlinear conversion (eq. 2b).
  bool unbiased_conversion = true;
  ObservabilityOptions observability;
  /// The residual test (eqs. 33b-d): an estimate that fails it is kDiverged, nothing applied.
  /// Default: the chi-square test at 1e-6.
  ResidualTestOptions residuals;

  /// The literal recipe kept as a baseline: Jacobian at the raw report, linearised at zero
  /// bias, plain conversion (docs/model.md sec. 4).
  static PairwiseOptions seedLiteral();
  /// Throws InputError naming the bad option.
  void validate() const;
};

/// Registers radars `pair.first` and `pair.second` of `sites` from the reports they share.
/// Information is kept over all radars of `sites`, so that pairs merge into a network.
class PairwiseEstimator final : public RegistrationEstimator {
 public:
  PairwiseEstimator(std::vector<RadarSite> sites, std::pair<RadarIndex, RadarIndex> pair,
                    std::shared_ptr<const BiasModel> model, PairwiseOptions options = {});

  void addScan(const Scan& scan) override;
  BiasInformation information() const override;
  BiasEstimate estimate() const override;
  const IntakeCounts& intake() const override { return intake_; }

  /// Adds one pseudo-measurement from the reports `polar_a`, `polar_b` of the pair's radars
  /// for the same target at the same time, at the current linearisation point (the inner step
  /// of addScan, eqs. 5-7).
  void addPair(const Vec3& polar_a, const Vec3& polar_b) {
    accumulate(Report{a_, 0, polar_a}, Report{b_, 0, polar_b}, Y_, y_, cost_);
    ++measurements_;
  }

  /// The bias at which the next scan is linearised (both radars, 6-vector).
  const PairVec& linearizationPoint() const { return b_lin_; }
  VecX biasLinearization() const override;

  /// Everything the estimator has learnt, as plain data (see NetworkEstimator::State).
  struct State {
    PairMat Y = PairMat::Zero();  ///< The pair's information, [b_a; b_b].
    PairVec y = PairVec::Zero();
    std::int64_t measurements = 0;
    PairVec linearization_point = PairVec::Zero();
    IntakeCounts intake;
    double cost = 0.0;  ///< As LocalInformation::cost (NaN: not known).
  };
  State state() const {
    return {expandPair<kWidth>(Y_), expandPair<kWidth>(y_), measurements_, b_lin_, intake_, cost_};
  }
  std::string divergenceReason() const override;
  ResidualFit residualFit() const override;
  /// Replaces what this estimator has learnt by `state`; throws InputError naming the field
  /// for non-finite values, an asymmetric information or inconsistent counts.
  void restore(const State& state);
  const char* stateKind() const override { return "pairwise"; }
  StateNode saveState() const override;
  void restoreState(const StateReader& state) override;

 private:
  /// The pair's information, compact: the three components of each radar its solve estimates
  /// (RadarPrior's defaults; the pipeline takes this estimator only for those).
  static constexpr int kWidth = kPolarDim;
  using Block = PairBlockMat<kWidth>;
  using BlockVec = PairBlockVec<kWidth>;
  void accumulate(const Report& ra, const Report& rb, Block& Y, BlockVec& y, double& cost) const;
  /// accumulate() over this scan's pairs (pairs_).
  void accumulatePairs(const Scan& scan, Block& Y, BlockVec& y, double& cost) const;
  /// The estimate and, when the residual test fails, why; `fit` gets the goodness of fit.
  BiasEstimate solveChecked(std::string* reason, ResidualFit* fit = nullptr) const;
  /// Solves Y b = y over the pair; false if there is no information yet.
  bool solvePair(const Block& Y, const BlockVec& y, PairVec& b) const;

  std::vector<RadarSite> sites_;
  RadarIndex a_, b_;
  std::shared_ptr<const BiasModel> model_;
  PairwiseOptions options_;
  Block Y_ = Block::Zero();
  BlockVec y_ = BlockVec::Zero();
  std::int64_t measurements_ = 0;
  double cost_ = 0.0;
  PairVec b_lin_ = PairVec::Zero();
  IntakeCounts intake_;
  std::vector<std::pair<std::uint64_t, std::int32_t>> order_;  // reused grouping buffer
  std::vector<std::pair<std::int32_t, std::int32_t>> pairs_;   // this scan's report pairs
};

}  // namespace radreg
