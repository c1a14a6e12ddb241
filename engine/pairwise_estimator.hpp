// The seed's two-radar pseudo-measurement estimator z1 - z2, in information form, with the
// Jacobian at the fused position and re-linearisation (docs/model.md, eqs. 5-7).
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/estimator.hpp"

namespace radreg {

/// Where the conversion Jacobians of a pseudo-measurement are evaluated.
enum class JacobianPoint {
  kFused,     ///< At the covariance-weighted fusion of both bias-corrected reports (eq. 7).
  kMeasured,  ///< At each radar's own report: the seed's literal recipe (Pitfall 1).
};
const char* toString(JacobianPoint p);

struct PairwiseOptions {
  /// Default kFused: the literal kMeasured form is biased on short baselines.
  JacobianPoint jacobian = JacobianPoint::kFused;
  /// Default true: correct each scan's reports by the current estimate before linearising
  /// (Pitfall 2). false linearises every scan at zero bias, as the seed does.
  bool relinearize = true;
  ObservabilityOptions observability;

  /// The seed's recipe: Jacobian at the raw report, linearised at zero bias.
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
  /// for the same target at the same time (the inner step of addScan, eqs. 5-7).
  void addPair(const Vec3& polar_a, const Vec3& polar_b);

  /// The bias at which the next scan is linearised (both radars, 6-vector).
  const Vec6& linearizationPoint() const { return b_lin_; }

 private:
  void updateLinearizationPoint();

  std::vector<RadarSite> sites_;
  RadarIndex a_, b_;
  std::shared_ptr<const BiasModel> model_;
  PairwiseOptions options_;
  Mat6 Y_ = Mat6::Zero();
  Vec6 y_ = Vec6::Zero();
  std::int64_t measurements_ = 0;
  Vec6 b_lin_ = Vec6::Zero();
  IntakeCounts intake_;
  std::vector<std::pair<std::uint64_t, std::int32_t>> order_;  // reused grouping buffer
};

}  // namespace radreg
