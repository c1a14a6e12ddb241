#include "radreg/sim/sweep.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "radreg/engine/error.hpp"

namespace radreg::sim {
namespace {

std::string shown(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

double parseNumber(const std::string& text, const std::string& option, const std::string& whole) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v))
    throw InputError(option, "'" + text + "' in '" + whole + "' is not a number");
  return v;
}

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

// A radar parameter: where it goes in the spec (component of sigma or bias), its unit, and the
// kind of radar it applies to.
struct RadarParameter {
  const char* name;
  bool bias;  // else sigma
  int component;
  double to_engine;
  int third;  // 0: any radar; 1: 3-D radars (elevation); 2: height-reporting radars
};

constexpr RadarParameter kRadarParameters[] = {
    {"sigma_range_m", false, kRange, 1.0, 0},
    {"sigma_azimuth_deg", false, kAzimuth, kDegToRad, 0},
    {"sigma_elevation_deg", false, kElevation, kDegToRad, 1},
    {"sigma_height_m", false, kElevation, 1.0, 2},
    {"bias_range_m", true, kRange, 1.0, 0},
    {"bias_azimuth_deg", true, kAzimuth, kDegToRad, 0},
    {"bias_elevation_deg", true, kElevation, kDegToRad, 1},
    {"bias_height_m", true, kElevation, 1.0, 2},
    {"bias_range_gain", true, kRangeGain, 1.0, 0},
    {"bias_time_offset_s", true, kTimeOffset, 1.0, 0},
};

void setRadar(RadarSpec& r, const std::string& parameter, double value) {
  for (const RadarParameter& p : kRadarParameters) {
    if (parameter != p.name) continue;
    const bool height = r.measures == Measures::kRangeAzimuthHeight;
    if ((p.third == 1 && height) || (p.third == 2 && !height))
      throw InputError(parameter, r.id + (height ? " reports height" : " reports elevation") +
                                      ": " + parameter + " does not apply to it");
    if (p.bias)
      r.bias[p.component] = value * p.to_engine;
    else
      r.sigma[p.component] = value * p.to_engine;
    return;
  }
  if (parameter == "clutter_per_scan")
    r.clutter_per_scan = value;
  else if (parameter == "detection_probability")
    r.detection_probability = value;
  else
    throw InputError(parameter,
                     "is not a sweep parameter (baseline_km, duration_s, period_s, seed, "
                     "sigma_*, bias_*, clutter_per_scan, detection_probability)");
}

}  // namespace

SweepAxis parseSweepAxis(const std::string& text, const std::string& option) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
    throw InputError(option, "must be NAME=V1,V2,... or NAME=FROM:TO:STEP, got '" + text + "'");
  SweepAxis a;
  a.parameter = text.substr(0, eq);
  const std::string values = text.substr(eq + 1);
  if (values.find(':') != std::string::npos) {
    const auto parts = split(values, ':');
    if (parts.size() != 3)
      throw InputError(option, "a range is FROM:TO:STEP, got '" + values + "' in '" + text + "'");
    const double from = parseNumber(parts[0], option, text),
                 to = parseNumber(parts[1], option, text),
                 step = parseNumber(parts[2], option, text);
    if (!(step > 0.0) || !(to >= from))
      throw InputError(option, "a range needs FROM <= TO and STEP > 0, got '" + values + "'");
    const double n = std::floor((to - from) / step + 1e-9) + 1.0;
    if (n > static_cast<double>(kMaxSweepPoints))
      throw InputError(option, "'" + values + "' has " + shown(n) + " values, over " +
                                   std::to_string(kMaxSweepPoints));
    for (int i = 0; i < static_cast<int>(n); ++i) a.values.push_back(from + i * step);
  } else {
    for (const std::string& v : split(values, ','))
      a.values.push_back(parseNumber(v, option, text));
  }
  return a;
}

void applySweepParameter(Scenario& sc, const std::string& parameter, double value) {
  if (parameter == "baseline_km") {
    if (sc.radars.size() < 2 || sc.radars[0].wgs84 || sc.radars[1].wgs84)
      throw InputError(
          parameter, "needs two radars given by position_m (a flat network) in '" + sc.name + "'");
    const Vec3 d = sc.radars[1].position - sc.radars[0].position;
    if (!(d.norm() > 0.0) || !(value > 0.0))
      throw InputError(parameter, "must be > 0 between two radars at different sites, got " +
                                      shown(value) + " in '" + sc.name + "'");
    Vec3 centroid = Vec3::Zero();
    for (const RadarSpec& r : sc.radars) centroid += r.position;
    centroid /= static_cast<double>(sc.radars.size());
    const double s = value * 1000.0 / d.norm();
    for (RadarSpec& r : sc.radars) r.position = centroid + s * (r.position - centroid);
  } else if (parameter == "duration_s") {
    sc.duration_s = value;
  } else if (parameter == "period_s") {
    sc.period_s = value;
  } else if (parameter == "seed") {
    if (!(value >= 0.0 && value < 9007199254740992.0 && value == std::floor(value)))
      throw InputError(parameter, "must be a whole number in [0, 2^53), got " + shown(value));
    sc.seed = static_cast<std::uint64_t>(value);
  } else if (const auto dot = parameter.find('.'); dot != std::string::npos) {
    const std::string id = parameter.substr(0, dot), name = parameter.substr(dot + 1);
    for (RadarSpec& r : sc.radars)
      if (r.id == id) return setRadar(r, name, value);
    throw InputError(parameter, "names no radar of '" + sc.name + "' ('" + id + "')");
  } else {
    for (RadarSpec& r : sc.radars) setRadar(r, parameter, value);
  }
}

std::vector<SweepPoint> sweepScenarios(const Scenario& base, const std::vector<SweepAxis>& axes) {
  std::size_t total = 1;
  for (const SweepAxis& a : axes) {
    if (a.values.empty()) throw InputError(a.parameter, "has no values");
    if (total > kMaxSweepPoints / a.values.size())
      throw InputError(a.parameter,
                       "the grid has more than " + std::to_string(kMaxSweepPoints) + " scenarios");
    total *= a.values.size();
  }
  std::vector<SweepPoint> out;
  out.reserve(total);
  for (std::size_t n = 0; n < total; ++n) {
    SweepPoint p{base.name, base};
    std::size_t rest = n, stride = total;
    for (const SweepAxis& a : axes) {
      stride /= a.values.size();
      const double v = a.values[rest / stride];
      rest %= stride;
      applySweepParameter(p.scenario, a.parameter, v);
      p.name += "-" + a.parameter + shown(v);
    }
    p.scenario.name = p.name;
    try {
      p.scenario.validate();
    } catch (const InputError& e) {
      // The field that fails may be one the sweep did not set (duration_s against a swept
      // period_s): name what the sweep set as well.
      std::string set;
      for (const SweepAxis& a : axes) set += (set.empty() ? "" : ", ") + a.parameter;
      throw InputError(e.field(),
                       p.name + ": " + e.what() + " (with the swept " + set + " of this point)",
                       InputError::Verbatim{});
    }
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace radreg::sim
