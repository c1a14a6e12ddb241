// pipeline::UnitCheck: a reports file in radians or kilometres is named, column and radar; real
// reports in the right units are not.
#include "radreg/pipeline/unit_check.hpp"

#include <gtest/gtest.h>

#include <random>

namespace radreg::pipeline {
namespace {

constexpr double kDeg = kPi / 180.0;

std::vector<RadarSite> sites() {
  RadarSite a{"A", Vec3::Zero(), Vec3(50.0, 0.05 * kDeg, 0.1 * kDeg)};
  RadarSite h{"H", Vec3(1e4, 0.0, 0.0), Vec3(50.0, 0.05 * kDeg, 30.0)};
  h.measures = Measures::kRangeAzimuthHeight;
  return {a, h};
}

// n reports of radar r over 20-150 km, all azimuths, elevations 0.5-8 deg (or heights),
// converted to engine units as the reader does; `scale` multiplies each column's value as it
// stood in the file (1 / (180 / pi) for radians written in a degree column, 1e-3 for km).
std::vector<Report> reports(RadarIndex r, int n, Vec3 scale) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Report> out;
  for (int i = 0; i < n; ++i) {
    const Vec3 file(20e3 + 130e3 * u(rng), -180.0 + 360.0 * u(rng),
                    r == 0 ? 0.5 + 7.5 * u(rng) : 2000.0 + 9000.0 * u(rng));
    const Vec3 v = file.cwiseProduct(scale);
    out.push_back({r, 0, Vec3(v[0], v[1] * kDeg, r == 0 ? v[2] * kDeg : v[2])});
  }
  return out;
}

std::vector<std::string> check(const std::vector<Report>& rs) {
  UnitCheck c(sites());
  for (const Report& r : rs) c.observe(r);
  return c.warnings();
}

TEST(UnitCheck, RightUnitsGiveNoWarning) {
  auto rs = reports(0, 200, Vec3::Ones());
  const auto h = reports(1, 200, Vec3::Ones());
  rs.insert(rs.end(), h.begin(), h.end());
  EXPECT_TRUE(check(rs).empty());
}

TEST(UnitCheck, RadiansInTheDegreeColumnsAreNamed) {
  const auto w = check(reports(0, 200, Vec3(1.0, kDeg, kDeg)));
  ASSERT_EQ(w.size(), 2u);
  EXPECT_NE(w[0].find("radar A"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("azimuth_deg"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("radians"), std::string::npos) << w[0];
  EXPECT_NE(w[1].find("elevation_deg"), std::string::npos) << w[1];
}

TEST(UnitCheck, KilometresInTheMetreColumnAreNamed) {
  const auto w = check(reports(1, 200, Vec3(1e-3, 1.0, 1.0)));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("radar H"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("range_m"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("kilometres"), std::string::npos) << w[0];
}

TEST(UnitCheck, AFewReportsOrAnUnknownRadarSayNothing) {
  auto rs = reports(0, static_cast<int>(kUnitCheckMinReports) - 1, Vec3(1e-3, kDeg, kDeg));
  rs.push_back({7, 0, Vec3(1.0, 0.0, 0.0)});
  EXPECT_TRUE(check(rs).empty());
}

}  // namespace
}  // namespace radreg::pipeline
