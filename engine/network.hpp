// Plain data the engine consumes: radar sites and scans of polar reports.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "radreg/engine/types.hpp"

namespace radreg {

/// A radar of the network: where it is and how noisy it is.
struct RadarSite {
  std::string id;
  Vec3 position = Vec3::Zero();  ///< ENU, m, in the common frame.
  Vec3 sigma = Vec3::Ones();     ///< Noise std: range m, azimuth rad, elevation rad.
  /// The radar's own east, north and up axes (the tangent plane at its site, in which it
  /// measures azimuth and elevation) as columns in the common frame: a rotation. Identity
  /// (default) when the network is one flat frame (docs/model.md sec. 15).
  Mat3 axes = Mat3::Identity();
};

/// The vector from `site` to the common-frame point `p`, in the radar's own ENU axes.
inline Vec3 localFromCommon(const RadarSite& site, const Vec3& p) {
  return site.axes.transpose() * (p - site.position);
}
/// The common-frame point of the radar's own ENU vector `r`, and d(point)/d(r) = axes.
inline Vec3 commonFromLocal(const RadarSite& site, const Vec3& r) {
  return site.position + site.axes * r;
}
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
  Vec3 polar = Vec3::Zero();  ///< range m, azimuth rad (North, clockwise), elevation rad.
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
  /// sigmas; an elevation beyond +-90 deg fails this too).
  kGeometry,
};

/// Thresholds of ReportFault::kGeometry, in units of the radar's own noise (docs/model.md,
/// eq. 3b): at 20 sigma the second-order term of the conversion is 5 % of the first.
inline constexpr double kMinRangeSigmas = 20.0;
inline constexpr double kMinCosElevationSigmas = 20.0;

/// The fault of a polar report of radar `radar` (kNone: usable).
ReportFault checkPolar(RadarIndex radar, const Vec3& polar, const std::vector<RadarSite>& sites);
/// The same for a report, with its extra sigma.
ReportFault checkReport(const Report& report, const std::vector<RadarSite>& sites);

/// Checks a radar list: non-empty, unique non-empty ids, finite positions, positive finite
/// sigmas. Throws InputError naming the field ("radars[1].sigma.range") and the value.
void validateSites(const std::vector<RadarSite>& sites);

}  // namespace radreg
