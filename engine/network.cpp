#include "radreg/engine/network.hpp"

#include <Eigen/LU>
#include <cmath>
#include <set>
#include <sstream>

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"

namespace radreg {

namespace {

bool refracted(const RadarSite& site) { return site.refraction_k != 1.0 && !site.datum.flat(); }

// sin(elevation) at which range `d` in azimuth `a` reaches height `h` (eq. 28), and its
// derivatives by d, a and h. With refraction, over the effective earth (eq. 29), where the ray
// is straight.
double sinElevationForHeight(const RadarSite& site, double d, double a, double h,
                             Vec3* ds = nullptr) {
  const HeightDatum& dt = site.datum;
  if (dt.flat()) {
    const double dh = h - site.position[kUp];
    const double s = dh / d;
    if (ds) *ds << -s / d, 0.0, 1.0 / d;
    return s;
  }
  double dR = 0.0;
  double R = dt.radiusAt(a, ds ? &dR : nullptr);
  if (refracted(site)) {
    R *= site.refraction_k;
    dR *= site.refraction_k;
  }
  const double hs = dt.site_height_m, q = R + hs;
  // ((h + R)^2 - (R + hs)^2 - d^2) / (2 d (R + hs)), arranged to keep its digits.
  const double s = ((h - hs) * (h + hs + 2.0 * R) - d * d) / (2.0 * d * q);
  if (ds) *ds << -1.0 / q - s / d, ((h - hs) / d - s) / q * dR, (h + R) / (d * q);
  return s;
}

// The same for a report's third component (a height, or a 2-D radar's pressure altitude).
double sinElevationForThird(const RadarSite& site, double d, double a, double third,
                            Vec3* ds = nullptr) {
  if (!site.flight_level) return sinElevationForHeight(site, d, a, third, ds);
  double dh = 1.0;
  const double h = reportHeight(site, third, AtmosphereVec::Zero(), &dh);
  const double s = sinElevationForHeight(site, d, a, h, ds);
  if (ds) (*ds)[kHeight] *= dh;
  return s;
}

// Eq. 29: the point at horizontal distance `rho` and height `z` (in the azimuth plane, from
// the site) over a sphere of radius a R, moved to the same height over a sphere of radius b R
// and the same arc length from the site's foot; both spheres touch the datum's surface below
// the site. J: d(rho', z')/d(rho, z, R).
Eigen::Vector2d moveBetweenSpheres(double rho, double z, double R, double a, double b, double hs,
                                   Eigen::Matrix<double, 2, 3>* J) {
  const double Rf = a * R, Rt = b * R, c = a / b;
  const double A = z + Rf + hs;
  const double D2 = rho * rho + A * A, D = std::sqrt(D2);
  const double h = D - Rf;
  const double tf = std::atan2(rho, A), tt = c * tf;
  const double st = std::sin(tt), ct = std::cos(tt), L = Rt + h;
  if (J) {
    // Columns rho, z, R: d(D), d(h), d(theta_t), d(Rt).
    const Eigen::RowVector3d dD(rho / D, A / D, a * A / D);
    const Eigen::RowVector3d dh = dD - Eigen::RowVector3d(0.0, 0.0, a);
    const Eigen::RowVector3d dt = c * Eigen::RowVector3d(A / D2, -rho / D2, -a * rho / D2);
    const Eigen::RowVector3d dRt(0.0, 0.0, b);
    J->row(0) = (dRt + dh) * st + L * ct * dt;
    J->row(1) = (dRt + dh) * ct - L * st * dt - dRt;
  }
  return {L * st, L * ct - Rt - hs};
}

// A site-relative vector moved from one sphere to the other (eq. 29) in its azimuth plane, and
// d(out)/d(in): the effective earth's straight ray to the true earth (to_true), or back.
Vec3 refract(const RadarSite& site, const Vec3& v, bool to_true, Mat3* J_out_in) {
  const double x = v[kEast], y = v[kNorth];
  const double rho2 = x * x + y * y, rho = std::sqrt(rho2);
  const double az = std::atan2(x, y);
  double dR = 0.0;
  const double R = site.datum.radiusAt(az, &dR);
  const double k = site.refraction_k;
  Eigen::Matrix<double, 2, 3> J;
  const Eigen::Vector2d out =
      moveBetweenSpheres(rho, v[kUp], R, to_true ? k : 1.0, to_true ? 1.0 : k,
                         site.datum.site_height_m, J_out_in ? &J : nullptr);
  const double sa = rho > 0.0 ? x / rho : 0.0, ca = rho > 0.0 ? y / rho : 1.0;
  if (J_out_in) {
    // d(rho, azimuth, z)/d(v); at the zenith the azimuth is undefined and its row zero.
    Mat3 J_raz_v;
    J_raz_v.row(0) << sa, ca, 0.0;
    if (rho > 0.0)
      J_raz_v.row(1) << y / rho2, -x / rho2, 0.0;
    else
      J_raz_v.row(1).setZero();
    J_raz_v.row(2) << 0.0, 0.0, 1.0;
    // d(rho', z')/d(rho, azimuth, z): the radius turns with the azimuth.
    Eigen::Matrix<double, 2, 3> J_out_raz;
    J_out_raz << J(0, 0), J(0, 2) * dR, J(0, 1), J(1, 0), J(1, 2) * dR, J(1, 1);
    // out vector = (rho' sin az, rho' cos az, z').
    Mat3 J_vec_raz;
    J_vec_raz.row(0) << sa * J_out_raz(0, 0), sa * J_out_raz(0, 1) + out[0] * ca,
        sa * J_out_raz(0, 2);
    J_vec_raz.row(1) << ca * J_out_raz(0, 0), ca * J_out_raz(0, 1) - out[0] * sa,
        ca * J_out_raz(0, 2);
    J_vec_raz.row(2) = J_out_raz.row(1);
    *J_out_in = J_vec_raz * J_raz_v;
  }
  return Vec3(out[0] * sa, out[0] * ca, out[1]);
}

// The straight-ray vector of a report (over the effective earth with refraction), optionally
// with the unbiased conversion's factors (eq. 2b).
Vec3 rayFromPolar(const RadarSite& site, const Vec3& polar, Mat3* J_ray_polar, bool unbiased) {
  if (site.measures == Measures::kRangeAzimuthElevation)
    return unbiased ? unbiasedEnuFromPolar(polar, site.sigma, J_ray_polar)
                    : enuFromPolar(polar, J_ray_polar);
  Vec3 ds;
  const double s = sinElevationForThird(site, polar[kRange], polar[kAzimuth], polar[kHeight], &ds);
  const double el = std::asin(s);
  Vec3 r = enuFromPolar(Vec3(polar[kRange], polar[kAzimuth], el), J_ray_polar);
  if (J_ray_polar) {
    // d(range, azimuth, elevation)/d(range, azimuth, height): identity but for the elevation.
    Mat3 J_rae_rah = Mat3::Identity();
    J_rae_rah.row(kElevation) = ds.transpose() / std::sqrt(1.0 - s * s);
    *J_ray_polar = *J_ray_polar * J_rae_rah;
  }
  if (unbiased) {
    // A measured height needs no correction; the azimuth's does, on the horizontal (eq. 2b).
    const Vec3 only_azimuth(1.0, site.sigma[kAzimuth], 0.0);
    const double inv_la = unbiasedEnuFromPolar(Vec3(1.0, 0.0, 0.0), only_azimuth)[kNorth];
    r[kEast] *= inv_la;
    r[kNorth] *= inv_la;
  }
  return r;
}

}  // namespace

const char* toString(Measures m) {
  switch (m) {
    case Measures::kRangeAzimuthHeight:
      return "height";
    case Measures::kAtmosphere:
      return "atmosphere";
    default:
      return "elevation";
  }
}

RadarIndex atmosphereIndex(const std::vector<RadarSite>& sites) {
  if (!sites.empty() && sites.back().measures == Measures::kAtmosphere)
    return static_cast<RadarIndex>(sites.size() - 1);
  return -1;
}

void refuseAtmosphereBlock(const std::vector<RadarSite>& sites, const char* estimator) {
  if (atmosphereIndex(sites) < 0) return;
  throw InputError(std::string("radars[") + std::to_string(sites.size() - 1) + "]",
                   std::string("the ") + estimator +
                       " cannot estimate the atmosphere of radars that report flight levels: "
                       "give it (atmosphere: {qnh_hpa, temperature_offset_k} in the sites file) "
                       "or use the pseudo-measurement network estimator");
}

double reportHeight(const RadarSite& site, double third, const AtmosphereVec& atm,
                    double* J_height_third, AtmosphereRow* J_height_atm) {
  if (!site.flight_level) {
    if (J_height_third) *J_height_third = 1.0;
    if (J_height_atm) J_height_atm->setZero();
    return third;
  }
  return heightOfPressureAltitude(site.atmosphere.shifted(atm), third, J_height_third,
                                  J_height_atm);
}

double HeightDatum::radiusAt(double azimuth_rad, double* d_radius_d_azimuth) const {
  const double c = std::cos(azimuth_rad), s = std::sin(azimuth_rad);
  const double k = c * c / meridian_radius_m + s * s / normal_radius_m;  // curvature
  const double R = 1.0 / k;
  if (d_radius_d_azimuth)
    *d_radius_d_azimuth = -R * R * 2.0 * s * c * (1.0 / normal_radius_m - 1.0 / meridian_radius_m);
  return R;
}

double heightOfLocal(const RadarSite& site, const Vec3& r,
                     Eigen::Matrix<double, 1, 3>* J_height_local) {
  const HeightDatum& dt = site.datum;
  if (dt.flat()) {
    if (J_height_local) *J_height_local << 0.0, 0.0, 1.0;
    return site.position[kUp] + r[kUp];
  }
  // Eq. 27: the distance from the normal section's centre, (R + hs) below the site, less R.
  const double rho2 = r[kEast] * r[kEast] + r[kNorth] * r[kNorth];
  const double a = std::atan2(r[kEast], r[kNorth]);
  double dR = 0.0;
  const double R = dt.radiusAt(a, &dR);
  const double zq = r[kUp] + R + dt.site_height_m;
  const double D = std::sqrt(rho2 + zq * zq);
  if (J_height_local) {
    *J_height_local << r[kEast] / D, r[kNorth] / D, zq / D;
    if (rho2 > 0.0) {  // the radius turns with the azimuth
      const double dh_dR = zq / D - 1.0;
      *J_height_local += dh_dR * dR * Eigen::RowVector3d(r[kNorth] / rho2, -r[kEast] / rho2, 0.0);
    }
  }
  return D - R;
}

Vec3 localFromPolar(const RadarSite& site, const Vec3& polar, Mat3* J_local_polar) {
  const Vec3 ray = rayFromPolar(site, polar, J_local_polar, false);
  if (!refracted(site)) return ray;
  Mat3 J;
  const Vec3 r = refract(site, ray, true, J_local_polar ? &J : nullptr);
  if (J_local_polar) *J_local_polar = J * *J_local_polar;
  return r;
}

Vec3 polarFromLocal(const RadarSite& site, const Vec3& r, Mat3* J_polar_local) {
  Vec3 polar;
  if (refracted(site)) {
    Mat3 J;
    polar = polarFromEnu(refract(site, r, false, J_polar_local ? &J : nullptr), J_polar_local);
    if (J_polar_local) *J_polar_local = *J_polar_local * J;
  } else {
    polar = polarFromEnu(r, J_polar_local);
  }
  if (site.measures == Measures::kRangeAzimuthHeight) {
    Eigen::Matrix<double, 1, 3> J_h;
    polar[kHeight] = heightOfLocal(site, r, J_polar_local ? &J_h : nullptr);
    if (site.flight_level) {  // the pressure altitude of that height (eq. 41)
      polar[kHeight] = pressureAltitudeOfHeight(site.atmosphere, polar[kHeight]);
      double dh = 1.0;
      (void)reportHeight(site, polar[kHeight], AtmosphereVec::Zero(), &dh);
      J_h /= dh;
    }
    if (J_polar_local) J_polar_local->row(kHeight) = J_h;
  }
  return polar;
}

bool plausiblePolar(const RadarSite& site, const Vec3& polar) {
  // Non-finite values and ranges <= 0 are checkReport's (ReportFault::kInvalid), an elevation
  // past the zenith its geometry fault: noise takes a report of a target overhead there.
  if (polar[kRange] > site.max_range_m) return false;
  if (std::abs(polar[kAzimuth]) > 4.0 * kPi) return false;
  if (site.flight_level)  // where eq. 41 holds
    return polar[kHeight] >= kMinPressureAltitudeM && polar[kHeight] <= kMaxPressureAltitudeM;
  return site.measures == Measures::kRangeAzimuthElevation ||
         !(std::abs(polar[kHeight]) > kMaxHeightM);
}

ReportFault checkPolar(RadarIndex radar, const Vec3& polar, const std::vector<RadarSite>& sites) {
  if (radar < 0 || static_cast<std::size_t>(radar) >= sites.size())
    return ReportFault::kUnknownRadar;
  if (!polar.allFinite() || !(polar[kRange] > 0.0)) return ReportFault::kInvalid;
  const RadarSite& site = sites[static_cast<std::size_t>(radar)];
  if (site.measures == Measures::kAtmosphere) return ReportFault::kUnknownRadar;
  const Vec3& sigma = site.sigma;
  if (polar[kRange] < kMinRangeSigmas * sigma[kRange]) return ReportFault::kGeometry;
  // eq. 3b: the conversion is linear in range and its angle terms scale with D cos(el); below
  // these the noise, not the model, decides where the report lands.
  if (site.measures == Measures::kRangeAzimuthElevation) {
    if (std::cos(polar[kElevation]) < kMinCosElevationSigmas * sigma[kElevation])
      return ReportFault::kGeometry;
    return ReportFault::kNone;
  }
  const double s = sinElevationForThird(site, polar[kRange], polar[kAzimuth], polar[kHeight]);
  if (!(std::abs(s) < 1.0)) return ReportFault::kGeometry;
  // The implied elevation's sigma is sigma_h / (D cos(el)) (eq. 28). A flight level's height
  // is also as uncertain as the day's weather makes it (eq. 41b).
  const double c2 = 1.0 - s * s;
  double sigma_h = sigma[kHeight];
  if (site.flight_level)
    sigma_h =
        std::hypot(sigma_h, kWeatherHeightFraction * std::abs(polar[kHeight]) + kWeatherHeightM);
  if (polar[kRange] * c2 < kMinCosElevationSigmas * sigma_h) return ReportFault::kGeometry;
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
  const Vec3 r = localFromPolar(site, polar, J_common_polar);
  if (J_common_polar) *J_common_polar = site.axes * *J_common_polar;
  return commonFromLocal(site, r);
}

Vec3 unbiasedCommonFromPolar(const RadarSite& site, const Vec3& polar, Mat3* J_common_polar) {
  Vec3 r = rayFromPolar(site, polar, J_common_polar, true);
  if (refracted(site)) {
    Mat3 J;
    r = refract(site, r, true, J_common_polar ? &J : nullptr);
    if (J_common_polar) *J_common_polar = J * *J_common_polar;
  }
  if (J_common_polar) *J_common_polar = site.axes * *J_common_polar;
  return commonFromLocal(site, r);
}

Vec3 polarFromCommon(const RadarSite& site, const Vec3& p, Mat3* J_polar_common) {
  const Vec3 polar = polarFromLocal(site, localFromCommon(site, p), J_polar_common);
  if (J_polar_common) *J_polar_common = *J_polar_common * site.axes.transpose();
  return polar;
}

Mat3 jacobianCommonPolarAt(const RadarSite& site, const Vec3& p) {
  const Vec3 r = localFromCommon(site, p);
  if (refracted(site)) {  // through the report the point gives
    Mat3 J;
    (void)localFromPolar(site, polarFromLocal(site, r), &J);
    return site.axes * J;
  }
  Mat3 J = jacobianEnuPolarAt(r);
  if (site.measures == Measures::kRangeAzimuthHeight) {
    // Chain the elevation that range and height imply (eq. 28), at the point's own polar.
    const double d = r.norm();
    Vec3 ds;
    const double h = heightOfLocal(site, r);
    const double s = sinElevationForHeight(site, d, std::atan2(r[kEast], r[kNorth]), h, &ds);
    if (site.flight_level) {  // d(height)/d(pressure altitude) at the point's own (eq. 41)
      double dh = 1.0;
      (void)reportHeight(site, pressureAltitudeOfHeight(site.atmosphere, h), AtmosphereVec::Zero(),
                         &dh);
      ds[kHeight] *= dh;
    }
    Mat3 J_rae_rah = Mat3::Identity();
    J_rae_rah.row(kElevation) = ds.transpose() / std::sqrt(1.0 - s * s);
    J = J * J_rae_rah;
  }
  return site.axes * J;
}

namespace {

// The atmosphere block's rules, and a 2-D radar's atmosphere; true for the block itself (no
// radar rules then).
bool validateAtmosphere(const std::string& field, const RadarSite& s, bool last) {
  if (s.measures == Measures::kAtmosphere) {
    if (!last)
      throw InputError(field + ".measures", "the atmosphere block must come after every radar");
    if (!(s.sigma.allFinite() && s.sigma.minCoeff() > 0.0))
      throw InputError(field + ".sigma", "the atmosphere's scales must be positive and finite");
    return true;
  }
  if (s.flight_level) {
    if (s.measures != Measures::kRangeAzimuthHeight)
      throw InputError(field + ".measures",
                       "a radar that reports flight levels has its heights from them "
                       "(kRangeAzimuthHeight)");
    s.atmosphere.validate((field + ".atmosphere").c_str());
  }
  return false;
}

}  // namespace

void validateSites(const std::vector<RadarSite>& sites) {
  if (sites.empty()) throw InputError("radars", "the radar list is empty");
  if (sites.size() > static_cast<std::size_t>(kMaxRadars))
    throw InputError("radars", "has " + std::to_string(sites.size()) + " radars, more than the " +
                                   std::to_string(kMaxRadars) + " a network may have");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const std::string field = "radars[" + std::to_string(i) + "]";
    const RadarSite& s = sites[i];
    if (s.id.empty()) throw InputError(field + ".id", "must not be empty");
    if (!ids.insert(s.id).second) throw InputError(field + ".id", "duplicate id '" + s.id + "'");
    if (validateAtmosphere(field, s, i + 1 == sites.size())) continue;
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
        throw InputError(field + ".sigma." + std::string(biasComponentName(s, k)), os.str());
      }
      // No radar measures that well or that badly: a sigma outside these is a unit mistake,
      // and would make every report worthless or every estimate overconfident.
      const bool metres =
          k == kRange || (k == kElevation && s.measures == Measures::kRangeAzimuthHeight);
      const double lo = metres ? kMinSigmaM : kMinSigmaRad, hi = metres ? kMaxSigmaM : kMaxSigmaRad;
      if (s.sigma[k] < lo || s.sigma[k] > hi) {
        std::ostringstream os;
        os << "must be in [" << lo << ", " << hi << "] " << (metres ? "m" : "rad") << ", got "
           << s.sigma[k];
        throw InputError(field + ".sigma." + std::string(biasComponentName(s, k)), os.str());
      }
    }
    if (!(s.max_range_m > 0.0 && s.max_range_m <= kMaxRangeM)) {
      std::ostringstream os;
      os << "must be in (0, " << kMaxRangeM << "] m, got " << s.max_range_m;
      throw InputError(field + ".max_range_m", os.str());
    }
    if (!(std::isfinite(s.refraction_k) && s.refraction_k > 0.0 && s.refraction_k <= 100.0)) {
      std::ostringstream os;
      os << "must be in (0, 100] (4/3 in a standard atmosphere; 1: straight rays), got "
         << s.refraction_k;
      throw InputError(field + ".refraction_k", os.str());
    }
    if (s.refraction_k != 1.0 && s.datum.flat())
      throw InputError(field + ".refraction_k",
                       "needs a curved earth (a radar given by position_wgs84); a flat frame has "
                       "no earth to bend rays around");
    if (s.measures == Measures::kRangeAzimuthHeight || !s.datum.flat()) {
      const HeightDatum& d = s.datum;
      if (d.flat()) {
        if (d.normal_radius_m != d.meridian_radius_m)
          throw InputError(field + ".datum", "radii must be both finite or both infinite (flat)");
        // Heights are common-frame z: the radar's up must be the frame's.
        if (!(s.axes(kUp, kUp) > 1.0 - 1e-9))
          throw InputError(field + ".axes",
                           "a radar that measures height in a flat frame must have the frame's "
                           "up as its own");
      } else {
        if (!(std::isfinite(d.meridian_radius_m) && d.meridian_radius_m > 0.0 &&
              std::isfinite(d.normal_radius_m) && d.normal_radius_m > 0.0)) {
          std::ostringstream os;
          os << "radii must be positive and finite (or both infinite: flat), got "
             << d.meridian_radius_m << " and " << d.normal_radius_m;
          throw InputError(field + ".datum", os.str());
        }
        if (!std::isfinite(d.site_height_m))
          throw InputError(field + ".datum.site_height_m", "must be finite");
      }
    }
  }
}

}  // namespace radreg
