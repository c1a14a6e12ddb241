// The interface every registration estimator implements: a stream of scans in, mergeable
// information and a bias estimate out, readable at any time.
#pragma once

#include <cstdint>
#include <iterator>
#include <span>
#include <string>

#include "radreg/engine/information.hpp"
#include "radreg/engine/network.hpp"
#include "radreg/engine/solver.hpp"

namespace radreg {

/// What happened to every report an estimator received: each one is used or rejected with a
/// reason, so nothing is lost silently.
struct IntakeCounts {
  std::int64_t received = 0;
  std::int64_t used = 0;
  std::int64_t rejected_invalid = 0;        ///< Non-finite values or range <= 0.
  std::int64_t rejected_geometry = 0;       ///< Near the radar's site, zenith or nadir.
  std::int64_t rejected_unknown_radar = 0;  ///< Radar index outside the network.
  std::int64_t rejected_unpaired = 0;       ///< No report of another radar for that target.
  std::int64_t rejected_duplicate = 0;      ///< Two reports of one radar for one target.
  std::int64_t rejected_not_in_unit = 0;    ///< Radar not handled by this estimator.
  /// Cooperative targets' own position reports, counted apart from the radars' (the above
  /// count radar reports only): each used, or rejected as invalid (non-finite, sigma <= 0),
  /// as a second one for its target at one time, or as unpaired (no radar saw the target
  /// then: the pseudo-measurement estimators need a radar report beside it).
  std::int64_t references_received = 0;
  std::int64_t references_used = 0;
  std::int64_t references_rejected_invalid = 0;
  std::int64_t references_rejected_duplicate = 0;
  std::int64_t references_rejected_unpaired = 0;

  std::int64_t rejected() const {
    return rejected_invalid + rejected_geometry + rejected_unknown_radar + rejected_unpaired +
           rejected_duplicate + rejected_not_in_unit;
  }
  std::string summary() const;
  /// Throws InputError naming the count when one is negative or used and rejected do not add up to
  /// `received` (counts restored from a saved state).
  void validate(const std::string& field) const;
  /// Counts one rejected report under its fault (not kNone).
  void reject(ReportFault fault) {
    switch (fault) {
      case ReportFault::kUnknownRadar:
        ++rejected_unknown_radar;
        break;
      case ReportFault::kInvalid:
        ++rejected_invalid;
        break;
      case ReportFault::kGeometry:
        ++rejected_geometry;
        break;
      case ReportFault::kNone:
        break;
    }
  }
  IntakeCounts& operator+=(const IntakeCounts& o);
};

/// One count of IntakeCounts: its name (under "references" for the cooperative targets' own)
/// and its member. kIntakeCounts lists every count once, in the order the reports and the
/// state file give them: the sum, the state file, the JSON reports and the campaign's
/// messages all read this list, so that a count added here reaches all of them.
struct IntakeCountField {
  const char* name;
  std::int64_t IntakeCounts::*member;
  bool reference;  ///< A cooperative target's report, not a radar's.
};
inline constexpr IntakeCountField kIntakeCounts[] = {
    {"received", &IntakeCounts::received, false},
    {"used", &IntakeCounts::used, false},
    {"rejected_invalid", &IntakeCounts::rejected_invalid, false},
    {"rejected_geometry", &IntakeCounts::rejected_geometry, false},
    {"rejected_unknown_radar", &IntakeCounts::rejected_unknown_radar, false},
    {"rejected_unpaired", &IntakeCounts::rejected_unpaired, false},
    {"rejected_duplicate", &IntakeCounts::rejected_duplicate, false},
    {"rejected_not_in_unit", &IntakeCounts::rejected_not_in_unit, false},
    {"received", &IntakeCounts::references_received, true},
    {"used", &IntakeCounts::references_used, true},
    {"rejected_invalid", &IntakeCounts::references_rejected_invalid, true},
    {"rejected_duplicate", &IntakeCounts::references_rejected_duplicate, true},
    {"rejected_unpaired", &IntakeCounts::references_rejected_unpaired, true},
};
static_assert(sizeof(IntakeCounts) == std::size(kIntakeCounts) * sizeof(std::int64_t),
              "every count of IntakeCounts is in kIntakeCounts");

inline IntakeCounts& IntakeCounts::operator+=(const IntakeCounts& o) {
  for (const IntakeCountField& f : kIntakeCounts) this->*f.member += o.*f.member;
  return *this;
}

/// The data's residual chi-square at the current estimate and its degrees of freedom (the
/// goodness of fit, docs/model.md eqs. 22 and 33c); dof 0 when the estimator has none, and chi2
/// NaN when it is not known (a state saved without it).
struct ResidualFit {
  double chi2 = 0.0;
  double dof = 0.0;
};

class StateNode;
class StateReader;

class RegistrationEstimator {
 public:
  virtual ~RegistrationEstimator() = default;
  /// Feeds one scan. Scans should come in time order; each is linearised at the estimate
  /// current when it arrives.
  virtual void addScan(const Scan& scan) = 0;
  /// Feeds scans in order: the same state as addScan on each in turn (an estimator may do
  /// work for several at once).
  virtual void addScans(std::span<const Scan> scans) {
    for (const Scan& s : scans) addScan(s);
  }
  /// Information accumulated so far, mergeable with other estimators' over the same radars.
  virtual BiasInformation information() const = 0;
  /// Current estimate with covariance and observability.
  virtual BiasEstimate estimate() const = 0;
  virtual const IntakeCounts& intake() const = 0;
  /// Why the estimate is SolveStatus::kDiverged (docs/model.md sec. 21), or empty: an
  /// estimator with a divergence guard says.
  virtual std::string divergenceReason() const { return {}; }
  /// The goodness of fit of the current estimate.
  virtual ResidualFit residualFit() const { return {}; }
  /// The biases of every radar (kBiasDim each, radar-major) at which the next scan is
  /// linearised: where a monitor of the same data linearises too.
  virtual VecX biasLinearization() const = 0;

  /// The kind its state is saved as: "pairwise", "network", "dynamic" or "askf".
  virtual const char* stateKind() const = 0;
  /// Everything it has learnt, as a tree (state_node.hpp): restoreState() of it on a new
  /// estimator of the same kind, sites and options continues as this one would.
  virtual StateNode saveState() const = 0;
  /// Replaces what it has learnt by a saved state. Throws InputError naming the field (under
  /// `state`'s path) of a value that is missing, of the wrong type or that does not fit the
  /// network.
  virtual void restoreState(const StateReader& state) = 0;
};

}  // namespace radreg
