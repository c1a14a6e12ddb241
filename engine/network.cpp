#include "radreg/engine/network.hpp"

#include <Eigen/LU>
#include <cmath>
#include <set>
#include <sstream>

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"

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

Vec3 commonFromPolar(const RadarSite& site, const Vec3& polar, Mat3* J_common_polar) {
  const Vec3 r = enuFromPolar(polar, J_common_polar);
  if (J_common_polar) *J_common_polar = site.axes * *J_common_polar;
  return commonFromLocal(site, r);
}

Vec3 unbiasedCommonFromPolar(const RadarSite& site, const Vec3& polar, Mat3* J_common_polar) {
  const Vec3 r = unbiasedEnuFromPolar(polar, site.sigma, J_common_polar);
  if (J_common_polar) *J_common_polar = site.axes * *J_common_polar;
  return commonFromLocal(site, r);
}

Vec3 polarFromCommon(const RadarSite& site, const Vec3& p, Mat3* J_polar_common) {
  const Vec3 polar = polarFromEnu(localFromCommon(site, p), J_polar_common);
  if (J_polar_common) *J_polar_common = *J_polar_common * site.axes.transpose();
  return polar;
}

Mat3 jacobianCommonPolarAt(const RadarSite& site, const Vec3& p) {
  return site.axes * jacobianEnuPolarAt(localFromCommon(site, p));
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
    // A rotation: orthonormal columns, right-handed (to round-off of a geodetic conversion).
    if (!s.axes.allFinite() ||
        (s.axes.transpose() * s.axes - Mat3::Identity()).cwiseAbs().maxCoeff() > 1e-9 ||
        !(s.axes.determinant() > 0.0))
      throw InputError(field + ".axes", "must be a rotation (orthonormal, right-handed)");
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
