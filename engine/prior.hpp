// What is known about the radars' biases beforehand: priors and reference radars (the gauge
// that fixes the absolute frame, docs/model.md sec. 7).
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "radreg/engine/types.hpp"

namespace radreg {

/// What is known about a radar's bias beforehand.
struct RadarPrior {
  bool reference = false;     ///< Known to be bias-free: its bias is fixed at zero.
  std::optional<Vec3> sigma;  ///< Gaussian prior N(0, diag(sigma^2)): m, rad, rad.
};

/// The diagonal information N(0, diag(sigma^2)) priors add, radar-major (zero without a prior).
VecX priorInformation(const std::vector<RadarPrior>& priors, int dim);
/// Checks priors: none, or one per radar; a reference has no prior_sigma; sigmas positive and
/// finite. Throws InputError naming the radar and field.
void validatePriors(const std::vector<RadarPrior>& priors, std::size_t num_radars);
/// True for the bias components of reference radars (fixed at zero).
std::vector<bool> referenceMask(const std::vector<RadarPrior>& priors, int dim);

}  // namespace radreg
