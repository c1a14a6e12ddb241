#include "radreg/pipeline/geodesy.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"

namespace radreg::pipeline {
namespace {

// WGS-84 by hand, apart from GeographicLib: earth-centred coordinates of a geodetic point and
// the east, north, up axes there.
constexpr double kA = 6378137.0, kF = 1.0 / 298.257223563, kE2 = kF * (2.0 - kF);

Vec3 ecef(const Geodetic& g) {
  const double lat = g.lat_deg * kDegToRad, lon = g.lon_deg * kDegToRad;
  const double n = kA / std::sqrt(1.0 - kE2 * std::sin(lat) * std::sin(lat));
  return {(n + g.height_m) * std::cos(lat) * std::cos(lon),
          (n + g.height_m) * std::cos(lat) * std::sin(lon),
          (n * (1.0 - kE2) + g.height_m) * std::sin(lat)};
}

Mat3 enuAxes(const Geodetic& g) {
  const double lat = g.lat_deg * kDegToRad, lon = g.lon_deg * kDegToRad;
  Mat3 a;
  a.col(0) << -std::sin(lon), std::cos(lon), 0.0;
  a.col(1) << -std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat);
  a.col(2) << std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat);
  return a;
}

const Geodetic kOrigin{48.0, 11.0, 500.0};

TEST(GeodeticFrame, PositionsAndAxesAreThoseOfTheEllipsoid) {
  const GeodeticFrame frame(kOrigin);
  const Mat3 A0 = enuAxes(kOrigin);
  EXPECT_LT(frame.position(kOrigin).norm(), 1e-6);
  EXPECT_LT((frame.axes(kOrigin) - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  for (const Geodetic& g : {Geodetic{48.0, 15.0, 0.0}, Geodetic{50.7, 11.0, 300.0},
                            Geodetic{45.1, 3.2, 1200.0}, Geodetic{-10.0, 100.0, 50.0}}) {
    const Vec3 expected = A0.transpose() * (ecef(g) - ecef(kOrigin));
    EXPECT_LT((frame.position(g) - expected).norm(), 1e-5) << g.lat_deg << " " << g.lon_deg;
    const Mat3 axes = frame.axes(g);
    EXPECT_LT((axes - A0.transpose() * enuAxes(g)).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LT((axes.transpose() * axes - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-12);
    const Geodetic back = frame.geodetic(frame.position(g));
    EXPECT_NEAR(back.lat_deg, g.lat_deg, 1e-10);
    EXPECT_NEAR(back.lon_deg, g.lon_deg, 1e-10);
    EXPECT_NEAR(back.height_m, g.height_m, 1e-5);
  }
}

TEST(GeodeticFrame, TheEarthDropsAwayFromTheOrigin) {
  // 300 km north at the origin's height: d^2 / 2R = 7.1 km below the origin's tangent plane.
  const GeodeticFrame frame(kOrigin);
  const double dlat = 300e3 / 6371e3 / kDegToRad;
  const Vec3 p = frame.position({kOrigin.lat_deg + dlat, kOrigin.lon_deg, kOrigin.height_m});
  EXPECT_NEAR(p[kNorth], 300e3, 2e3);
  EXPECT_LT(p[kUp], -6.9e3);
  EXPECT_GT(p[kUp], -7.2e3);
}

TEST(GeodeticFrame, AFarRadarMeasuresInItsOwnTangentPlane) {
  // An aircraft 10 km above the origin, seen by a radar 300 km east: in the radar's own axes
  // (computed here by hand through earth-centred coordinates) it is lower by the 2.7 deg the
  // two verticals differ by; a flat frame would get the elevation wrong by that much.
  const GeodeticFrame frame(kOrigin);
  const Geodetic site_g{kOrigin.lat_deg,
                        kOrigin.lon_deg + 300e3 / (6371e3 * std::cos(0.838)) / kDegToRad,
                        kOrigin.height_m};
  const RadarSite site = frame.site("R", site_g, Vec3(50.0, 1e-3, 1e-3));
  const Geodetic aircraft{kOrigin.lat_deg, kOrigin.lon_deg, kOrigin.height_m + 10e3};
  const Vec3 p = frame.position(aircraft);
  Mat3 J;
  const Vec3 polar = polarFromCommon(site, p, &J);
  const Vec3 local = enuAxes(site_g).transpose() * (ecef(aircraft) - ecef(site_g));
  const Vec3 expected = polarFromEnu(local);
  EXPECT_NEAR(polar[kRange], expected[kRange], 1e-5);
  EXPECT_NEAR(polar[kAzimuth], expected[kAzimuth], 1e-11);
  EXPECT_NEAR(polar[kElevation], expected[kElevation], 1e-11);
  const Vec3 flat = polarFromEnu(p - site.position);
  EXPECT_GT((flat[kElevation] - polar[kElevation]) / kDegToRad, 2.5);
  // Looking west, a little north of it: the great circle leaves the parallel poleward.
  EXPECT_GT(polar[kAzimuth] / kDegToRad, -90.0);
  EXPECT_LT(polar[kAzimuth] / kDegToRad, -88.0);
  // The site's conversions invert each other, and their Jacobians are central differences.
  Mat3 J_back;
  EXPECT_LT((commonFromPolar(site, polar, &J_back) - p).norm(), 1e-6);
  EXPECT_LT((J * J_back - Mat3::Identity()).cwiseAbs().maxCoeff(), 1e-9);
  for (int c = 0; c < 3; ++c) {
    Vec3 h = Vec3::Zero();
    h[c] = 1.0;
    const Vec3 d = (polarFromCommon(site, p + h) - polarFromCommon(site, p - h)) / 2.0;
    EXPECT_LT((d - J.col(c)).cwiseAbs().maxCoeff(), 1e-9) << c;
  }
  EXPECT_LT((jacobianCommonPolarAt(site, p) - J_back).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(GeodeticFrame, ASitesHeightDatumGivesEllipsoidalHeightsToMetres) {
  // The normal sections at the site (docs/model.md eq. 27) against GeographicLib's exact
  // heights, out to 300 km in every direction and 15 km up.
  const GeodeticFrame frame(kOrigin);
  const Geodetic site_g{49.2, 10.4, 420.0};
  RadarSite site = frame.site("R", site_g, Vec3(50.0, 1e-3, 100.0));
  site.measures = Measures::kRangeAzimuthHeight;
  double worst = 0.0, worst_at_150km = 0.0;
  for (double d : {50e3, 150e3, 300e3})
    for (double course = 0.0; course < 360.0; course += 15.0)
      for (double h : {500.0, 5e3, 15e3}) {
        Geodetic g = travel(site_g, course, d);
        g.height_m = h;
        const Vec3 local = site.axes.transpose() * (frame.position(g) - site.position);
        const double err = std::abs(heightOfLocal(site, local) - h);
        worst = std::max(worst, err);
        if (d <= 150e3) worst_at_150km = std::max(worst_at_150km, err);
      }
  std::cout << "[ datum ] worst height error " << worst_at_150km << " m to 150 km, " << worst
            << " m to 300 km\n";
  EXPECT_LT(worst_at_150km, 0.25);
  EXPECT_LT(worst, 2.0);
}

TEST(GeodeticFrame, BadCoordinatesAreRefusedNamingTheField) {
  auto refused = [](const Geodetic& g, const char* field) {
    try {
      GeodeticFrame frame(kOrigin);
      (void)frame.site("R", g, Vec3::Ones());
      ADD_FAILURE() << "accepted " << field;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  refused({91.0, 0.0, 0.0}, "position_wgs84.lat_deg");
  refused({0.0, 400.0, 0.0}, "position_wgs84.lon_deg");
  refused({0.0, 0.0, std::nan("")}, "position_wgs84.height_m");
  refused({0.0, 0.0, 5e6}, "position_wgs84.height_m");
  EXPECT_THROW(GeodeticFrame({-95.0, 0.0, 0.0}), InputError);
}

}  // namespace
}  // namespace radreg::pipeline
