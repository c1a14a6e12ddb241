#include "radreg/engine/geometry.hpp"

#include <cmath>

namespace radreg {

double wrapAngle(double angle_rad) {
  // Fast path for the usual case of an angle within one turn of the interval.
  double a = angle_rad;
  if (a > kPi) {
    a -= 2.0 * kPi;
  } else if (a <= -kPi) {
    a += 2.0 * kPi;
  }
  if (a > kPi || a <= -kPi) a = std::remainder(angle_rad, 2.0 * kPi);  // in [-pi, pi]
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

Vec3 polarFromEnu(const Vec3& r, Mat3* J_polar_enu) {
  const double x = r[kEast], y = r[kNorth], z = r[kUp];
  const double rho2 = x * x + y * y;
  const double rho = std::sqrt(rho2);
  const double d2 = rho2 + z * z;
  const double d = std::sqrt(d2);
  Vec3 polar(d, std::atan2(x, y), std::atan2(z, rho));
  if (J_polar_enu) {
    Mat3& J = *J_polar_enu;
    J.row(kRange) = r.transpose() / d;
    if (rho > 0.0) {
      J.row(kAzimuth) << y / rho2, -x / rho2, 0.0;
      J.row(kElevation) << -x * z / (rho * d2), -y * z / (rho * d2), rho / d2;
    } else {
      J.row(kAzimuth).setZero();
      J.row(kElevation) << 0.0, 0.0, 1.0 / d;  // limit along any horizontal direction is 0
    }
  }
  return polar;
}

Vec3 enuFromPolar(const Vec3& polar, Mat3* J_enu_polar) {
  const double d = polar[kRange];
  const double sa = std::sin(polar[kAzimuth]), ca = std::cos(polar[kAzimuth]);
  const double sb = std::sin(polar[kElevation]), cb = std::cos(polar[kElevation]);
  if (J_enu_polar) {
    *J_enu_polar << cb * sa, d * cb * ca, -d * sb * sa,  //
        cb * ca, -d * cb * sa, -d * sb * ca,             //
        sb, 0.0, d * cb;
  }
  return Vec3(d * cb * sa, d * cb * ca, d * sb);
}

Vec3 unbiasedEnuFromPolar(const Vec3& polar, const Vec3& sigma, Mat3* J_enu_polar) {
  const Vec3 r = enuFromPolar(polar, J_enu_polar);
  // Eq. 2b: lambda = E[cos w] = exp(-s^2 / 2) for w ~ N(0, s^2). For radar noise
  // (x = s^2 / 2 < 2e-3) five terms of the series are exact to rounding and much cheaper
  // than exp in this inner loop.
  auto exp_small = [](double x) {
    return x < 2e-3 ? 1.0 + x * (1.0 + x * (0.5 + x * (1.0 / 6.0 + x / 24.0))) : std::exp(x);
  };
  const double inv_la = exp_small(0.5 * sigma[kAzimuth] * sigma[kAzimuth]);
  const double inv_lb = exp_small(0.5 * sigma[kElevation] * sigma[kElevation]);
  return Vec3(r[kEast] * inv_la * inv_lb, r[kNorth] * inv_la * inv_lb, r[kUp] * inv_lb);
}

Mat3 jacobianEnuPolarAt(const Vec3& r) {
  // With x = D cosB sinA, y = D cosB cosA, z = D sinB the columns of eq. 2 are r/D,
  // (y, -x, 0) and (-z sinA, -z cosA, rho).
  const double x = r[kEast], y = r[kNorth], z = r[kUp];
  const double rho = std::sqrt(x * x + y * y);
  const double d = std::sqrt(rho * rho + z * z);
  double sa = 0.0, ca = 1.0;  // azimuth 0 at the zenith, as atan2(0, 0) gives
  if (rho > 0.0) {
    sa = x / rho;
    ca = y / rho;
  }
  Mat3 J;
  J << x / d, y, -z * sa,  //
      y / d, -x, -z * ca,  //
      z / d, 0.0, rho;
  return J;
}

Mat3 convertedCovariance(const Mat3& J_enu_polar, const Vec3& sigma) {
  const Mat3 JS = J_enu_polar * sigma.asDiagonal();
  return JS * JS.transpose();
}

}  // namespace radreg
