// A family of scenarios from one base and a parameter grid (`radreg generate sweep`): every
// combination of the parameters' values, each written as its own scenario file, for a campaign.
#pragma once

#include <string>
#include <vector>

#include "radreg/sim/scenario.hpp"

namespace radreg::sim {

/// One axis of the grid: a parameter and its values. Parameters (a radar's are set on every
/// radar, or on one with the prefix "ID.", e.g. "R2.bias_azimuth_deg"):
///   baseline_km       the first two radars this far apart: the network scaled about its
///                     centroid (flat position_m networks)
///   duration_s, period_s, seed
///   sigma_range_m, sigma_azimuth_deg, sigma_elevation_deg
///   bias_range_m, bias_azimuth_deg, bias_elevation_deg, bias_range_gain, bias_time_offset_s
///   clutter_per_scan, detection_probability
struct SweepAxis {
  std::string parameter;
  std::vector<double> values;
};

/// Parses "NAME=V1,V2,..." or "NAME=FROM:TO:STEP" (TO included when on the grid). Throws
/// InputError naming `option` and the text.
SweepAxis parseSweepAxis(const std::string& text, const std::string& option);

/// Sets `parameter` to `value` in `scenario`; throws InputError naming the parameter when it is
/// unknown, names no radar of the scenario, or does not apply to it.
void applySweepParameter(Scenario& scenario, const std::string& parameter, double value);

/// A scenario of the grid, named after the base and its values ("paper-4.2-L5km-baseline_km3").
struct SweepPoint {
  std::string name;
  Scenario scenario;
};

/// Every combination of the axes' values, the last axis varying fastest, each scenario
/// checked (Scenario::validate). At most kMaxSweepPoints.
inline constexpr std::size_t kMaxSweepPoints = 100000;
std::vector<SweepPoint> sweepScenarios(const Scenario& base, const std::vector<SweepAxis>& axes);

}  // namespace radreg::sim
