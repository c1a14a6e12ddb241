// Plain data the engine consumes: radar sites and scans of polar reports.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "radreg/engine/atmosphere.hpp"
#include "radreg/engine/types.hpp"

namespace radreg {

/// What a radar's third measured component is (docs/model.md sec. 17).
enum class Measures : std::uint8_t {
  kRangeAzimuthElevation,  ///< A 3-D radar's own elevation angle.
  kRangeAzimuthHeight,     ///< The target's height above the frame's zero (datum).
  /// Not a radar: the network's atmosphere, estimated as a nuisance block beside the radars'
  /// biases when radars report flight levels and no atmosphere is given (docs/model.md sec.
  /// 22). Its components are a QNH offset (hPa) and a temperature deviation (K), in the
  /// slots kQnhSlot and kTemperatureSlot; it has no reports. At most one, after every radar.
  kAtmosphere,
};
const char* toString(Measures m);

/// The surface that reported heights are measured from, as seen from one radar (docs/model.md
/// eq. 27). Flat (default, infinite radii): the plane z = 0 of the common frame, and the site's
/// height is its position's z. Curved: the ellipsoid, approximated near the site by its normal
/// sections, whose radius in azimuth a is 1 / (cos^2 a / M + sin^2 a / N) (Euler).
struct HeightDatum {
  double site_height_m = 0.0;  ///< The site's height above the surface (curved only).
  double meridian_radius_m = std::numeric_limits<double>::infinity();  ///< M at the site.
  double normal_radius_m = std::numeric_limits<double>::infinity();    ///< N at the site.

  bool flat() const { return meridian_radius_m == std::numeric_limits<double>::infinity(); }
  /// The normal section's radius in azimuth `azimuth_rad`, and its derivative.
  double radiusAt(double azimuth_rad, double* d_radius_d_azimuth = nullptr) const;
};

/// A radar of the network: where it is and how noisy it is.
/// The farthest range any radar a registration network holds reports (m): 5,000 km, beyond
/// the horizon of any surveillance radar at any altitude an aircraft flies.
inline constexpr double kMaxRangeM = 5.0e6;
/// The most radars a network may have. Its dense information and covariance are (5 M)^2
/// doubles each, 52 MB at 512 radars, and each solve's eigendecomposition is O((5 M)^3).
inline constexpr int kMaxRadars = 512;
/// The largest height a height-reporting radar may give (m): 100 km.
inline constexpr double kMaxHeightM = 1.0e5;

/// The plausible noise sigmas of a radar (validateSites): 1 um to 10 km in range or height,
/// 1e-10 rad to 0.2 rad (11 deg) in angle. The low ends leave room for near noise-free
/// studies; what they refuse is a sigma whose information overflows (1e-300) or is nil (1e300).
inline constexpr double kMinSigmaM = 1e-6, kMaxSigmaM = 1e4;
inline constexpr double kMinSigmaRad = 1e-10, kMaxSigmaRad = 0.2;

struct RadarSite {
  std::string id;
  Vec3 position = Vec3::Zero();  ///< ENU, m, in the common frame.
  /// Noise std of the measured components: range m, azimuth rad, and elevation rad or, for a
  /// radar that measures height, height m.
  Vec3 sigma = Vec3::Ones();
  /// The radar's own east, north and up axes (the tangent plane at its site, in which it
  /// measures azimuth and elevation) as columns in the common frame: a rotation. Identity
  /// (default) when the network is one flat frame (docs/model.md sec. 15).
  Mat3 axes = Mat3::Identity();
  Measures measures = Measures::kRangeAzimuthElevation;
  /// Where heights are measured from (with Measures::kRangeAzimuthHeight only).
  HeightDatum datum = {};
  /// Refraction as an effective earth radius: the radar's rays are straight over a sphere of
  /// `refraction_k` times the datum's radius (4/3 in a standard atmosphere; docs/model.md
  /// eq. 29). 1 (default): straight rays. Needs a curved datum.
  double refraction_k = 1.0;
  /// The radar's instrumented range (m): it reports nothing beyond, so a report there is not a
  /// measurement (a corrupt value, another unit). Default kMaxRangeM.
  double max_range_m = kMaxRangeM;
  /// A 2-D radar (Measures::kRangeAzimuthHeight only): its third component is not its own
  /// measurement but the aircraft's pressure altitude (m, flight level x kFlightLevelM), and
  /// the height is the one `atmosphere` gives it (eq. 41). sigma's third is the pressure
  /// altitude's (flight-level quantisation and altimetry).
  bool flight_level = false;
  /// The atmosphere a flight level is read in: the known one, or the ISA about which an
  /// atmosphere block (Measures::kAtmosphere) is estimated.
  Atmosphere atmosphere = {};
};

/// Where an atmosphere block keeps its components among a BiasVec's slots: the QNH offset (hPa)
/// in the range's, the temperature deviation (K) in the elevation's, slots never wrapped as
/// angles. The others are unused (never estimated).
inline constexpr int kQnhSlot = kRange;
inline constexpr int kTemperatureSlot = kElevation;
inline AtmosphereVec atmosphereOf(const BiasVec& b) {
  return AtmosphereVec(b[kQnhSlot], b[kTemperatureSlot]);
}

/// The index of the network's atmosphere block (Measures::kAtmosphere), or -1.
RadarIndex atmosphereIndex(const std::vector<RadarSite>& sites);
/// Throws InputError when `sites` hold an atmosphere block: `estimator` does not estimate one
/// (only the network estimator with exact or graph fusion does, docs/model.md sec. 22).
void refuseAtmosphereBlock(const std::vector<RadarSite>& sites, const char* estimator);
/// The geometric height of a report's third component: the height itself, or for a 2-D radar
/// (RadarSite::flight_level) the height of its pressure altitude, in `site.atmosphere`
/// shifted by `atm` (eq. 41); with d(height)/d(third) and d(height)/d(atm).
double reportHeight(const RadarSite& site, double third, const AtmosphereVec& atm,
                    double* J_height_third = nullptr, AtmosphereRow* J_height_atm = nullptr);

/// The vector from `site` to the common-frame point `p`, in the radar's own ENU axes.
inline Vec3 localFromCommon(const RadarSite& site, const Vec3& p) {
  return site.axes.transpose() * (p - site.position);
}
/// The common-frame point of the radar's own ENU vector `r`, and d(point)/d(r) = axes.
inline Vec3 commonFromLocal(const RadarSite& site, const Vec3& r) {
  return site.position + site.axes * r;
}
/// A radar's report is its "polar" vector: (range, azimuth, elevation), or (range, azimuth,
/// height) for a radar that measures height. The functions below convert it and take its
/// Jacobians for either kind (docs/model.md eqs. 25, 27-28).

/// The site-relative vector, in the radar's own axes, of its report `polar`, and
/// d(vector)/d(polar). For a height, the elevation is the one at which the report's range
/// reaches that height (eq. 28); `polar` must be usable (checkPolar).
Vec3 localFromPolar(const RadarSite& site, const Vec3& polar, Mat3* J_local_polar = nullptr);
/// The report of `site` for the site-relative vector `r` (its own axes), and d(polar)/d(r).
Vec3 polarFromLocal(const RadarSite& site, const Vec3& r, Mat3* J_polar_local = nullptr);
/// The height above `site`'s datum of the site-relative vector `r` (eq. 27), and d(h)/d(r).
double heightOfLocal(const RadarSite& site, const Vec3& r,
                     Eigen::Matrix<double, 1, 3>* J_height_local = nullptr);

/// A polar report of `site` in the common frame (eq. 1 in the site's axes, sec. 15), and
/// d(point)/d(polar).
Vec3 commonFromPolar(const RadarSite& site, const Vec3& polar, Mat3* J_common_polar = nullptr);
/// ... with the unbiased conversion (eq. 2b).
Vec3 unbiasedCommonFromPolar(const RadarSite& site, const Vec3& polar,
                             Mat3* J_common_polar = nullptr);
/// Where `site` sees the common-frame point `p` (range, azimuth from its north, elevation from
/// its horizontal), and d(polar)/d(p).
Vec3 polarFromCommon(const RadarSite& site, const Vec3& p, Mat3* J_polar_common = nullptr);
/// d(point)/d(polar) at the polar point where `site` sees `p`, without trigonometry (eq. 2).
Mat3 jacobianCommonPolarAt(const RadarSite& site, const Vec3& p);

/// One polar report of one radar. `target` is the network-wide association label: reports of
/// one scan with the same label are the same aircraft (given by association, or by the
/// simulator's truth labels when association is not under test).
struct Report {
  RadarIndex radar = 0;
  std::uint64_t target = 0;
  /// range m, azimuth rad (North, clockwise), elevation rad (or height m:
  /// Measures::kRangeAzimuthHeight).
  Vec3 polar = Vec3::Zero();
  /// Noise beyond the sensor's own, isotropic in ENU (m): for a report moved to another time
  /// of validity, the prediction's uncertainty. 0 for a raw report.
  double extra_sigma_m = 0.0;
};

/// A cooperative target's own position report (ADS-B-like) at the scan time, labelled like
/// the radar reports of the same aircraft.
struct ReferenceReport {
  std::uint64_t target = 0;
  Vec3 position = Vec3::Zero();  ///< ENU, m.
  double sigma_m = 1.0;          ///< Per-axis std, m.
};

/// The reports that share one time of validity.
struct Scan {
  double time_s = 0.0;
  std::vector<Report> reports;
  std::vector<ReferenceReport> references;
};

/// Why a report cannot be used. The one definition of a usable report, shared by every intake
/// (pairwise, network, dynamic and ASKF estimators, the association front end).
enum class ReportFault {
  kNone,
  kUnknownRadar,  ///< Radar index outside the network.
  kInvalid,       ///< A non-finite value, range <= 0, or a negative extra sigma.
  /// The linearised model (docs/model.md sec. 1b) does not hold: the report is within
  /// kMinRangeSigmas range sigmas of the radar's site, or so near the radar's zenith or nadir
  /// that its azimuth is set by the noise (cos(elevation) < kMinCosElevationSigmas elevation
  /// sigmas; an elevation beyond +-90 deg fails this too). For a radar that measures height,
  /// the elevation is the one its range and height imply, with sigma height sigma /
  /// (range cos(elevation)); a height that its range cannot reach fails as well.
  kGeometry,
};

/// Thresholds of ReportFault::kGeometry, in units of the radar's own noise (docs/model.md,
/// eq. 3b): at 20 sigma the second-order term of the conversion is 5 % of the first.
inline constexpr double kMinRangeSigmas = 20.0;
inline constexpr double kMinCosElevationSigmas = 20.0;
/// How far the weather can move a flight level's height (eq. 41b): 6 % of the pressure
/// altitude and 150 m, about what +-15 K and +-17 hPa do. A 2-D radar's report is in the
/// geometry only where this much height moves its implied elevation by at most
/// 1 / kMinCosElevationSigmas of cos(elevation), as a sigma does for a height.
inline constexpr double kWeatherHeightFraction = 0.06;
inline constexpr double kWeatherHeightM = 150.0;

/// Whether `polar` is a value `site` can have measured (docs/model.md sec. 21): a range up to
/// max_range_m, an azimuth within +-720 deg, a height within +-kMaxHeightM. A report that is
/// not is no measurement, and is counted apart. (Non-finite values and ranges <= 0 are
/// checkReport's kInvalid.)
bool plausiblePolar(const RadarSite& site, const Vec3& polar);

/// The fault of a polar report of radar `radar` (kNone: usable).
ReportFault checkPolar(RadarIndex radar, const Vec3& polar, const std::vector<RadarSite>& sites);
/// The same for a report, with its extra sigma.
ReportFault checkReport(const Report& report, const std::vector<RadarSite>& sites);

/// Checks a radar list: non-empty, unique non-empty ids, finite positions, positive finite
/// sigmas, rotations for axes; for a radar that measures height, a datum with positive radii
/// (or flat, with the radar's up the common frame's) and a finite site height; a refraction_k
/// in (0, 100], other than 1 only with a curved datum. Throws InputError
/// naming the field ("radars[1].sigma.range") and the value.
void validateSites(const std::vector<RadarSite>& sites);

}  // namespace radreg
