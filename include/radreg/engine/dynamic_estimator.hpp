// The dynamics-aware registration estimator: per target, an information filter over
// [state; biases of the radars that see it], whose Schur complement of the state is that
// target's information on the biases; targets are independent given the biases, so these add
// exactly (docs/model.md, sec. 12, eqs. 16-22).
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/divergence.hpp"
#include "radreg/engine/estimator.hpp"
#include "radreg/engine/motion.hpp"
#include "radreg/engine/network.hpp"
#include "radreg/engine/parallel.hpp"
#include "radreg/engine/prior.hpp"

namespace radreg {

/// Adds y = J_y_p p - tau J_y_p v + J_y_b b + w, cov(w) = W^-1, to a joint augmented
/// information `A` whose state block [p; v] starts at row `pos_row`, bias block at `bias_row`
/// and residual column at `res_row`: A += [H, y]' W [H, y] block by block (eq. 19). `tau`: the
/// radar's time offset at the linearisation (eq. 4c); with zero the velocity is not touched.
void addObservationBlocks(MatX& A, int pos_row, int bias_row, int res_row, const Mat3& J_y_p,
                          const Mat3B& J_y_b, const Mat3& W, const Vec3& y, double tau = 0.0);
/// Adds a direct position report p + w, cov(w) = W^-1, likewise.
void addPositionBlocks(MatX& A, int pos_row, int res_row, const Mat3& W, const Vec3& position);

/// One target's joint information over z = [p; v; b of radars()], augmented with the residual
/// column: A = [[Y, y], [y', c]], so that the data's cost is [z; -1]' A [z; -1] (eq. 19). Starts
/// with zero information on everything (no prior on the state or the biases).
class TargetInformation {
 public:
  TargetInformation() : TargetInformation(0.0) {}
  explicit TargetInformation(double time_s);

  double time() const { return time_; }
  /// Radars with a bias block here, sorted.
  const std::vector<RadarIndex>& radars() const { return radars_; }
  /// Block index of radar `r`'s biases, added with zero information if new.
  int slot(RadarIndex r);
  /// Moves the state to `time_s` (>= time()) under the motion model (eqs. 17-18), with the
  /// known state change `shift` of a known acceleration over the interval (eq. 16b).
  void predictTo(double time_s, double sigma_mps2, const Vec6& shift = Vec6::Zero());
  /// Adds y = J_y_p (p - tau v) + J_y_b b_slot + w, cov(w) = W^-1, in absolute form (eq. 19,
  /// with eq. 4c's time offset `tau`).
  void addRadarObservation(int slot, const Mat3& J_y_p, const Mat3B& J_y_b, const Mat3& W,
                           const Vec3& y, double tau = 0.0);
  /// The same for a 2-D radar's report that also depends on the network's atmosphere block
  /// (slot `atm_slot`) through J_y_a (docs/model.md sec. 22).
  void addRadarObservation(int slot, int atm_slot, const Mat3& J_y_p, const Mat3B& J_y_b,
                           const Mat3B& J_y_a, const Mat3& W, const Vec3& y, double tau = 0.0);
  /// Adds a direct position report (a cooperative target's own), per-axis std `sigma_m`.
  void addPositionObservation(const Vec3& position, double sigma_m);
  /// The generalised inverse of the state's information block and its rank (the state's
  /// covariance given the biases); what marginal(), conditionalCost() and stateCovariance()
  /// compute first. Valid until the filter changes: the overloads that take one spare the
  /// factorisation for a filter read several times between changes.
  struct StateInverse {
    Mat6 inverse = Mat6::Zero();
    int rank = 0;
  };
  StateInverse stateInverse() const;
  /// This target's information on its radars' biases: the Schur complement of the state
  /// (eq. 20), over a generalised inverse of the state block, so a target seen once gives
  /// exactly the static information of that scan.
  LocalInformation marginal() const;
  /// marginal(), and with the same inverse the state given `b_local` (as conditionalState;
  /// `determined` false while the data do not fix it).
  LocalInformation marginal(const VecX& b_local, Vec6& x, bool& determined) const;
  /// The same with `inv` = stateInverse() of this filter as it is.
  LocalInformation marginal(const StateInverse& inv, const VecX& b_local, Vec6& x,
                            bool& determined) const;
  /// The state at time() given the biases `b_local` (stacked as radars()); false while the
  /// data do not determine all six state components.
  bool conditionalState(const VecX& b_local, Vec6& x) const;
  /// The state's covariance given the biases (the inverse of its information block).
  Mat6 stateCovariance() const;
  /// The data's cost at `b_local` with the state minimised (a chi-square, eq. 22), and the
  /// rank of the state block (the degrees of freedom used by the state).
  double conditionalCost(const VecX& b_local, int* state_rank = nullptr) const;
  /// The same with `inv` = stateInverse() of this filter as it is.
  double conditionalCost(const StateInverse& inv, const VecX& b_local,
                         int* state_rank = nullptr) const;
  /// Scalar observations added.
  std::int64_t observations() const { return scalars_; }

  /// The filter as plain data (a saved state): A over [p; v; b of radars; residual].
  struct Parts {
    MatX A;
    std::vector<RadarIndex> radars;
    double time_s = 0.0;
    std::int64_t observations = 0;
  };
  Parts parts() const { return {A_, radars_, time_, scalars_}; }
  /// Throws InputError naming the field when `parts` is not a filter over radars of a network
  /// of `num_radars` (sizes, order, finite and symmetric values).
  static TargetInformation fromParts(Parts parts, int num_radars, const std::string& field);

 private:
  int biasRow(int slot) const { return kStateDim + kBiasDim * slot; }
  int residualRow() const { return static_cast<int>(A_.rows()) - 1; }
  MatX A_;
  std::vector<RadarIndex> radars_;
  double time_ = 0.0;
  std::int64_t scalars_ = 0;
};

/// One target's observations in one scan, after the intake checks.
struct TargetObservations {
  std::uint64_t target = 0;
  std::vector<const Report*> reports;  ///< One per radar, sorted by radar.
  const ReferenceReport* reference = nullptr;
};
/// Groups a scan's reports by target label, counting each one into `intake` as used or
/// rejected (checkReport's faults, a second report of one radar for one target).
/// Cooperative reports: the first valid one per target counts. Sorted by target.
std::vector<TargetObservations> groupByTarget(const Scan& scan, const std::vector<RadarSite>& sites,
                                              IntakeCounts& intake);

/// The motion models run forward: throws InputError ("scan.time_s") for a non-finite time or
/// one before `last_time_s`, else moves `last_time_s` to it.
void checkScanTime(double time_s, double& last_time_s);

/// The information-weighted fusion of a target's reports corrected by the network biases `b`
/// (and its own position report): where a target with no state yet is linearised. `covariance`
/// (optional) gets the fused position's.
Vec3 fusedPosition(const std::vector<RadarSite>& sites, const BiasModel& model,
                   const TargetObservations& obs, const VecX& b, Mat3* covariance = nullptr);

/// The hardest a target is taken to accelerate (about 10 g): a label whose reports moved
/// farther than its target's speed, so raised, could carry it is another aircraft's
/// (DynamicOptions::split_jumps).
inline constexpr double kMaxTargetAccelerationMps2 = 100.0;

/// One radar report linearised at the target state `x0` = [p0; v0] at its stamp and the radar's
/// biases `b0`, in absolute form: y = J_y_p (p - tau v) + J_y_b b + w, cov(w) = W^-1 (eq. 19),
/// tau = b0's time offset; the time offset's column of J_y_b is -J_y_p v0 (eq. 4c). A zero
/// v0 (velocity not known yet) leaves the time offset unseen by this report. `extra_var`:
/// isotropic ENU variance beyond the sensor's (Report::extra_sigma_m squared).
struct LinearizedReport {
  Mat3 J_y_p;
  Mat3B J_y_b;
  Mat3 W;
  Vec3 y;
  double tau = 0.0;  ///< d(y)/d(v) = -tau J_y_p
};
LinearizedReport linearizeReport(const RadarSite& site, const BiasModel& model, const Vec3& polar,
                                 double extra_var, const Vec6& x0, const BiasVec& b0);

/// A generalised inverse of the symmetric PSD state block `Y` (rank-revealing, on the
/// diagonally scaled matrix), with its rank.
Mat6 stateBlockInverse(const Mat6& Y, int* rank);

struct DynamicOptions {
  /// The assumed motion: default straight lines at constant speed (no process noise).
  ProcessNoiseOptions process_noise;
  /// Default true: a target's reports are linearised again (its filter replayed from its stored
  /// reports) once the bias estimate has moved by more than `relinearize_step` sensor sigmas in
  /// a component of its radars since it was last linearised, at most `max_iterations` rounds
  /// per scan. Defaults 0.25 and 3.
  bool relinearize = true;
  double relinearize_step = 1.0;
  int max_iterations = 1;
  /// A target whose label has had no report for this long (s, of report time) is retired: its
  /// information on the biases is kept as it was last linearised, its filter and stored reports
  /// are freed, and a report with its label later starts a new target (trackers reuse track
  /// numbers). Memory then follows the targets in the air, not all there ever were. Default
  /// 120 s; +inf keeps every target.
  double retire_after_s = 120.0;
  /// At most this many targets are open at once: past it, the targets silent the longest are
  /// retired early (as above: their information kept, nothing lost), so that memory stays
  /// bounded whatever the labels (about 2 kB per open target and stored scan). Counted in
  /// retiredForLimit(). Default 100,000.
  std::int64_t max_open_targets = 100'000;
  /// Default true: a label whose new reports lie farther from its last ones than its target
  /// could have flown since ((speed + 6 sigmas + kMaxTargetAccelerationMps2 x dt) x dt, plus
  /// six sigmas of each fused position) is another aircraft under the same label (a recording
  /// replayed, a track number reused): the old target is retired (its information kept) and
  /// the label starts a new one. Counted in labelSplits().
  bool split_jumps = true;
  /// False-alarm probability of the motion-model consistency test (eq. 22). Default 0.01.
  double consistency_alpha = 0.01;
  ObservabilityOptions observability;
  /// When an estimate is reported diverged and not applied (docs/model.md sec. 21): checked
  /// after every scan, on the step from the last scan and on eq. 22's residual test.
  DivergenceOptions divergence;
  std::vector<RadarPrior> priors;  ///< Per radar, or empty: none.
  BiasPrior prior;  ///< Over all radars at once (any mean, full information). Default: none.
  /// The centre of the earth in the common frame, when the network is on a curved earth: the
  /// targets then fly level (constant height) and their paths curve down by the known
  /// |v_h|^2 / distance, which the motion model carries as a known acceleration (docs/model.md
  /// eq. 16b). Default none: straight lines (a flat frame).
  std::optional<Vec3> earth_centre_m;
  /// Throws InputError naming the bad option.
  void validate(std::size_t num_radars) const;
};

/// Goodness of fit of the motion model: the sum over targets of the data's cost at the bias
/// estimate against chi-square(dof) (eq. 22). A process noise that is too small for how the
/// targets really fly shows up here first.
struct MotionConsistency {
  double chi2 = 0.0;
  double dof = 0.0;
  double p_value = 1.0;  ///< P(chi-square(dof) >= chi2).
  double alpha = 0.01;
  bool flagged = false;  ///< p_value < alpha.
  int targets = 0;
  int targets_flagged = 0;  ///< Targets whose own test fails at alpha.
  std::string briefReport() const;
};

class DynamicEstimator final : public RegistrationEstimator {
 public:
  /// `parallel` runs each scan's per-target work; it must outlive the estimator.
  DynamicEstimator(std::vector<RadarSite> sites, std::shared_ptr<const BiasModel> model,
                   DynamicOptions options = {}, const Parallel& parallel = serialParallel());
  ~DynamicEstimator() override;

  void addScan(const Scan& scan) override;
  BiasInformation information() const override;
  BiasEstimate estimate() const override { return estimate_; }
  const IntakeCounts& intake() const override { return intake_; }

  MotionConsistency consistency() const;
  /// Targets with a filter (not retired).
  std::size_t numTargets() const;
  /// Targets retired so far (see DynamicOptions::retire_after_s).
  std::int64_t retiredTargets() const { return retired_targets_; }
  /// Of those, retired early because max_open_targets were open.
  std::int64_t retiredForLimit() const { return retired_for_limit_; }
  /// Of those, retired because their label jumped (DynamicOptions::split_jumps).
  std::int64_t labelSplits() const { return label_splits_; }
  /// The network biases the next scan is linearised at.
  const VecX& linearizationPoint() const { return b_lin_; }
  VecX biasLinearization() const override { return b_lin_; }
  /// Filter replays done by re-linearisation, summed over targets.
  std::int64_t replays() const { return replays_; }
  /// The divergence guard's alarms and, when the estimate is diverged, why.
  const DivergenceState& divergence() const { return guard_.state(); }
  std::string divergenceReason() const override { return guard_.state().reason; }
  ResidualFit residualFit() const override {
    const MotionConsistency c = consistency();
    return {c.chi2, c.dof};
  }

  /// A target still open (not retired): its filter, and the reports kept to linearise it again.
  struct TargetState {
    /// A stored report (radar >= 0: polar, with the extra ENU variance), or radar -1: the
    /// target's own position report (ENU, with its variance).
    struct Observation {
      RadarIndex radar = 0;
      Vec3 value = Vec3::Zero();
      double var = 0.0;
    };
    std::uint64_t label = 0;
    std::vector<Observation> observations;
    std::vector<double> times;          ///< Per scan of this target.
    std::vector<std::uint32_t> starts;  ///< First observation of each scan, and the end.
    TargetInformation::Parts filter;
    LocalInformation local;              ///< Its information on the biases now.
    std::vector<RadarIndex> lin_radars;  ///< The biases it was last linearised at.
    VecX lin_b;
    Vec6 state = Vec6::Zero();  ///< Meaningful only with has_state.
    bool has_state = false;
    /// With process noise: the smoothed states (position, velocity) of the scans at the last
    /// replay, all NaN where not yet determined.
    std::vector<Vec6> smooth;
  };
  /// Everything the estimator has learnt, as plain data: restore() on a new estimator over the
  /// same sites and options continues as this one would.
  struct State {
    std::vector<TargetState> targets;
    BiasInformation retired;  ///< The retired targets' information.
    std::int64_t retired_targets = 0;
    std::int64_t retired_for_limit = 0;
    std::int64_t label_splits = 0;
    double retired_chi2 = 0.0, retired_dof = 0.0;
    int retired_tested = 0, retired_flagged = 0;
    VecX linearization_point;
    IntakeCounts intake;
    std::int64_t replays = 0;
    double last_time_s = -std::numeric_limits<double>::infinity();  ///< Of the last scan.
    DivergenceState divergence;
  };
  State state() const;
  /// Replaces what this estimator has learnt by `state`. Throws InputError naming the field
  /// when it does not fit the network (sizes, radar indices, order, non-finite values).
  void restore(const State& state);
  const char* stateKind() const override { return "dynamic"; }
  StateNode saveState() const override;
  void restoreState(const StateReader& state) override;

 private:
  struct Target;
  void solve();
  // The steps of addScan: targets whose label jumped retired, the groups' observations
  // appended to their targets (returns the targets touched), their filter steps, and the
  // replays of the targets whose biases moved.
  void splitJumps(const std::vector<TargetObservations>& groups, double time_s);
  std::vector<std::size_t> appendObservations(const std::vector<TargetObservations>& groups,
                                              double time_s);
  void filterStep(const std::vector<std::size_t>& touched);
  void relinearize();
  /// A target from its saved state; throws InputError under `field`.
  std::unique_ptr<Target> restoreTarget(const TargetState& ts, const std::string& field,
                                        double last_time_s) const;
  void checkDivergence();
  std::vector<RadarSite> sites_;
  std::shared_ptr<const BiasModel> model_;
  DynamicOptions options_;
  const Parallel& parallel_;
  /// Retires the targets silent for retire_after_s, those past max_open_targets, and those
  /// marked in `also` (one flag per target, or null).
  void retire(double now_s, const std::vector<char>* also = nullptr);
  /// Whether `obs` lies farther from target `t` than any aircraft could have flown.
  bool jumped(const Target& t, const TargetObservations& obs, double time_s) const;
  std::vector<std::unique_ptr<Target>> targets_;
  std::unordered_map<std::uint64_t, std::size_t> index_;
  BiasInformation retired_;  // the retired targets' information, in retirement order
  std::int64_t retired_targets_ = 0;
  std::int64_t retired_for_limit_ = 0;
  std::int64_t label_splits_ = 0;
  double retired_chi2_ = 0.0, retired_dof_ = 0.0;  // their motion-model fit when retired
  int retired_tested_ = 0, retired_flagged_ = 0;
  VecX noise_;             // sensor sigma per bias component
  BiasInformation prior_;  // the priors' information (eq. 6 form)
  std::vector<bool> fixed_;
  bool time_offsets_ = false;  // some radar estimates its time offset
  BiasInformation total_;
  BiasEstimate estimate_;
  DivergenceGuard guard_;
  VecX b_lin_;
  IntakeCounts intake_;
  std::int64_t replays_ = 0;
  double last_time_ = -std::numeric_limits<double>::infinity();
};

}  // namespace radreg
