#include "radreg/pipeline/unit_check.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "radreg/engine/types.hpp"

namespace radreg::pipeline {

namespace {

constexpr double kDeg = kPi / 180.0;
// The extents that the wrong unit gives (engine units): radians read as degrees, kilometres
// read as metres.
constexpr double kRadiansAsDegreesAzimuth = 2.0 * kPi * kDeg;
constexpr double kRadiansAsDegreesElevation = 0.2 * kDeg;
constexpr double kKilometresAsMetres = 1000.0;

}  // namespace

UnitCheck::UnitCheck(std::vector<RadarSite> sites)
    : sites_(std::move(sites)), extent_(sites_.size()) {}

void UnitCheck::observe(const Report& r) {
  if (r.radar < 0 || static_cast<std::size_t>(r.radar) >= extent_.size()) return;
  if (!r.polar.allFinite()) return;
  Extent& e = extent_[static_cast<std::size_t>(r.radar)];
  ++e.reports;
  e.max_abs_azimuth = std::max(e.max_abs_azimuth, std::abs(r.polar[kAzimuth]));
  e.max_abs_elevation = std::max(e.max_abs_elevation, std::abs(r.polar[kElevation]));
  e.max_range = std::max(e.max_range, r.polar[kRange]);
}

std::vector<std::string> UnitCheck::warnings() const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < sites_.size(); ++i) {
    const Extent& e = extent_[i];
    if (e.reports < kUnitCheckMinReports) continue;
    const std::string head =
        "radar " + sites_[i].id + ": all " + std::to_string(e.reports) + " of its reports have ";
    std::ostringstream os;
    if (e.max_abs_azimuth <= kRadiansAsDegreesAzimuth) {
      os << head << "azimuth_deg within +-" << e.max_abs_azimuth / kDeg
         << ": are they radians? (the column is degrees)";
      out.push_back(os.str());
      os.str("");
    }
    if (sites_[i].measures == Measures::kRangeAzimuthElevation &&
        e.max_abs_elevation <= kRadiansAsDegreesElevation) {
      os << head << "elevation_deg within +-" << e.max_abs_elevation / kDeg
         << ": are they radians? (the column is degrees)";
      out.push_back(os.str());
      os.str("");
    }
    if (e.max_range < kKilometresAsMetres) {
      os << head << "range_m under " << e.max_range
         << ": are they kilometres? (the column is metres)";
      out.push_back(os.str());
    }
  }
  return out;
}

}  // namespace radreg::pipeline
