// Radars on the WGS-84 ellipsoid: the network's common frame is the east-north-up frame tangent
// to the ellipsoid at an origin, and each radar's site and own axes are given in it exactly
// (through earth-centred coordinates, not a map projection), so that nothing assumes one flat
// plane (docs/model.md sec. 15).
#pragma once

#include <memory>
#include <string>

#include "radreg/engine/network.hpp"
#include "radreg/engine/types.hpp"

namespace radreg::pipeline {

/// A point given by latitude and longitude (WGS-84, degrees) and height above the ellipsoid.
struct Geodetic {
  double lat_deg = 0.0;  ///< [-90, 90]
  double lon_deg = 0.0;  ///< [-180, 360); east positive
  double height_m = 0.0;
  /// Throws InputError naming `field`.lat_deg (and so on) and the value.
  void validate(const std::string& field) const;
};

/// Where a flight from `start` along the geodesic (the ellipsoid's great circle) at initial
/// course `course_deg` (from north, clockwise) is after `distance_m`, at the start's height;
/// `course_end_deg`, if given, gets the course there.
Geodetic travel(const Geodetic& start, double course_deg, double distance_m,
                double* course_end_deg = nullptr);

/// The datum of heights reported by a radar at `g`: the ellipsoid's radii of curvature there
/// (meridian M and prime vertical N) and the site's ellipsoidal height (docs/model.md eq. 27).
HeightDatum heightDatum(const Geodetic& g);

class GeodeticFrame {
 public:
  /// The frame tangent at `origin` (validated; its axes are east, north and up there).
  explicit GeodeticFrame(const Geodetic& origin);
  const Geodetic& origin() const { return origin_; }
  /// `g` in this frame, m.
  Vec3 position(const Geodetic& g) const;
  /// The east, north and up axes at `g` (the radar's own tangent plane) as columns in this
  /// frame: what RadarSite::axes holds for a radar there.
  Mat3 axes(const Geodetic& g) const;
  /// The point of this frame as latitude, longitude and ellipsoidal height.
  Geodetic geodetic(const Vec3& p) const;
  /// The centre of the sphere that osculates the ellipsoid at the origin (mean radius
  /// sqrt(M N), along the origin's vertical), in this frame: the centre that level flight
  /// curves around (docs/model.md eq. 16b).
  Vec3 earthCentre() const;
  /// A radar at `g`: its position, axes and height datum in this frame.
  RadarSite site(std::string id, const Geodetic& g, const Vec3& sigma) const;

 private:
  struct Impl;
  Geodetic origin_;
  std::shared_ptr<const Impl> impl_;
};

/// The elevation at which `site` sees a point at `range_m` and `azimuth_rad` whose height is
/// `height_m` (above the ellipsoid with `frame`, else z in the flat frame), or NaN if none
/// does. With straight rays, as radreg's model has them.
double elevationForHeight(const RadarSite& site, const GeodeticFrame* frame, double range_m,
                          double azimuth_rad, double height_m);
/// The height of `site`'s report `polar` (the inverse of elevationForHeight); a radar that
/// measures height reports it.
double heightOfReport(const RadarSite& site, const GeodeticFrame* frame, const Vec3& polar);

}  // namespace radreg::pipeline
