// The guard that keeps a wrong estimate from being applied (docs/model.md sec. 21): an
// estimate inconsistent with its own residuals, or one that moved further between two
// consecutive solves than its covariance allows, is reported as SolveStatus::kDiverged with
// nothing applied.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "radreg/engine/solver.hpp"

namespace radreg {

struct DivergenceOptions {
  /// A component observable in two consecutive estimates that moved by more than this many of
  /// the earlier one's sigmas (eq. 33a). A consistent estimator's step has at most the earlier
  /// variance, so a false alarm has probability below 2e-9 per component and solve. Default 6.
  double max_step_sigmas = 6.0;
  /// The residual test's false-alarm probability per solve (eq. 33b): the data's chi-square at
  /// the estimate above its 1 - alpha quantile. Default 1e-6.
  double residual_alpha = 1e-6;
  /// After a step alarm the estimate stays diverged until the information in every component
  /// observable at the alarm has grown by this factor (its sigma shrunk by its square root):
  /// most of what the estimate then rests on came after the jump. Default 2.
  double recovery_factor = 2.0;
  /// Throws InputError naming the bad option.
  void validate() const;
};

/// What the guard saw, for reports and for a saved state.
struct DivergenceState {
  std::int64_t step_alarms = 0;      ///< Solves whose step exceeded max_step_sigmas.
  std::int64_t residual_alarms = 0;  ///< Solves whose residual test failed.
  /// While held after a step alarm: each component's sigma at the alarm (0 where it was
  /// unobservable or fixed); empty when not held.
  VecX hold_sigma;
  /// The last estimate checked (mean, and sigma with 0 where not observable; empty before the
  /// first): the step's origin.
  VecX last_mean, last_sigma;
  /// Why the last estimate was diverged, or empty.
  std::string reason;
};

/// Checks each new estimate against the one before and against its residuals. Not
/// thread-safe; one per estimator.
class DivergenceGuard {
 public:
  explicit DivergenceGuard(DivergenceOptions options = {});

  /// Checks `estimate` (the next solve) and marks it kDiverged, nothing applied, when it
  /// fails. `chi2` / `dof`: the data's cost at the estimate and its degrees of freedom
  /// (dof <= 0: no residual test). Returns true when the estimate is diverged.
  /// `sites` (optional) name the radars and components in the reason.
  bool check(BiasEstimate& estimate, double chi2 = 0.0, double dof = 0.0,
             const std::vector<RadarSite>* sites = nullptr);

  const DivergenceState& state() const { return state_; }
  /// Throws InputError naming the field when `state` does not fit a network of `dim`
  /// components (sizes, negative counts, non-finite means).
  void restore(const DivergenceState& state, int dim);
  const DivergenceOptions& options() const { return options_; }

 private:
  DivergenceOptions options_;
  DivergenceState state_;
};

/// Marks `estimate` diverged: status kDiverged, no component applied.
void markDiverged(BiasEstimate& estimate);

/// The residual test of the estimators that solve on demand (the pseudo-measurement ones).
struct ResidualTestOptions {
  /// For data whose errors are independent (a radar's own reports): the chi-square test's
  /// false-alarm probability per solve (eq. 33b). 0 turns it off. Default 1e-6.
  double alpha = 1e-6;
  /// For data whose errors are correlated in time (the time-aligned reports of local tracks,
  /// whose chi-square has a spread no one knows): the largest variance factor chi2 / dof
  /// taken (eq. 33d), the square of the factor by which the reported sigmas may be too small.
  /// Default +inf (off).
  double max_variance_factor = std::numeric_limits<double>::infinity();
  /// Throws InputError naming the bad option.
  void validate() const;
};

/// Eqs. 33b and 33d, for the estimators that solve on demand: when the data's chi-square
/// `chi2` at the estimate is beyond the 1 - alpha quantile of chi-square(`dof`), or chi2 / dof
/// beyond max_variance_factor, or chi2 is infinite, marks `estimate` diverged and returns why;
/// else returns empty. No test when dof <= 0 or chi2 is NaN (a cost not known,
/// LocalInformation::cost).
std::string residualTest(BiasEstimate& estimate, double chi2, double dof,
                         const ResidualTestOptions& options);

}  // namespace radreg
