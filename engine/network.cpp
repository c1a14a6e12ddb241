#include "radreg/engine/network.hpp"

#include <cmath>
#include <set>
#include <sstream>

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/error.hpp"

namespace radreg {

ReportFault checkPolar(RadarIndex radar, const Vec3& polar, const std::vector<RadarSite>& sites) {
  if (radar < 0 || static_cast<std::size_t>(radar) >= sites.size())
    return ReportFault::kUnknownRadar;
  if (!polar.allFinite() || !(polar[kRange] > 0.0)) return ReportFault::kInvalid;
  const Vec3& sigma = sites[static_cast<std::size_t>(radar)].sigma;
  // eq. 3b: the conversion is linear in range and its angle terms scale with D cos(el); below
  // these the noise, not the model, decides where the report lands.
  if (polar[kRange] < kMinRangeSigmas * sigma[kRange] ||
      std::cos(polar[kElevation]) < kMinCosElevationSigmas * sigma[kElevation])
    return ReportFault::kGeometry;
  return ReportFault::kNone;
}

ReportFault checkReport(const Report& report, const std::vector<RadarSite>& sites) {
  const ReportFault f = checkPolar(report.radar, report.polar, sites);
  if (f != ReportFault::kNone) return f;
  if (!(std::isfinite(report.extra_sigma_m) && report.extra_sigma_m >= 0.0))
    return ReportFault::kInvalid;
  return ReportFault::kNone;
}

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
