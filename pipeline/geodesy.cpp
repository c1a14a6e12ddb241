#include "radreg/pipeline/geodesy.hpp"

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/LocalCartesian.hpp>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"

namespace radreg::pipeline {

void Geodetic::validate(const std::string& field) const {
  auto check = [&](const char* key, double v, double lo, double hi, const char* range) {
    if (!(std::isfinite(v) && v >= lo && v < hi)) {
      std::ostringstream os;
      os.precision(17);  // -90.0000001 is not shown as -90
      os << "must be " << range << ", got " << v;
      throw InputError(field + "." + key, os.str());
    }
  };
  check("lat_deg", lat_deg, -90.0, std::nextafter(90.0, 91.0), "in [-90, 90]");
  check("lon_deg", lon_deg, -180.0, 360.0, "in [-180, 360)");
  // From the Dead Sea shore to well above any aircraft: a height outside is a unit mistake.
  check("height_m", height_m, -1000.0, 100000.0, "in [-1000, 100000) m");
}

Geodetic travel(const Geodetic& start, double course_deg, double distance_m,
                double* course_end_deg) {
  Geodetic g = start;
  double azi2 = 0.0;
  GeographicLib::Geodesic::WGS84().Direct(start.lat_deg, start.lon_deg, course_deg, distance_m,
                                          g.lat_deg, g.lon_deg, azi2);
  if (course_end_deg) *course_end_deg = azi2;
  return g;
}

struct GeodeticFrame::Impl {
  GeographicLib::LocalCartesian lc;
};

GeodeticFrame::GeodeticFrame(const Geodetic& origin) : origin_(origin) {
  origin.validate("origin_wgs84");
  auto impl = std::make_shared<Impl>();
  impl->lc = GeographicLib::LocalCartesian(origin.lat_deg, origin.lon_deg, origin.height_m,
                                           GeographicLib::Geocentric::WGS84());
  impl_ = std::move(impl);
}

Vec3 GeodeticFrame::position(const Geodetic& g) const {
  Vec3 p;
  impl_->lc.Forward(g.lat_deg, g.lon_deg, g.height_m, p[0], p[1], p[2]);
  return p;
}

Mat3 GeodeticFrame::axes(const Geodetic& g) const {
  // GeographicLib's M turns a vector's east-north-up components at g into this frame's:
  // v_frame = M v_local, row-major. Its columns are g's east, north and up axes.
  std::vector<double> M(9);
  double x, y, z;
  impl_->lc.Forward(g.lat_deg, g.lon_deg, g.height_m, x, y, z, M);
  Mat3 R;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) R(i, j) = M[static_cast<std::size_t>(3 * i + j)];
  return R;
}

Geodetic GeodeticFrame::geodetic(const Vec3& p) const {
  Geodetic g;
  impl_->lc.Reverse(p[0], p[1], p[2], g.lat_deg, g.lon_deg, g.height_m);
  return g;
}

HeightDatum heightDatum(const Geodetic& g) {
  const GeographicLib::Geodesic& wgs = GeographicLib::Geodesic::WGS84();
  const double a = wgs.EquatorialRadius(), f = wgs.Flattening();
  const double e2 = f * (2.0 - f);
  const double sl = std::sin(g.lat_deg * kDegToRad);
  const double w2 = 1.0 - e2 * sl * sl;
  HeightDatum d;
  d.site_height_m = g.height_m;
  d.normal_radius_m = a / std::sqrt(w2);
  d.meridian_radius_m = a * (1.0 - e2) / (w2 * std::sqrt(w2));
  return d;
}

Vec3 GeodeticFrame::earthCentre() const {
  const HeightDatum d = heightDatum(origin_);
  return Vec3(0.0, 0.0, -(std::sqrt(d.meridian_radius_m * d.normal_radius_m) + origin_.height_m));
}

RadarSite GeodeticFrame::site(std::string id, const Geodetic& g, const Vec3& sigma) const {
  g.validate("position_wgs84");
  RadarSite s;
  s.id = std::move(id);
  s.position = position(g);
  s.axes = axes(g);
  s.datum = heightDatum(g);
  s.sigma = sigma;
  return s;
}

double heightOfReport(const RadarSite& site, const GeodeticFrame* frame, const Vec3& polar) {
  if (site.measures == Measures::kRangeAzimuthHeight) return polar[kHeight];
  const Vec3 p = commonFromPolar(site, polar);
  return frame ? frame->geodetic(p).height_m : p[kUp];
}

double elevationForHeight(const RadarSite& site, const GeodeticFrame* frame, double range_m,
                          double azimuth_rad, double height_m) {
  if (!(range_m > 0.0) || !std::isfinite(height_m)) return std::nan("");
  auto height = [&](double el) {
    return heightOfReport(site, frame, Vec3(range_m, azimuth_rad, el)) - height_m;
  };
  // The height grows with elevation from the lowest ray up to the zenith; bisection on
  // [-pi/2, pi/2] brackets it, Newton steps from a first guess converge in a few.
  double lo = -kPi / 2 + 1e-9, hi = kPi / 2 - 1e-9;
  if (height(lo) > 0.0 || height(hi) < 0.0) return std::nan("");
  const double site_h = frame ? frame->geodetic(site.position).height_m : site.position[kUp];
  const double s = (height_m - site_h) / range_m - (frame ? range_m / (2.0 * 6371e3) : 0.0);
  double el = std::asin(std::clamp(s, -1.0, 1.0));
  for (int it = 0; it < 60; ++it) {
    const double f = height(el);
    if (std::abs(f) < 1e-6) return el;  // 1e-6 m: an elevation to 1e-11 rad
    if (f > 0.0)
      hi = std::min(hi, el);
    else
      lo = std::max(lo, el);
    const double h = 1e-7;
    const double d = (height(el + h) - f) / h;
    double next = d > 0.0 ? el - f / d : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    el = next;
  }
  return el;
}

}  // namespace radreg::pipeline
