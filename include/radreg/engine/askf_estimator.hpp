// The augmented-state Kalman filter over all targets and all biases at once, the accuracy
// reference and the cost baseline of the dynamics-aware estimator (docs/model.md, sec. 12.5).
// One joint state of size n = 3M + 6T;
// the information form solves it densely every scan, O(n^3); the covariance form costs
// O(n^2) per report.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/divergence.hpp"
#include "radreg/engine/dynamic_estimator.hpp"
#include "radreg/engine/estimator.hpp"
#include "radreg/engine/motion.hpp"

namespace radreg {

/// How the augmented-state filter keeps its joint state.
enum class AskfForm {
  /// Joint information over all targets and biases, linearised at the predicted joint estimate
  /// (EKF), solved densely after every scan. The reference.
  kInformation,
  /// Covariance-form EKF. Kept to show why it is not the reference: with a diffuse bias prior
  /// its covariance is linearised over the weakly observed common rotation of all radars
  /// (degrees at the start), which biases the range channel (docs/model.md, sec. 12.5).
  kCovariance,
};

struct AskfOptions {
  AskfForm form = AskfForm::kInformation;  ///< Default: the information form.
  ProcessNoiseOptions process_noise;       ///< Default: straight lines at constant speed.
  /// A new target's state starts at its fused reports with these stds (diffuse, so that the
  /// filter approaches the zero-information start of the dynamic estimator). Defaults 10 km
  /// and 500 m/s.
  double initial_position_sigma_m = 10000.0;
  double initial_velocity_sigma_mps = 500.0;
  /// The biases start at zero with this many sensor sigmas of std, unless the radar has a
  /// prior (its own sigma) or is a reference (fixed at zero). Default 100. This diffuse prior's
  /// information is taken out again in information().
  double initial_bias_sigma_over_noise = 100.0;
  /// kInformation: default true: once the bias estimate has moved by more than
  /// `relinearize_step` sensor sigmas in some component since the last linearisation, the
  /// joint information is rebuilt from the stored reports at the current estimate (on a
  /// straight-line target, at its estimated line; with process noise, at the previous pass's
  /// points), at most `max_iterations` times per scan. Without it the EKF keeps the errors of
  /// its first, poorly predicted linearisations (a target's second scan is predicted with no
  /// velocity). Defaults 0.25 and 3, as the dynamic estimator's.
  bool relinearize = true;
  double relinearize_step = 0.25;
  int max_iterations = 3;
  ObservabilityOptions observability;
  std::vector<RadarPrior> priors;  ///< Per radar, or empty: none.
  /// kInformation: the residual test of the joint fit (docs/model.md eq. 33b, the cost of
  /// eq. 19 at the joint estimate); an estimate that fails it is kDiverged, nothing applied.
  /// Default: the chi-square test at 1e-6.
  ResidualTestOptions residuals;
  /// Throws InputError naming the bad option.
  void validate(std::size_t num_radars) const;
};

class AskfEstimator final : public RegistrationEstimator {
 public:
  AskfEstimator(std::vector<RadarSite> sites, std::shared_ptr<const BiasModel> model,
                AskfOptions options = {});

  void addScan(const Scan& scan) override;
  /// The posterior information on the biases with the diffuse starting information removed
  /// (declared priors stay in), in absolute form y = Y b.
  BiasInformation information() const override;
  BiasEstimate estimate() const override;
  const IntakeCounts& intake() const override { return intake_; }
  ResidualFit residualFit() const override;
  VecX biasLinearization() const override { return b_lin_; }
  std::string divergenceReason() const override;

  /// Joint rebuilds done by re-linearisation.
  std::int64_t rebuilds() const { return rebuilds_; }
  /// Size of the augmented state: 3 per radar and 6 per target seen so far.
  int stateDim() const { return static_cast<int>(x_.size()); }
  /// The joint estimate [biases; target states] after the last scan.
  const VecX& jointEstimate() const { return x_; }

  /// Everything the filter has learnt, as plain data: restore() on a new filter over the same
  /// sites and options continues as this one would (each target's process noise comes from
  /// the options, by its label).
  struct State {
    struct ScanRecord {
      double time_s = 0.0;
      std::vector<Report> reports;
      std::optional<ReferenceReport> reference;
      Vec3 p0 = Vec3::Zero();  ///< Where it was last linearised.
    };
    struct Target {
      std::uint64_t label = 0;
      int offset = 0;  ///< Of its six states in the joint state.
      double time_s = 0.0;
      Vec6 x0 = Vec6::Zero();         ///< Its diffuse prior's mean.
      std::vector<ScanRecord> scans;  ///< The information form's stored reports.
    };
    std::vector<Target> targets;  ///< In the order of their offsets.
    VecX x;                       ///< The joint estimate.
    MatX P;                       ///< kCovariance: its covariance (else empty).
    MatX A;                       ///< kInformation: the augmented joint information.
    VecX linearization_point;
    std::int64_t measurements = 0;
    std::int64_t rebuilds = 0;
    IntakeCounts intake;
    double last_time_s = -std::numeric_limits<double>::infinity();
  };
  State state() const;
  /// Replaces what this filter has learnt by `state`. Throws InputError naming the field when
  /// it does not fit the network and form (sizes, offsets, radar indices, non-finite values).
  void restore(const State& state);
  const char* stateKind() const override { return "askf"; }
  StateNode saveState() const override;
  void restoreState(const StateReader& state) override;

 private:
  using ScanRecord = State::ScanRecord;
  struct TargetState {
    int offset = 0;
    double time_s = 0.0;
    ProcessNoiseProfile profile;
    Vec6 x0 = Vec6::Zero();         // the diffuse prior's mean
    std::vector<ScanRecord> scans;  // kInformation only
  };
  void addPrior(const TargetState& t);
  void addObservations(const TargetState& t, const ScanRecord& s);
  void rebuild();
  void solveJoint();
  void updateCovariance(const TargetObservations& obs, const TargetState& t);
  void addTarget(const TargetObservations& obs, TargetState& t, double time_s);
  std::vector<RadarSite> sites_;
  std::shared_ptr<const BiasModel> model_;
  AskfOptions options_;
  VecX x_;           // [biases (3M); target states (6 each)]
  MatX P_;           // kCovariance: its covariance
  MatX A_;           // kInformation: the augmented joint information [[Y, y], [y', c]] (eq. 19)
  VecX start_info_;  // diffuse starting information on the biases (0 where fixed)
  VecX noise_;       // sensor sigma per bias component
  std::vector<bool> fixed_;
  std::unordered_map<std::uint64_t, TargetState> targets_;
  std::vector<std::uint64_t> order_;  // targets by offset
  VecX info0_;                        // starting information on the biases
  VecX b_lin_;                        // the biases at the last rebuild
  std::int64_t measurements_ = 0;
  std::int64_t rebuilds_ = 0;
  IntakeCounts intake_;
  double last_time_ = -std::numeric_limits<double>::infinity();
};

}  // namespace radreg
