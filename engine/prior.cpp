#include "radreg/engine/prior.hpp"

#include <cmath>
#include <sstream>
#include <string>

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/information.hpp"

namespace radreg {

void validatePriors(const std::vector<RadarPrior>& priors, std::size_t num_radars) {
  if (!priors.empty() && priors.size() != num_radars)
    throw InputError("priors", "must have one entry per radar (" + std::to_string(num_radars) +
                                   "), got " + std::to_string(priors.size()));
  for (std::size_t i = 0; i < priors.size(); ++i) {
    const std::string field = "radars[" + std::to_string(i) + "]";
    if (priors[i].reference && priors[i].sigma)
      throw InputError(field,
                       "a reference radar is known to be bias-free; it cannot also have "
                       "prior_sigma (give one or the other)");
    if (priors[i].sigma) {
      for (int k = 0; k < kBiasDim; ++k) {
        const double v = (*priors[i].sigma)[k];
        if (!(std::isfinite(v) && v > 0.0)) {
          std::ostringstream os;
          os << "must be positive and finite, got " << v;
          throw InputError(field + ".prior_sigma." + std::string(biasComponentName(k)), os.str());
        }
      }
    }
  }
}

VecX priorInformation(const std::vector<RadarPrior>& priors, int dim) {
  VecX out = VecX::Zero(dim);
  for (std::size_t r = 0; r < priors.size(); ++r)
    if (priors[r].sigma)
      out.segment<kBiasDim>(biasOffset(static_cast<RadarIndex>(r))) =
          priors[r].sigma->cwiseAbs2().cwiseInverse();
  return out;
}

std::vector<bool> referenceMask(const std::vector<RadarPrior>& priors, int dim) {
  std::vector<bool> out(static_cast<std::size_t>(dim), false);
  for (std::size_t r = 0; r < priors.size(); ++r)
    if (priors[r].reference)
      for (int k = 0; k < kBiasDim; ++k) out[biasOffset(static_cast<RadarIndex>(r)) + k] = true;
  return out;
}

}  // namespace radreg
