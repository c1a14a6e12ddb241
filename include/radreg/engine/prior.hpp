// What is known about the radars' biases beforehand: priors and reference radars (the gauge
// that fixes the absolute frame, docs/model.md sec. 7).
#pragma once

#include <Eigen/SparseCore>

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "radreg/engine/information.hpp"
#include "radreg/engine/network.hpp"
#include "radreg/engine/types.hpp"

namespace radreg {

/// Which bias components a radar estimates, by index (kRange ... kTimeOffset).
using BiasMask = std::array<bool, kBiasDim>;
/// What a radar estimates unless told: range, azimuth and elevation; range and azimuth for one
/// that measures height (a height bias is seen only against references, docs/model.md
/// sec. 17). The range gain and the time offset only when asked: most radars have none worth
/// the extra unknown.
inline BiasMask defaultEstimate(Measures m) {
  if (m == Measures::kAtmosphere)  // QNH and temperature (kQnhSlot, kTemperatureSlot)
    return BiasMask{true, false, true, false, false};
  return m == Measures::kRangeAzimuthHeight ? BiasMask{true, true, false, false, false}
                                            : BiasMask{true, true, true, false, false};
}

/// True for the components beyond the three polar offsets (range gain, time offset): those
/// that are estimated only when asked, and shown only where estimated or set.
inline constexpr bool isOptionalComponent(int k) { return k >= kPolarDim; }

/// The largest range gain taken as one (|g| below it): 10 % is 10 km at 100 km, far beyond
/// any radar's; the model's linearisation assumes a small one.
inline constexpr double kMaxRangeGain = 0.1;
/// The largest time offset taken as one (|tau| below it, s): the estimators predict a target
/// along a straight line over it (eq. 4c).
inline constexpr double kMaxTimeOffsetS = 10.0;

/// What is known about a radar's bias beforehand.
/// The smallest prior sigma accepted, as a fraction of the component's scale (its sensor
/// sigma, eq. 8): 1e-3.
inline constexpr double kMinPriorSigmaOverScale = 1e-3;

struct RadarPrior {
  bool reference = false;  ///< Known to be bias-free: its bias is fixed at zero.
  /// Which components are estimated (range, azimuth, elevation or height, range gain, time
  /// offset); one
  /// that is not is known to be zero, like a reference radar's. Default defaultEstimate().
  BiasMask estimate = defaultEstimate(Measures::kRangeAzimuthElevation);
  /// Gaussian prior N(mean, diag(sigma^2)): m, rad, rad, dimensionless, s. A component's sigma
  /// may be infinite: nothing is known of it beforehand.
  std::optional<BiasVec> sigma;
  /// The prior's mean (m, rad, rad, dimensionless, s); only with `sigma`. Default zero.
  BiasVec mean = BiasVec::Zero();
};

/// A prior on all radars' biases at once, with any mean and a full information matrix: the
/// cost (b - mean)' information (b - mean) (docs/model.md sec. 14, eq. 24). The information may be
/// singular (nothing is known along its null space) and couple radars: a saved estimate's
/// information and mean seed a new run this way. Empty (default): none.
struct BiasPrior {
  VecX mean;         ///< Radar-major (m, rad, rad, gain, s per radar).
  MatX information;  ///< Symmetric positive semi-definite, dim x dim.

  bool empty() const { return mean.size() == 0; }
  /// The prior N(mean, covariance); throws InputError unless `covariance` is symmetric
  /// positive definite.
  static BiasPrior fromCovariance(const VecX& mean, const MatX& covariance);
  /// Throws InputError naming the bad field: sizes other than `dim`, non-finite entries, an
  /// information that is not symmetric positive semi-definite, angles outside (-pi, pi].
  void validate(int dim) const;
};

/// The diagonal information the radar priors add, radar-major (zero without a prior).
VecX priorInformation(const std::vector<RadarPrior>& priors, int dim);
/// Everything known beforehand as information in the absolute form of eq. 6 (Y, y = Y mean):
/// the radar priors and `network` added.
BiasInformation priorTerm(const std::vector<RadarPrior>& priors, const BiasPrior& network, int dim);
/// The same term with Y as its non-zero entries (duplicates add up), without the dense
/// dim x dim matrix: a network of hundreds of radars has a diagonal prior, and its dense form
/// is megabytes of zeros.
struct SparsePriorTerm {
  std::vector<Eigen::Triplet<double>> Y;
  VecX y;
};
SparsePriorTerm sparsePriorTerm(const std::vector<RadarPrior>& priors, const BiasPrior& network,
                                int dim);
/// True when some prior has a non-zero mean or couples components (estimators that take only
/// zero-mean diagonal priors refuse these).
bool hasGeneralPrior(const std::vector<RadarPrior>& priors, const BiasPrior& network);
/// Checks priors: none, or one per radar; a reference has no prior_sigma; sigmas positive and
/// finite; means finite with angles in (-pi, pi] (elevations inside (-pi/2, pi/2) when `sites`
/// tell which radars measure elevation), and zero for a component that is not estimated.
/// Throws InputError naming the radar and field.
void validatePriors(const std::vector<RadarPrior>& priors, std::size_t num_radars,
                    const std::vector<RadarSite>* sites = nullptr);
/// True for the bias components known to be zero: all of a reference radar's, and those that
/// are not estimated. A radar without a prior (beyond `priors`' end, or with `priors` empty)
/// has RadarPrior's defaults: its range gain and time offset are fixed.
std::vector<bool> referenceMask(const std::vector<RadarPrior>& priors, int dim);
/// True for the components that are not estimated (RadarPrior::estimate, with the same
/// defaults), whether or not the radar is a reference.
std::vector<bool> unestimatedMask(const std::vector<RadarPrior>& priors, int dim);

}  // namespace radreg
