#include "radreg/engine/network.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/error.hpp"

namespace radreg {

void validateSites(const std::vector<RadarSite>& sites) {
  if (sites.empty()) throw InputError("radars", "the radar list is empty");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const std::string field = "radars[" + std::to_string(i) + "]";
    const RadarSite& s = sites[i];
    if (s.id.empty()) throw InputError(field + ".id", "must not be empty");
    if (!ids.insert(s.id).second) throw InputError(field + ".id", "duplicate id '" + s.id + "'");
    if (!s.position.allFinite()) throw InputError(field + ".position", "must be finite");
    for (int k = 0; k < kPolarDim; ++k) {
      if (!(std::isfinite(s.sigma[k]) && s.sigma[k] > 0.0)) {
        std::ostringstream os;
        os << "must be positive and finite, got " << s.sigma[k];
        throw InputError(field + ".sigma." + std::string(biasComponentName(k)), os.str());
      }
    }
  }
}

}  // namespace radreg
