// The units and formats the CLI's reports share: bias components in file units (metres,
// degrees) and in text units (ppm, ms), which components a report shows. Private to report/.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "radreg/engine/geometry.hpp"
#include "radreg/engine/information.hpp"
#include "radreg/engine/prior.hpp"
#include "radreg/sim/monte_carlo.hpp"

namespace radreg::report::units {

using nlohmann::ordered_json;

// Bias values in file units: metres and degrees.
inline double toFileUnits(Measures m, int k, double v) {
  return v * componentUnits(m, k).from_engine;
}

// Whether a report shows bias component k: the three of every radar, the range gain and the
// time offset only where estimated or, in a simulation, not zero (most radars have none).
inline bool shown(const BiasMask& estimated, int k, double truth = 0.0) {
  return !isOptionalComponent(k) || estimated[static_cast<std::size_t>(k)] || truth != 0.0;
}
// ... of a site that measures `m`: an atmosphere block shows its QNH and temperature only.
inline bool shown(Measures m, const BiasMask& estimated, int k, double truth = 0.0) {
  if (m == Measures::kAtmosphere) return estimated[static_cast<std::size_t>(k)] || truth != 0.0;
  return shown(estimated, k, truth);
}

inline ordered_json polarUnits(Measures m, const std::array<double, kBiasDim>& v,
                               const BiasMask& show) {
  ordered_json j;
  for (int k = 0; k < kBiasDim; ++k)
    if (show[static_cast<std::size_t>(k)]) j[componentUnits(m, k).key] = toFileUnits(m, k, v[k]);
  return j;
}

inline ordered_json ratios(Measures m, const std::array<double, kBiasDim>& v,
                           const BiasMask& show) {
  ordered_json j;
  for (int k = 0; k < kBiasDim; ++k)
    if (show[static_cast<std::size_t>(k)]) j[std::string(biasComponentName(m, k))] = v[k];
  return j;
}

// The file keys of the components in `estimated`.
inline ordered_json estimatedKeys(Measures m, const std::array<bool, kBiasDim>& estimated) {
  ordered_json j = ordered_json::array();
  for (int k = 0; k < kBiasDim; ++k)
    if (estimated[static_cast<std::size_t>(k)]) j.push_back(componentUnits(m, k).key);
  return j;
}

// What radar r estimates: its prior's list, or RadarPrior's default without one.
inline BiasMask estimatesOf(const std::vector<RadarPrior>& priors, std::size_t r) {
  return r < priors.size() ? priors[r].estimate : RadarPrior{}.estimate;
}

// Text shows a range gain in parts per million (1 ppm: 0.1 m at 100 km) and a time offset in
// milliseconds.
inline const char* textUnit(Measures m, int k) {
  if (k == kRangeGain) return "ppm";
  if (k == kTimeOffset) return "ms";
  return componentUnits(m, k).unit;
}
inline std::string componentLabel(Measures m, int k) {
  if (k == kRangeGain) return "range gain (ppm)";
  if (k == kTimeOffset) return "time offset (ms)";
  if (m == Measures::kAtmosphere) return k == kQnhSlot ? "QNH - ISA (hPa)" : "T - ISA (K)";
  return std::string(biasComponentName(m, k)) + " (" + componentUnits(m, k).unit + ")";
}
inline double textUnits(Measures m, int k, double v) {
  if (k == kRangeGain) return v * 1e6;
  if (k == kTimeOffset) return v * 1e3;
  return toFileUnits(m, k, v);
}
// Decimals of a component in text: metres, ppm and ms to 0.1, angles to `angle_decimals`.
inline int textPrecision(Measures m, int k, int angle_decimals) {
  return isOptionalComponent(k) || componentUnits(m, k).from_engine == 1.0 ? 1 : angle_decimals;
}

template <typename F>
std::array<double, kBiasDim> pick(const sim::RadarStats& r, F f) {
  std::array<double, kBiasDim> out{};
  for (int k = 0; k < kBiasDim; ++k) out[k] = f(r.components[k]);
  return out;
}

inline std::string fmt(double v, int precision = 3) {
  if (!std::isfinite(v)) return std::isnan(v) ? "n/a" : "inf";
  std::ostringstream os;
  os << std::fixed << std::setprecision(precision) << v;
  return os.str();
}

inline ordered_json intakeJson(const IntakeCounts& c) {
  ordered_json j = ordered_json::object(), refs = ordered_json::object();
  for (const IntakeCountField& f : kIntakeCounts) (f.reference ? refs : j)[f.name] = c.*f.member;
  j["references"] = std::move(refs);
  return j;
}

// A bias component as reported: angles wrapped to (-180, 180] deg.
inline double reported(Measures m, int k, double v) {
  const ComponentUnits u = componentUnits(m, k);
  return u.from_engine == 1.0 ? v : wrapAngle(v) * u.from_engine;
}

}  // namespace radreg::report::units
