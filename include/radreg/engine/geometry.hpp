// Polar <-> ENU conversions of a radar report and their Jacobians (docs/model.md, eqs. 1-2).
#pragma once

#include "radreg/engine/types.hpp"

namespace radreg {

/// Wraps an angle to (-pi, pi]; azimuth residuals must be wrapped (docs/model.md, sec. 1).
double wrapAngle(double angle_rad);

/// Polar coordinates (range m, azimuth rad from North clockwise, elevation rad) of the
/// radar-relative ENU vector `r` (eq. 1). If `J_polar_enu` is given it receives d(polar)/d(r);
/// at the zenith (hypot(x, y) = 0) the azimuth row is set to zero, since azimuth is undefined.
Vec3 polarFromEnu(const Vec3& r, Mat3* J_polar_enu = nullptr);

/// Radar-relative ENU vector of a polar report (eq. 2); `J_enu_polar` receives d(r)/d(polar).
Vec3 enuFromPolar(const Vec3& polar, Mat3* J_enu_polar = nullptr);

/// The radar-relative ENU vector of a noisy report, corrected for the bias of the nonlinear
/// conversion: with angle noise, E[cos w] = exp(-s^2 / 2) < 1 pulls the converted point
/// towards the radar by ~D (sA^2 + sB^2) / 2 (2.7 m at 100 km for 0.3 deg), which looks like
/// a range bias once the bias estimate is that precise. Dividing by those factors gives the
/// unbiased converted measurement (docs/model.md, eq. 2b). `J_enu_polar` is that of eq. 2.
Vec3 unbiasedEnuFromPolar(const Vec3& polar, const Vec3& sigma, Mat3* J_enu_polar = nullptr);

/// d(r)/d(polar) evaluated at the polar point of the ENU vector `r`, computed from `r` alone
/// (no trigonometry): the same matrix as enuFromPolar's Jacobian at polarFromEnu(r) (eq. 2).
Mat3 jacobianEnuPolarAt(const Vec3& r);

/// Covariance in ENU of a report with polar standard deviations `sigma`, linearised with
/// `J_enu_polar`: R = J diag(sigma^2) J' (eq. 3).
Mat3 convertedCovariance(const Mat3& J_enu_polar, const Vec3& sigma);

}  // namespace radreg
