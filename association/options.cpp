// The association's modes and options (AssociationOptions::validate).
#include "radreg/association/front_end.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <sstream>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "radreg/association/assignment.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/engine/prior.hpp"

namespace radreg::association {

const char* toString(AssociationMode m) {
  switch (m) {
    case AssociationMode::kEstimated:
      return "estimated";
    case AssociationMode::kTruth:
      return "truth";
    case AssociationMode::kNearest:
      return "nearest";
  }
  return "?";
}

AssociationMode associationModeFromString(const std::string& name, const std::string& field) {
  if (name == "estimated") return AssociationMode::kEstimated;
  if (name == "truth") return AssociationMode::kTruth;
  if (name == "nearest") return AssociationMode::kNearest;
  throw InputError(field, "must be estimated, truth or nearest, got '" + name + "'");
}

void AssociationOptions::validate() const {
  auto positive = [](const char* field, double v) {
    if (!(std::isfinite(v) && v > 0.0)) {
      std::ostringstream os;
      os << "must be positive and finite, got " << v;
      throw InputError(field, os.str());
    }
  };
  positive("gate", gate);
  if (picture_missed_scans < 0)
    throw InputError("picture_missed_scans",
                     "must be >= 0, got " + std::to_string(picture_missed_scans));
  if (max_missed_scans < 1)
    throw InputError("max_missed_scans", "must be >= 1, got " + std::to_string(max_missed_scans));
  positive("max_align_s", max_align_s);
  if (!(divergence_alpha >= 0.0 && divergence_alpha < 1.0))
    throw InputError("divergence_alpha",
                     "must be in [0, 1), got " + std::to_string(divergence_alpha));
  if (!(std::isfinite(ambiguity_margin) && ambiguity_margin >= 0.0))
    throw InputError("ambiguity_margin", "must be >= 0, got " + std::to_string(ambiguity_margin));
  if (!(std::isfinite(process_noise) && process_noise >= 0.0))
    throw InputError("process_noise", "must be >= 0, got " + std::to_string(process_noise));
  if (confirm_scans < 1)
    throw InputError("confirm_scans", "must be >= 1, got " + std::to_string(confirm_scans));
  if (confirm_isolated_scans < 1)
    throw InputError("confirm_isolated_scans",
                     "must be >= 1, got " + std::to_string(confirm_isolated_scans));
  if (release_scans < 1)
    throw InputError("release_scans", "must be >= 1, got " + std::to_string(release_scans));
  for (int k = 0; k < kBiasDim; ++k) positive("initial_bias_sigma", initial_bias_sigma[k]);
  for (int k = 0; k < kAtmosphereDim; ++k)
    positive("initial_atmosphere_sigma", initial_atmosphere_sigma[k]);
}

}  // namespace radreg::association
