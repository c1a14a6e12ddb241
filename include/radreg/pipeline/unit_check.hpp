// Reports whose values look like another unit than their column's (docs/formats.md, "Units"):
// a reports file in radians or kilometres parses, and without a warning its registration only
// shows as rejected reports or a wrong estimate.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "radreg/engine/network.hpp"

namespace radreg::pipeline {

/// What the check needs before it suspects a radar: this many of its reports. Default 20: fewer
/// (a radar's first scan of one aircraft) can lie in a narrow sector or near the site honestly.
inline constexpr std::int64_t kUnitCheckMinReports = 20;

/// Watches the reports of every radar (polar, in engine units: m and rad, as the reader
/// converted them from the file's metres and degrees) and names the columns whose values all
/// lie where the wrong unit would put them:
/// - every azimuth within +-2 pi degrees: radians in `azimuth_deg`;
/// - every elevation of a 3-D radar within +-0.2 degrees: radians in `elevation_deg`;
/// - every range under 1,000 m: kilometres in `range_m`.
class UnitCheck {
 public:
  explicit UnitCheck(std::vector<RadarSite> sites);
  /// Takes one report; reports of a radar outside the sites are ignored (counted elsewhere).
  void observe(const Report& report);
  /// One line per suspect radar and column, naming the radar, the column and the extent seen;
  /// empty when nothing looks wrong.
  std::vector<std::string> warnings() const;

 private:
  struct Extent {
    std::int64_t reports = 0;
    double max_abs_azimuth = 0.0, max_abs_elevation = 0.0, max_range = 0.0;
  };
  std::vector<RadarSite> sites_;
  std::vector<Extent> extent_;
};

}  // namespace radreg::pipeline
