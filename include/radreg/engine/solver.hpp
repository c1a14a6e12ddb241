// Solving merged bias information: estimate, covariance, observability and the decision what
// to apply (docs/model.md, eqs. 8-9).
#pragma once

#include <string>
#include <vector>

#include "radreg/engine/information.hpp"
#include "radreg/engine/network.hpp"
#include "radreg/engine/parallel.hpp"

namespace radreg {

/// When a component counts as observable and when its estimate is applied (docs/model.md
/// sec. 5, eq. 9).
struct ObservabilityOptions {
  /// Eigenvalues of the noise-normalised information below this fraction of the largest one are
  /// treated as zero (an unobservable direction). Default 1e-9.
  double rank_tolerance = 1e-9;
  /// ... and below this absolute value (docs/model.md eq. 8): a direction along which the
  /// posterior sigma would exceed 1 / sqrt(min_information) sensor sigmas (100 by default) is
  /// no information. Round-off in an information that has none (a radar's first scans, seen
  /// alone) is then never mistaken for it. Default 1e-4.
  double min_information = 1e-4;
  /// A component is applied only if its posterior sigma is at most this multiple of the
  /// sensor's noise sigma of that component: a correction less certain than one report
  /// would add more error than it removes on unbiased radars. Default 1.0.
  double max_sigma_over_noise = 1.0;
  /// A component is applied only if |estimate| >= this many posterior sigmas: a bias that the
  /// data cannot tell from zero is not applied, so an unbiased radar is not made worse.
  /// Default 3.0 (0.27 % false applications on an unbiased component).
  double min_significance = 3.0;

  /// Throws InputError naming the bad option.
  void validate() const;
};

enum class SolveStatus {
  kNoData,               ///< No information at all.
  kUnobservable,         ///< Information, but no single component is observable.
  kPartiallyObservable,  ///< Some components observable, some not (gauge freedom).
  kObservable,           ///< The information matrix has full rank.
  /// The estimate is not consistent with its own residuals or moved further between updates
  /// than its covariance allows (docs/model.md sec. 21): reported, never applied.
  kDiverged,
};
/// The number of SolveStatus values (for tables indexed by status).
inline constexpr int kSolveStatusCount = 5;
const char* toString(SolveStatus s);

/// Network-wide bias solution. Vectors are indexed like BiasInformation (radar-major).
struct BiasEstimate {
  SolveStatus status = SolveStatus::kNoData;
  VecX mean;        ///< Minimum-norm estimate in the observable subspace; azimuths in (-pi, pi].
  MatX covariance;  ///< Pseudo-inverse of the information (finite only where observable).
  VecX sigma;       ///< Posterior std per component; +inf where unobservable.
  std::vector<bool> observable;
  std::vector<bool> applied;  ///< Per-component decision of ObservabilityOptions.
  int rank = 0;
  double condition = 0.0;  ///< Of the noise-normalised information; +inf if rank-deficient.

  BiasVec radarBias(RadarIndex r) const;
  /// The estimate with components that are not applied set to zero: what compensation uses.
  BiasVec appliedBias(RadarIndex r) const;
  /// One line: status, rank, condition, components applied.
  std::string briefReport() const;
};

/// The range whose change by one range sigma sets a range gain's scale: a gain of
/// sigma_range / kRangeGainScaleM moves a target there by one range sigma.
inline constexpr double kRangeGainScaleM = 100e3;
/// The speed that sets a time offset's scale: an offset of sigma_range / kTimeOffsetScaleMps
/// moves a target at that speed by one range sigma.
inline constexpr double kTimeOffsetScaleMps = 100.0;
/// The scale of `site`'s bias components: its noise sigmas (m, rad, rad or m), for the range
/// gain sigma_range / kRangeGainScaleM and for the time offset sigma_range / kTimeOffsetScaleMps
/// (eq. 8).
BiasVec biasScale(const Vec3& noise_sigma);
inline BiasVec biasScale(const RadarSite& site) { return biasScale(site.sigma); }
/// biasScale of every radar, radar-major: the normalisation of eq. 8.
VecX noiseScale(const std::vector<RadarSite>& sites);

/// Solves `info` with components normalised by the sensors' noise sigmas, so that rank and
/// condition compare metres with radians fairly (eq. 8), and applies the decision rule (eq. 9).
/// The components that no radar estimates by default (the range gains) are fixed at zero, as
/// by the overload below with referenceMask({}, info.dim()).
BiasEstimate solveBias(const BiasInformation& info, const std::vector<RadarSite>& sites,
                       const ObservabilityOptions& options = {});

/// As above, with the components where `fixed[i]` is true known to be zero (reference radars):
/// they are removed from the system (estimate 0, sigma 0, observable, never applied).
BiasEstimate solveBias(const BiasInformation& info, const std::vector<RadarSite>& sites,
                       const std::vector<bool>& fixed, const ObservabilityOptions& options = {});

/// As above, solved as separate problems, side by side on `parallel`: one per group of radars
/// (`group_of`: a group index >= 0 per radar), whose information must not couple radars of
/// different groups (coupledGroups). Rank and status are over all groups; the condition is the
/// worst group's, each group's rank judged against its own largest eigenvalue. With one group
/// it is the overload above. Throws InputError for sizes that do not fit.
BiasEstimate solveBias(const BiasInformation& info, const std::vector<RadarSite>& sites,
                       const std::vector<bool>& fixed, const std::vector<int>& group_of,
                       const ObservabilityOptions& options, const Parallel& parallel);

/// `group_of` (a group per radar, such as the radar-pair graph's connected components) with the
/// groups joined wherever `info` couples them (a prior across radars), renumbered in the order
/// of their first radar.
std::vector<int> coupledGroups(const BiasInformation& info, std::vector<int> group_of);

}  // namespace radreg
