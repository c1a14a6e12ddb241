// What is known about the radars' biases beforehand: priors and reference radars (the gauge
// that fixes the absolute frame, docs/model.md sec. 7).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "radreg/engine/information.hpp"
#include "radreg/engine/network.hpp"
#include "radreg/engine/types.hpp"

namespace radreg {

/// What is known about a radar's bias beforehand.
struct RadarPrior {
  bool reference = false;  ///< Known to be bias-free: its bias is fixed at zero.
  /// Which components are estimated (range, azimuth, elevation or height); one that is not is
  /// known to be zero, like a reference radar's. Default all.
  std::array<bool, kBiasDim> estimate{true, true, true};
  std::optional<Vec3> sigma;  ///< Gaussian prior N(mean, diag(sigma^2)): m, rad, rad.
  /// The prior's mean (m, rad, rad); only with `sigma`. Default zero.
  Vec3 mean = Vec3::Zero();
};

/// A prior on all radars' biases at once, with any mean and a full information matrix: the
/// cost (b - mean)' information (b - mean) (docs/model.md sec. 14, eq. 24). The information may be
/// singular (nothing is known along its null space) and couple radars: a saved estimate's
/// information and mean seed a new run this way. Empty (default): none.
struct BiasPrior {
  VecX mean;         ///< Radar-major (m, rad, rad per radar).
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
/// are not estimated.
std::vector<bool> referenceMask(const std::vector<RadarPrior>& priors, int dim);

}  // namespace radreg
