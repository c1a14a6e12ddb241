// The sites the reports fuzz targets read against: two 3-D radars (R1, R2), one that reports
// height (R3, a height_m column) and a 2-D radar in a known atmosphere (R4, flight_level), so
// that every third-value column is fuzzed; and the count of reports in scans.
#pragma once

#include <vector>

#include "radreg/engine/geometry.hpp"
#include "radreg/engine/network.hpp"
#include "radreg/pipeline/pipeline.hpp"

namespace fuzz {

inline std::vector<radreg::RadarSite> sites() {
  std::vector<radreg::RadarSite> s(4);
  const double deg = radreg::kDegToRad;
  s[0] = {"R1", radreg::Vec3(-2500, 0, 0), radreg::Vec3(50, 0.1 * deg, 0.1 * deg)};
  s[1] = {"R2", radreg::Vec3(2500, 0, 0), radreg::Vec3(50, 0.1 * deg, 0.1 * deg)};
  s[2] = {"R3", radreg::Vec3(0, 40000, 0), radreg::Vec3(80, 0.2 * deg, 150.0)};
  s[2].measures = radreg::Measures::kRangeAzimuthHeight;
  s[3] = {"R4", radreg::Vec3(30000, 30000, 0), radreg::Vec3(40, 0.06 * deg, 15.0)};
  s[3].measures = radreg::Measures::kRangeAzimuthHeight;
  s[3].flight_level = true;
  s[3].atmosphere = {1030.0, 15.0};
  return s;
}

inline std::size_t rows(const std::vector<radreg::pipeline::RadarScan>& scans) {
  std::size_t n = 0;
  for (const auto& s : scans) n += s.reports.size();
  return n;
}

}  // namespace fuzz
