#include "radreg/sim/scenario_io.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <iomanip>
#include <limits>
#include <sstream>
#include <string_view>
#include <unordered_set>

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/pipeline/yaml_document.hpp"

namespace radreg::sim {
namespace {

using Reader = pipeline::YamlReader;

}  // namespace

namespace {

// A radar's keys that only the simulator reads (pipeline::kSimulatorRadarKeys).
void readSimulatorKeys(const Reader& rd, const YAML::Node& r, const std::string& f,
                       RadarSpec& spec) {
  const Measures ms = spec.measures;
  if (r["bias"].IsDefined()) spec.bias = rd.biasComponents(r["bias"], f + ".bias", ms, {}, false);
  if (r["min_elevation_deg"].IsDefined()) {
    const double v = rd.number(r["min_elevation_deg"], f + ".min_elevation_deg");
    if (v < -90.0 || v >= 90.0)
      rd.error(r["min_elevation_deg"], f + ".min_elevation_deg",
               "must be in [-90, 90), got " + rd.show(r["min_elevation_deg"]));
    spec.min_elevation = v * kDegToRad;
  }
  if (r["detection_probability"].IsDefined()) {
    const double v = rd.number(r["detection_probability"], f + ".detection_probability");
    if (!(v > 0.0 && v <= 1.0))
      rd.error(r["detection_probability"], f + ".detection_probability",
               "must be in (0, 1], got " + rd.show(r["detection_probability"]));
    spec.detection_probability = v;
  }
  if (r["period_s"].IsDefined()) spec.period_s = rd.positive(r["period_s"], f + ".period_s");
  if (r["phase_s"].IsDefined()) {
    const double v = rd.number(r["phase_s"], f + ".phase_s");
    if (v < 0.0)
      rd.error(r["phase_s"], f + ".phase_s", "must be >= 0, got " + rd.show(r["phase_s"]));
    spec.phase_s = v;
  }
  if (r["clutter_per_scan"].IsDefined()) {
    const double v = rd.number(r["clutter_per_scan"], f + ".clutter_per_scan");
    if (v < 0.0)
      rd.error(r["clutter_per_scan"], f + ".clutter_per_scan",
               "must be >= 0, got " + rd.show(r["clutter_per_scan"]));
    spec.clutter_per_scan = v;
  }
  if (r["silent"].IsDefined()) {
    const YAML::Node w = r["silent"];
    if (!w.IsSequence())
      rd.error(w, f + ".silent", "must be a list of {from_s, to_s}, got " + rd.show(w));
    for (std::size_t k = 0; k < w.size(); ++k) {
      const std::string fw = f + ".silent[" + std::to_string(k) + "]";
      rd.checkKeys(w[k], fw, {"from_s", "to_s"});
      const double a = rd.number(rd.required(w[k], fw, "from_s"), fw + ".from_s");
      const double b = rd.number(rd.required(w[k], fw, "to_s"), fw + ".to_s");
      if (!(b > a))
        rd.error(w[k], fw + ".to_s", "must be after from_s, got " + rd.show(w[k]["to_s"]));
      spec.silent.emplace_back(a, b);
    }
  }
  if (r["survey_error_m"].IsDefined())
    spec.survey_error = rd.vec3(r["survey_error_m"], f + ".survey_error_m");
  if (r["bias_drift"].IsDefined()) {  // per hour in the file, per second inside
    const YAML::Node d = r["bias_drift"];
    const std::string fd = f + ".bias_drift";
    spec.bias_drift = rd.biasComponents(d, fd, ms, {}, false, BiasVec::Zero(), "_per_h", 3600.0);
  }
  if (r["bias_change"].IsDefined()) {
    const YAML::Node c = r["bias_change"];
    const std::string fc = f + ".bias_change";
    if (!c.IsMap()) rd.error(c, fc, "must be a mapping, got " + rd.show(c));
    BiasChange bc;
    bc.time_s = rd.number(rd.required(c, fc, "time_s"), fc + ".time_s");
    YAML::Node bias_keys(YAML::NodeType::Map);  // the components, without time_s
    for (const auto& kv : c)
      if (kv.first.Scalar() != "time_s") bias_keys[kv.first] = kv.second;
    bc.bias = rd.biasComponents(bias_keys, fc, ms, {}, false, spec.bias);
    spec.bias_change = bc;
  }
}

// The radars of `root`: the site keys (pipeline::readSite), then the simulator's.
void readRadars(const Reader& rd, const YAML::Node& root, Scenario& sc) {
  const YAML::Node radars = rd.required(root, "", "radars");
  if (!radars.IsSequence() || radars.size() == 0)
    rd.error(radars, "radars", "must be a non-empty list, got " + rd.show(radars));
  std::vector<std::string> radar_keys = pipeline::siteKeys();
  for (const char* k : pipeline::kSimulatorRadarKeys) radar_keys.push_back(k);
  sc.radars.reserve(radars.size());
  for (std::size_t i = 0; i < radars.size(); ++i) {
    const std::string f = "radars[" + std::to_string(i) + "]";
    const YAML::Node r = radars[i];
    rd.checkKeys(r, f, radar_keys);
    RadarSpec spec;
    std::vector<const pipeline::SiteSpec*> before;
    for (const RadarSpec& o : sc.radars) before.push_back(&o);
    pipeline::readSite(rd, r, f, before, spec);
    readSimulatorKeys(rd, r, f, spec);
    sc.radars.push_back(spec);
  }
}

// The targets of `root`; `frame` is the radars' common WGS-84 frame, or null.
void readTargets(const Reader& rd, const YAML::Node& root,
                 const std::shared_ptr<const pipeline::GeodeticFrame>& frame, Scenario& sc) {
  std::unordered_set<std::string> target_ids;
  const YAML::Node targets = rd.required(root, "", "targets");
  if (!targets.IsSequence() || targets.size() == 0)
    rd.error(targets, "targets", "must be a non-empty list, got " + rd.show(targets));
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const std::string f = "targets[" + std::to_string(i) + "]";
    const YAML::Node t = targets[i];
    rd.checkKeys(t, f,
                 {"id", "position_m", "position_wgs84", "velocity_mps", "speed_kmh", "course_deg",
                  "reference", "turns", "random_acceleration_mps2"});
    TargetSpec spec;
    spec.id = rd.text(rd.required(t, f, "id"), f + ".id");
    if (!target_ids.insert(spec.id).second)
      rd.error(t["id"], f + ".id", "duplicate id '" + spec.id + "'");
    if (t["position_m"].IsDefined() == t["position_wgs84"].IsDefined())
      rd.error(t, f, "needs one of position_m and position_wgs84");
    if (t["position_wgs84"].IsDefined()) {
      // A level flight along a great circle: a start, a speed and a course.
      if (!frame)
        rd.error(t["position_wgs84"], f + ".position_wgs84",
                 "needs radars given by position_wgs84 (the common frame is theirs)");
      for (const char* k : {"velocity_mps", "turns", "random_acceleration_mps2"})
        if (t[k].IsDefined())
          rd.error(t[k], f + "." + k, "not with position_wgs84 (give speed_kmh and course_deg)");
    } else {
      spec.position = rd.vec3(t["position_m"], f + ".position_m");
    }
    const bool has_v = t["velocity_mps"].IsDefined();
    const bool has_speed = t["speed_kmh"].IsDefined() || t["course_deg"].IsDefined();
    if (has_v == has_speed)
      rd.error(t, f, "give either velocity_mps or speed_kmh with course_deg, not both or none");
    if (has_v) {
      spec.velocity = rd.vec3(t["velocity_mps"], f + ".velocity_mps");
    } else {
      const double speed = rd.number(rd.required(t, f, "speed_kmh"), f + ".speed_kmh");
      if (speed < 0.0)
        rd.error(t["speed_kmh"], f + ".speed_kmh", "must be >= 0, got " + rd.show(t["speed_kmh"]));
      const double course = rd.number(rd.required(t, f, "course_deg"), f + ".course_deg");
      // Course from North, clockwise, level flight.
      const double v = speed / 3.6;
      spec.velocity = Vec3(v * std::sin(course * kDegToRad), v * std::cos(course * kDegToRad), 0.0);
      if (t["position_wgs84"].IsDefined()) {
        GreatCircle gc;
        gc.start = rd.geodetic(t["position_wgs84"], f + ".position_wgs84");
        gc.course_deg = course;
        gc.speed_mps = v;
        gc.frame = frame;
        spec.great_circle = gc;
        spec.nominalState(0.0, spec.position, spec.velocity);
      }
    }
    if (t["turns"].IsDefined()) {
      const YAML::Node turns = t["turns"];
      if (!turns.IsSequence())
        rd.error(turns, f + ".turns", "must be a list, got " + rd.show(turns));
      for (std::size_t j = 0; j < turns.size(); ++j) {
        const std::string tf = f + ".turns[" + std::to_string(j) + "]";
        rd.checkKeys(turns[j], tf, {"from_s", "to_s", "rate_deg_s"});
        Turn tr;
        tr.from_s = rd.number(rd.required(turns[j], tf, "from_s"), tf + ".from_s");
        tr.to_s = rd.number(rd.required(turns[j], tf, "to_s"), tf + ".to_s");
        tr.rate =
            rd.number(rd.required(turns[j], tf, "rate_deg_s"), tf + ".rate_deg_s") * kDegToRad;
        spec.turns.push_back(tr);
      }
    }
    if (t["random_acceleration_mps2"].IsDefined())
      spec.random_acceleration_mps2 =
          rd.number(t["random_acceleration_mps2"], f + ".random_acceleration_mps2");
    if (t["reference"].IsDefined()) {
      const YAML::Node c = t["reference"];
      rd.checkKeys(c, f + ".reference", {"sigma_m"});
      spec.reference_sigma_m =
          rd.positive(rd.required(c, f + ".reference", "sigma_m"), f + ".reference.sigma_m");
    }
    sc.targets.push_back(spec);
  }
}

// A scenario: its radars are sites (pipeline/sites.hpp) with the simulator's keys.
Scenario parseDocument(const std::string& text, const std::string& source) {
  Reader rd(source);
  const YAML::Node root = pipeline::loadDocument(text, source, rd);
  rd.checkKeys(root, "",
               {"name", "period_s", "duration_s", "seed", "origin_wgs84", "radars", "targets",
                "atmosphere"});

  Scenario sc;
  if (root["atmosphere"].IsDefined()) {
    const pipeline::AtmosphereSpec a = pipeline::readAtmosphere(rd, root["atmosphere"]);
    sc.atmosphere = a.value;
    sc.atmosphere_known = a.known;
  }
  sc.name = rd.text(rd.required(root, "", "name"), "name");
  sc.period_s = rd.positive(rd.required(root, "", "period_s"), "period_s");
  sc.duration_s = rd.positive(rd.required(root, "", "duration_s"), "duration_s");
  if (sc.duration_s < sc.period_s)
    rd.error(root["duration_s"], "duration_s",
             "must be >= period_s (" + rd.show(root["period_s"]) + "), got " +
                 rd.show(root["duration_s"]));
  if (root["seed"].IsDefined()) sc.seed = rd.seed(root["seed"], "seed");

  readRadars(rd, root, sc);
  std::vector<pipeline::SiteSpec*> placed;
  for (RadarSpec& r : sc.radars) placed.push_back(&r);
  const std::shared_ptr<const pipeline::GeodeticFrame> frame =
      pipeline::placeSites(rd, root, placed, sc.origin_wgs84);

  readTargets(rd, root, frame, sc);
  try {
    sc.validate();  // the value rules, shared with programmatic ones
  } catch (const InputError& e) {
    pipeline::rethrowAtLine(root, source, e);
  }
  return sc;
}

}  // namespace

Scenario parseScenario(const std::string& text, const std::string& source) {
  return parseDocument(text, source);
}

Scenario loadScenario(const std::string& path) {
  return parseScenario(pipeline::readDocumentFile(path, "scenario"), path);
}

namespace {

// Writes a scenario in the form parseScenario reads back to the same scenario.
class YamlWriter {
 public:
  YamlWriter() { out_.SetDoublePrecision(std::numeric_limits<double>::max_digits10); }

  std::string write(const Scenario& sc) {
    out_ << YAML::BeginMap;
    out_ << YAML::Key << "name" << YAML::Value << sc.name;
    out_ << YAML::Key << "period_s" << YAML::Value << sc.period_s;
    out_ << YAML::Key << "duration_s" << YAML::Value << sc.duration_s;
    out_ << YAML::Key << "seed" << YAML::Value << sc.seed;
    if (sc.origin_wgs84) {
      out_ << YAML::Key << "origin_wgs84" << YAML::Value;
      geodetic(*sc.origin_wgs84);
    }
    out_ << YAML::Key << "radars" << YAML::Value << YAML::BeginSeq;
    for (const RadarSpec& r : sc.radars) {
      out_ << YAML::BeginMap;
      sensor(r);
      extras(r);
      out_ << YAML::EndMap;
    }
    out_ << YAML::EndSeq;
    out_ << YAML::Key << "targets" << YAML::Value << YAML::BeginSeq;
    for (const TargetSpec& t : sc.targets) target(t);
    out_ << YAML::EndSeq << YAML::EndMap;
    return std::string(out_.c_str()) + "\n";
  }

 private:
  void vec(const Vec3& v) {
    out_ << YAML::Flow << YAML::BeginSeq << v[0] << v[1] << v[2] << YAML::EndSeq;
  }
  void polar(const Vec3& v) {
    out_ << YAML::Flow << YAML::BeginMap;
    for (int k = 0; k < kPolarDim; ++k) {
      const ComponentUnits u = componentUnits(ms_, k);
      out_ << YAML::Key << u.key << YAML::Value << v[k] * u.from_engine;
    }
    out_ << YAML::EndMap;
  }
  // A bias: its three components, and its range gain and time offset unless `unset` (what
  // reading the file back gives without the key).
  void bias(const BiasVec& v, double unset = 0.0, const std::string& suffix = "",
            double per = 1.0) {
    out_ << YAML::Flow << YAML::BeginMap;
    for (int k = 0; k < kBiasDim; ++k) {
      if (isOptionalComponent(k) && v[k] == unset) continue;
      const ComponentUnits u = componentUnits(ms_, k);
      out_ << YAML::Key << u.key + suffix << YAML::Value << v[k] * u.from_engine * per;
    }
    out_ << YAML::EndMap;
  }
  void geodetic(const pipeline::Geodetic& g) {
    out_ << YAML::Flow << YAML::BeginMap << YAML::Key << "lat_deg" << YAML::Value << g.lat_deg
         << YAML::Key << "lon_deg" << YAML::Value << g.lon_deg << YAML::Key << "height_m"
         << YAML::Value << g.height_m << YAML::EndMap;
  }

  // A radar's position, measures, accuracy, bias and coverage.
  void sensor(const RadarSpec& r) {
    out_ << YAML::Key << "id" << YAML::Value << r.id;
    if (r.wgs84) {
      out_ << YAML::Key << "position_wgs84" << YAML::Value;
      geodetic(*r.wgs84);
    } else {
      out_ << YAML::Key << "position_m" << YAML::Value;
      vec(r.position);
    }
    ms_ = r.measures;
    if (ms_ == Measures::kRangeAzimuthHeight)
      out_ << YAML::Key << "measures" << YAML::Value << YAML::Flow << YAML::BeginSeq << "range"
           << "azimuth"
           << "height" << YAML::EndSeq;
    if (r.estimate != defaultEstimate(ms_)) {
      out_ << YAML::Key << "estimate" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (int k = 0; k < kBiasDim; ++k)
        if (r.estimate[static_cast<std::size_t>(k)]) out_ << componentUnits(ms_, k).key;
      out_ << YAML::EndSeq;
    }
    if (r.refraction_k != 1.0) out_ << YAML::Key << "refraction_k" << YAML::Value << r.refraction_k;
    out_ << YAML::Key << "sigma" << YAML::Value;
    polar(r.sigma);
    out_ << YAML::Key << "bias" << YAML::Value;
    bias(r.bias);
    if (std::isfinite(r.max_range_m))
      out_ << YAML::Key << "max_range_m" << YAML::Value << r.max_range_m;
    if (r.min_elevation > -kPi / 2)
      out_ << YAML::Key << "min_elevation_deg" << YAML::Value << r.min_elevation * kRadToDeg;
    if (r.detection_probability < 1.0)
      out_ << YAML::Key << "detection_probability" << YAML::Value << r.detection_probability;
    if (r.period_s) out_ << YAML::Key << "period_s" << YAML::Value << *r.period_s;
    if (r.phase_s) out_ << YAML::Key << "phase_s" << YAML::Value << *r.phase_s;
    if (r.clutter_per_scan > 0.0)
      out_ << YAML::Key << "clutter_per_scan" << YAML::Value << r.clutter_per_scan;
    if (!r.silent.empty()) {
      out_ << YAML::Key << "silent" << YAML::Value << YAML::BeginSeq;
      for (const auto& [a, b] : r.silent)
        out_ << YAML::BeginMap << YAML::Key << "from_s" << YAML::Value << a << YAML::Key << "to_s"
             << YAML::Value << b << YAML::EndMap;
      out_ << YAML::EndSeq;
    }
  }

  // The rest of a radar: its prior, reference flag and SAC/SIC, then the simulator's survey
  // error, drift and change.
  void extras(const RadarSpec& r) {
    if (r.prior_sigma) {
      out_ << YAML::Key << "prior_sigma" << YAML::Value;
      bias(*r.prior_sigma, std::numeric_limits<double>::infinity());
    }
    if (r.prior_mean != BiasVec::Zero()) {
      out_ << YAML::Key << "prior_mean" << YAML::Value;
      bias(r.prior_mean);
    }
    if (r.reference) out_ << YAML::Key << "reference" << YAML::Value << true;
    if (r.sac_sic)
      out_ << YAML::Key << "sac_sic" << YAML::Value << YAML::Flow << YAML::BeginSeq
           << static_cast<int>(r.sac_sic->sac) << static_cast<int>(r.sac_sic->sic) << YAML::EndSeq;
    if (r.survey_error != Vec3::Zero()) {
      out_ << YAML::Key << "survey_error_m" << YAML::Value;
      vec(r.survey_error);
    }
    if (r.bias_drift != BiasVec::Zero()) {
      out_ << YAML::Key << "bias_drift" << YAML::Value;
      bias(r.bias_drift, 0.0, "_per_h", 3600.0);
    }
    if (r.bias_change) {
      out_ << YAML::Key << "bias_change" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
           << "time_s" << YAML::Value << r.bias_change->time_s;
      for (int k = 0; k < kBiasDim; ++k) {
        if (isOptionalComponent(k) && r.bias_change->bias[k] == 0.0) continue;
        const ComponentUnits u = componentUnits(ms_, k);
        out_ << YAML::Key << u.key << YAML::Value << r.bias_change->bias[k] * u.from_engine;
      }
      out_ << YAML::EndMap;
    }
  }

  void target(const TargetSpec& t) {
    out_ << YAML::BeginMap << YAML::Key << "id" << YAML::Value << t.id;
    if (t.great_circle) {
      out_ << YAML::Key << "position_wgs84" << YAML::Value;
      geodetic(t.great_circle->start);
      out_ << YAML::Key << "speed_kmh" << YAML::Value << t.great_circle->speed_mps * 3.6;
      out_ << YAML::Key << "course_deg" << YAML::Value << t.great_circle->course_deg;
    } else {
      out_ << YAML::Key << "position_m" << YAML::Value;
      vec(t.position);
      out_ << YAML::Key << "velocity_mps" << YAML::Value;
      vec(t.velocity);
    }
    if (t.reference_sigma_m > 0.0)
      out_ << YAML::Key << "reference" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
           << "sigma_m" << YAML::Value << t.reference_sigma_m << YAML::EndMap;
    if (!t.turns.empty()) {
      out_ << YAML::Key << "turns" << YAML::Value << YAML::BeginSeq;
      for (const Turn& tr : t.turns)
        out_ << YAML::Flow << YAML::BeginMap << YAML::Key << "from_s" << YAML::Value << tr.from_s
             << YAML::Key << "to_s" << YAML::Value << tr.to_s << YAML::Key << "rate_deg_s"
             << YAML::Value << tr.rate * kRadToDeg << YAML::EndMap;
      out_ << YAML::EndSeq;
    }
    if (t.random_acceleration_mps2 > 0.0)
      out_ << YAML::Key << "random_acceleration_mps2" << YAML::Value << t.random_acceleration_mps2;
    out_ << YAML::EndMap;
  }

  YAML::Emitter out_;
  Measures ms_ = Measures::kRangeAzimuthElevation;  // of the radar being written
};

}  // namespace

std::string toYaml(const Scenario& sc) { return YamlWriter().write(sc); }

}  // namespace radreg::sim
