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

namespace radreg::sim {
namespace {

// Walks the YAML tree keeping the path of the current field, so that every error names it.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void error(const YAML::Node& node, const std::string& field,
                          const std::string& what) const {
    std::ostringstream os;
    os << source_;
    if (node.IsDefined() && !node.IsNull() && node.Mark().line >= 0)
      os << ":" << node.Mark().line + 1;
    os << ": " << field << ": " << what;
    throw InputError(field, os.str(), InputError::Verbatim{});
  }

  static std::string show(const YAML::Node& node) {
    if (!node.IsDefined()) return "(missing)";
    if (node.IsNull()) return "null";
    if (node.IsScalar()) return "'" + node.Scalar() + "'";
    std::ostringstream os;
    os << YAML::Dump(node);
    std::string s = os.str();
    for (char& c : s)
      if (c == '\n') c = ' ';
    return s;
  }

  void checkKeys(const YAML::Node& map, const std::string& field,
                 std::initializer_list<const char*> allowed) const {
    if (!map.IsMap()) error(map, field, "must be a mapping, got " + show(map));
    for (const auto& kv : map) {
      const std::string key = kv.first.Scalar();  // scalar: checkTree ran first
      bool ok = false;
      for (const char* a : allowed) ok = ok || key == a;
      if (!ok) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        error(kv.first, join(field, key), "unknown key '" + key + "' (allowed: " + list + ")");
      }
    }
  }

  void checkKeys(const YAML::Node& map, const std::string& field,
                 const std::vector<std::string>& allowed) const {
    if (!map.IsMap()) error(map, field, "must be a mapping, got " + show(map));
    for (const auto& kv : map) {
      const std::string key = kv.first.Scalar();
      if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      error(kv.first, join(field, key), "unknown key '" + key + "' (allowed: " + list + ")");
    }
  }

  /// The first N components (report or bias, kPolarDim or kBiasDim) of a radar that measures
  /// `m` under their keys (with `suffix`), in the engine's units divided by `per`; missing ones
  /// are `base`'s, or an error where `required`.
  template <int N>
  Eigen::Matrix<double, N, 1> componentsOf(const YAML::Node& map, const std::string& field,
                                           Measures m, const std::array<bool, N>& required,
                                           bool positive_only,
                                           const Eigen::Matrix<double, N, 1>& base,
                                           const std::string& suffix, double per) const {
    std::vector<std::string> keys;
    for (int k = 0; k < N; ++k) keys.push_back(componentUnits(m, k).key + suffix);
    checkKeys(map, field, keys);
    Eigen::Matrix<double, N, 1> v = base;
    for (int k = 0; k < N; ++k) {
      const auto i = static_cast<std::size_t>(k);
      const std::string fk = join(field, keys[i]);
      const YAML::Node n = required[i] ? this->required(map, field, keys[i].c_str()) : map[keys[i]];
      if (!n.IsDefined()) continue;
      v[k] =
          (positive_only ? positive(n, fk) : number(n, fk)) * componentUnits(m, k).to_engine / per;
    }
    return v;
  }

  /// A report's three components (a sigma), each required or none.
  Vec3 components(const YAML::Node& map, const std::string& field, Measures m, bool required,
                  bool positive_only) const {
    return componentsOf<kPolarDim>(map, field, m, {required, required, required}, positive_only,
                                   Vec3::Zero(), "", 1.0);
  }

  /// A bias's components (with range_gain and time_offset_s); a range gain is checked to be
  /// inside (-kMaxRangeGain, kMaxRangeGain) and a time offset inside (-kMaxTimeOffsetS,
  /// kMaxTimeOffsetS) unless it is a rate (`suffix`) or a sigma.
  BiasVec biasComponents(const YAML::Node& map, const std::string& field, Measures m,
                         const BiasMask& required, bool positive_only,
                         const BiasVec& base = BiasVec::Zero(), const std::string& suffix = "",
                         double per = 1.0) const {
    const BiasVec v =
        componentsOf<kBiasDim>(map, field, m, required, positive_only, base, suffix, per);
    const std::string key = componentUnits(m, kRangeGain).key;
    if (suffix.empty() && !positive_only && map[key].IsDefined() &&
        !(std::abs(v[kRangeGain]) < kMaxRangeGain))
      error(map[key], join(field, key),
            "must be a range gain inside (-0.1, 0.1), got " + show(map[key]));
    const std::string tkey = componentUnits(m, kTimeOffset).key;
    if (suffix.empty() && !positive_only && map[tkey].IsDefined() &&
        !(std::abs(v[kTimeOffset]) < kMaxTimeOffsetS))
      error(map[tkey], join(field, tkey),
            "must be a time offset inside (-10, 10) s, got " + show(map[tkey]));
    return v;
  }

  static std::string join(const std::string& field, const std::string& key) {
    return field.empty() ? key : field + "." + key;
  }

  YAML::Node required(const YAML::Node& map, const std::string& field, const char* key) const {
    YAML::Node n = map[key];
    if (!n.IsDefined() || n.IsNull()) error(map, join(field, key), "is required");
    return n;
  }

  double number(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar()) error(node, field, "must be a number, got " + show(node));
    // A quoted scalar ("50") is text in YAML and JSON alike, whatever it spells.
    if (node.Tag() == "!")
      error(node, field, "must be a number, not text in quotes, got " + show(node));
    double v = 0.0;
    if (!YAML::convert<double>::decode(node, v))
      error(node, field, "must be a number, got " + show(node));
    if (!std::isfinite(v)) error(node, field, "must be finite, got " + show(node));
    return v;
  }

  double positive(const YAML::Node& node, const std::string& field) const {
    const double v = number(node, field);
    if (!(v > 0.0)) error(node, field, "must be > 0, got " + show(node));
    return v;
  }

  std::string text(const YAML::Node& node, const std::string& field) const {
    if (!node.IsScalar() || node.Scalar().empty())
      error(node, field, "must be a non-empty string, got " + show(node));
    return node.Scalar();
  }

  Vec3 vec3(const YAML::Node& node, const std::string& field) const {
    if (!node.IsSequence() || node.size() != 3)
      error(node, field, "must be a list of 3 numbers, got " + show(node));
    Vec3 v;
    for (int i = 0; i < 3; ++i) v[i] = number(node[i], field + "[" + std::to_string(i) + "]");
    return v;
  }

  /// {lat_deg, lon_deg, height_m}, each in its range (Geodetic::validate).
  pipeline::Geodetic geodetic(const YAML::Node& node, const std::string& field) const {
    checkKeys(node, field, {"lat_deg", "lon_deg", "height_m"});
    pipeline::Geodetic g;
    g.lat_deg = number(required(node, field, "lat_deg"), field + ".lat_deg");
    g.lon_deg = number(required(node, field, "lon_deg"), field + ".lon_deg");
    g.height_m = number(required(node, field, "height_m"), field + ".height_m");
    try {
      g.validate(field);
    } catch (const InputError& e) {
      const std::string key = e.field().substr(field.size() + 1);
      error(node[key], e.field(), std::string(e.what()).substr(e.field().size() + 2));
    }
    return g;
  }

  std::uint64_t seed(const YAML::Node& node, const std::string& field) const {
    const double v = number(node, field);
    if (v < 0.0 || v != std::floor(v) || v > 9007199254740992.0)
      error(node, field, "must be a whole number >= 0, got " + show(node));
    return static_cast<std::uint64_t>(v);
  }

  // Every mapping key of the document is a plain scalar and unique (yaml-cpp keeps both
  // entries of a duplicate key and returns the first). One pass, linear in the document.
  // Aliases make the tree a graph: a node may hold itself, and a few lines of aliases may
  // expand a billion times. Depth and visits are bounded, so both are errors, not a hang.
  static constexpr int kMaxDepth = 32;
  // Without aliases a document has fewer values than bytes; 1e6 covers any small file.
  std::size_t max_visits_ = 1'000'000;
  void checkTree(const YAML::Node& node, const std::string& field, int depth = 0) const {
    if (depth > kMaxDepth)
      error(YAML::Node(), field,
            "is nested deeper than " + std::to_string(kMaxDepth) +
                " levels (or an alias refers to itself)");
    if (++visits_ > max_visits_)
      error(YAML::Node(), field,
            "the document holds more than " + std::to_string(max_visits_) +
                " values once its aliases are expanded");
    if (node.IsMap()) {
      std::unordered_set<std::string> keys;
      for (const auto& kv : node) {
        if (!kv.first.IsScalar())
          error(kv.first, field.empty() ? "(key)" : field + ".(key)",
                std::string("a mapping key must be a plain name, got a ") +
                    (kv.first.IsSequence() ? "list"
                     : kv.first.IsMap()    ? "mapping"
                                           : "null"));
        const std::string& key = kv.first.Scalar();
        if (!keys.insert(key).second)
          error(kv.first, join(field, key), "duplicate key '" + key + "'");
        checkTree(kv.second, join(field, key), depth + 1);
      }
    } else if (node.IsSequence()) {
      for (std::size_t i = 0; i < node.size(); ++i)
        checkTree(node[i], field + "[" + std::to_string(i) + "]", depth + 1);
    }
  }

  // The deepest node of `root` along a field path such as "radars[2].bias.azimuth_deg", for
  // the line of an error found after parsing (Scenario::validate names fields, not lines).
  static YAML::Node resolve(const YAML::Node& root, const std::string& field) {
    YAML::Node cur = root;
    std::size_t i = 0;
    while (i < field.size()) {
      if (field[i] == '.') {
        ++i;
        continue;
      }
      YAML::Node next;
      if (field[i] == '[') {
        const std::size_t end = field.find(']', i);
        if (end == std::string::npos || !cur.IsSequence()) break;
        const std::size_t k = std::stoul(field.substr(i + 1, end - i - 1));
        if (k >= cur.size()) break;
        next.reset(cur[k]);
        i = end + 1;
      } else {
        const std::size_t end = field.find_first_of(".[", i);
        const std::string key = field.substr(i, end == std::string::npos ? end : end - i);
        if (!cur.IsMap()) break;
        // The key itself, else the key with its unit ("sigma.range" is "sigma.range_m").
        // (A default YAML::Node counts as defined, hence the flags.)
        YAML::Node found, with_unit;
        bool has = false, has_unit = false;
        for (const auto& kv : cur) {
          if (kv.first.Scalar() == key) {
            found.reset(kv.second);
            has = true;
          }
          if (!has_unit && kv.first.Scalar().rfind(key + "_", 0) == 0) {
            with_unit.reset(kv.second);
            has_unit = true;
          }
        }
        if (!has && !has_unit) break;
        next.reset(has ? found : with_unit);
        i = end == std::string::npos ? field.size() : end;
      }
      cur.reset(next);
    }
    return cur;
  }

  const std::string& source() const { return source_; }

 public:
  void limitVisits(std::size_t text_bytes) {
    max_visits_ = std::max<std::size_t>(1'000'000, text_bytes);
  }

 private:
  std::string source_;
  mutable std::size_t visits_ = 0;
};

// Counts a stream's documents and notes where the second one starts; builds nothing.
class DocumentCounter : public YAML::EventHandler {
 public:
  int documents = 0;
  int second_line = 0;  // 1-based
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents == 2) second_line = mark.line + 1;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// The number of documents in `text`, counting no further than 2. yaml-cpp 0.7's LoadAll loops
// forever (allocating a null document per turn) when a token it cannot place, such as a ','
// at flow level 0, follows a document: the parser reports a new document on every call
// without consuming anything (jbeder/yaml-cpp#1040, fixed upstream by #1319; every hang
// fuzz_scenario found). Asking for at most two documents bounds that loop, and a stray
// token then shows as the second document it is.
int countDocuments(const std::string& text, int& second_line) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DocumentCounter counter;
  while (counter.documents < 2 && parser.HandleNextDocument(counter)) {
  }
  second_line = counter.second_line;
  return counter.documents;
}

}  // namespace

namespace {

// A scenario, or with `sites` a sites file: the radars alone (a scenario is one as well; its
// name, times and targets are then optional and its biases unused).
Scenario parseDocument(const std::string& text, const std::string& source, bool sites) {
  Reader rd(source);
  if (text.size() > kMaxScenarioBytes)
    throw InputError("(file)",
                     source + ": is " + std::to_string(text.size()) +
                         " bytes; a scenario file may have at most " +
                         std::to_string(kMaxScenarioBytes),
                     InputError::Verbatim{});
  // YAML is UTF-8 text with no control characters but tab and line breaks, and a scenario needs
  // no directives; yaml-cpp has looped forever on all three (fuzz_scenario): refused here.
  {
    int line = 1;
    for (std::size_t i = 0; i < text.size(); ++i) {
      const auto c = static_cast<unsigned char>(text[i]);
      if (c == '\n') ++line;
      if ((c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f)
        throw InputError("(file)",
                         source + ":" + std::to_string(line) +
                             ": not valid YAML/JSON: a control character (code " +
                             std::to_string(c) + ")",
                         InputError::Verbatim{});
      if (c >= 0x80) {  // a UTF-8 sequence: lead byte, then 1-3 continuation bytes
        const int more = c >= 0xc2 && c <= 0xdf   ? 1
                         : c >= 0xe0 && c <= 0xef ? 2
                         : c >= 0xf0 && c <= 0xf4 ? 3
                                                  : -1;
        bool ok = more > 0 && i + static_cast<std::size_t>(more) < text.size() + 1;
        for (int k = 1; ok && k <= more; ++k)
          ok = i + static_cast<std::size_t>(k) < text.size() &&
               (static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]) & 0xc0) == 0x80;
        if (!ok)
          throw InputError("(file)",
                           source + ":" + std::to_string(line) +
                               ": not valid YAML/JSON: not UTF-8 text (byte " + std::to_string(c) +
                               ")",
                           InputError::Verbatim{});
        i += static_cast<std::size_t>(more);
        continue;
      }
      if (c == '%' && (i == 0 || text[i - 1] == '\n'))
        throw InputError("(file)",
                         source + ":" + std::to_string(line) +
                             ": a YAML directive ('%' at the start of a line); a scenario has none",
                         InputError::Verbatim{});
    }
  }
  YAML::Node root;
  try {
    int second_line = 0;
    if (countDocuments(text, second_line) > 1)
      throw InputError("(file)",
                       source + ":" + std::to_string(second_line) +
                           ": holds more than one document (a second YAML document, text after "
                           "the JSON value, or a stray ','); a scenario is one document",
                       InputError::Verbatim{});
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(
        "(file)",
        source + ":" + std::to_string(e.mark.line + 1) + ": not valid YAML/JSON: " + e.msg,
        InputError::Verbatim{});
  }
  if (!root.IsDefined() || root.IsNull()) rd.error(root, "(file)", "is empty");
  rd.limitVisits(text.size());
  rd.checkTree(root, "");
  rd.checkKeys(root, "",
               {"name", "period_s", "duration_s", "seed", "origin_wgs84", "radars", "targets"});

  Scenario sc;
  if (sites && !root.IsMap()) rd.error(root, "(file)", "must be a mapping with a radars list");
  const bool timed = !sites || root["period_s"].IsDefined() || root["duration_s"].IsDefined();
  sc.name = sites && !root["name"].IsDefined() ? std::string("sites")
                                               : rd.text(rd.required(root, "", "name"), "name");
  if (timed) {
    sc.period_s = rd.positive(rd.required(root, "", "period_s"), "period_s");
    sc.duration_s = rd.positive(rd.required(root, "", "duration_s"), "duration_s");
  } else {
    sc.period_s = sc.duration_s = 1.0;
  }
  if (sc.duration_s < sc.period_s)
    rd.error(root["duration_s"], "duration_s",
             "must be >= period_s (" + rd.show(root["period_s"]) + "), got " +
                 rd.show(root["duration_s"]));
  if (root["seed"].IsDefined()) sc.seed = rd.seed(root["seed"], "seed");

  std::unordered_set<std::string> radar_ids, target_ids;
  const YAML::Node radars = rd.required(root, "", "radars");
  if (!radars.IsSequence() || radars.size() == 0)
    rd.error(radars, "radars", "must be a non-empty list, got " + rd.show(radars));
  for (std::size_t i = 0; i < radars.size(); ++i) {
    const std::string f = "radars[" + std::to_string(i) + "]";
    const YAML::Node r = radars[i];
    rd.checkKeys(r, f,
                 {"id",
                  "position_m",
                  "position_wgs84",
                  "measures",
                  "estimate",
                  "refraction_k",
                  "sigma",
                  "bias",
                  "max_range_m",
                  "min_elevation_deg",
                  "detection_probability",
                  "prior_sigma",
                  "prior_mean",
                  "reference",
                  "survey_error_m",
                  "sac_sic",
                  "bias_change",
                  "bias_drift",
                  "period_s",
                  "phase_s",
                  "clutter_per_scan",
                  "silent"});
    RadarSpec spec;
    spec.id = rd.text(rd.required(r, f, "id"), f + ".id");
    if (!radar_ids.insert(spec.id).second)
      rd.error(r["id"], f + ".id", "duplicate id '" + spec.id + "'");
    if (r["position_m"].IsDefined() == r["position_wgs84"].IsDefined())
      rd.error(r, f, "needs one of position_m and position_wgs84");
    if (r["position_m"].IsDefined())
      spec.position = rd.vec3(r["position_m"], f + ".position_m");
    else
      spec.wgs84 = rd.geodetic(r["position_wgs84"], f + ".position_wgs84");
    if (i > 0 && spec.wgs84.has_value() != sc.radars[0].wgs84.has_value())
      rd.error(r, f,
               "every radar is given by position_wgs84, or every one by position_m (radars[0] "
               "is given by " +
                   std::string(sc.radars[0].wgs84 ? "position_wgs84" : "position_m") + ")");
    if (r["measures"].IsDefined()) {
      const YAML::Node n = r["measures"];
      const std::string fm = f + ".measures";
      auto is = [&](const char* a, const char* b, const char* c) {
        return n.IsSequence() && n.size() == 3 && n[0].IsScalar() && n[0].Scalar() == a &&
               n[1].IsScalar() && n[1].Scalar() == b && n[2].IsScalar() && n[2].Scalar() == c;
      };
      if (is("range", "azimuth", "height"))
        spec.measures = Measures::kRangeAzimuthHeight;
      else if (!is("range", "azimuth", "elevation"))
        rd.error(
            n, fm,
            "must be [range, azimuth, elevation] or [range, azimuth, height], got " + rd.show(n));
    }
    if (r["refraction_k"].IsDefined()) {
      spec.refraction_k = rd.positive(r["refraction_k"], f + ".refraction_k");
      if (!spec.wgs84)
        rd.error(r["refraction_k"], f + ".refraction_k",
                 "needs a curved earth: a radar given by position_wgs84");
    }
    const Measures ms = spec.measures;
    spec.sigma = rd.components(rd.required(r, f, "sigma"), f + ".sigma", ms, true, true);
    if (r["bias"].IsDefined()) spec.bias = rd.biasComponents(r["bias"], f + ".bias", ms, {}, false);
    // A radar that measures height estimates no height bias unless asked: without references
    // only the differences of heights are seen (docs/model.md sec. 17).
    spec.estimate = defaultEstimate(ms);
    if (r["estimate"].IsDefined()) {
      const YAML::Node n = r["estimate"];
      const std::string fe = f + ".estimate";
      if (!n.IsSequence()) rd.error(n, fe, "must be a list of bias components, got " + rd.show(n));
      spec.estimate = {};
      for (std::size_t k = 0; k < n.size(); ++k) {
        const std::string fk = fe + "[" + std::to_string(k) + "]";
        const std::string key = rd.text(n[k], fk);
        int c = -1;
        for (int j = 0; j < kBiasDim; ++j)
          if (key == componentUnits(ms, j).key) c = j;
        if (c < 0) {
          rd.error(n[k], fk,
                   "must be one of range_m, azimuth_deg, " + componentUnits(ms, kElevation).key +
                       ", range_gain, time_offset_s, got '" + key + "'");
        }
        if (spec.estimate[static_cast<std::size_t>(c)])
          rd.error(n[k], fk, "lists '" + key + "' twice");
        spec.estimate[static_cast<std::size_t>(c)] = true;
      }
    }
    if (r["max_range_m"].IsDefined())
      spec.max_range_m = rd.positive(r["max_range_m"], f + ".max_range_m");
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
    if (r["reference"].IsDefined()) {
      const YAML::Node n = r["reference"];
      bool v = false;
      if (!n.IsScalar() || !YAML::convert<bool>::decode(n, v))
        rd.error(n, f + ".reference", "must be true or false, got " + rd.show(n));
      spec.reference = v;
    }
    if (r["prior_sigma"].IsDefined()) {
      const YAML::Node p = r["prior_sigma"];
      const std::string fp = f + ".prior_sigma";
      if (spec.reference)
        rd.error(p, fp,
                 "radar '" + spec.id +
                     "' is a reference (known to be bias-free) and cannot also have a "
                     "prior_sigma: give one or the other");
      // Every estimated component needs its prior; a range gain or time offset that is not
      // estimated may go without (nothing known of it: an infinite sigma).
      BiasMask need{true, true, true, spec.estimate[kRangeGain], spec.estimate[kTimeOffset]};
      BiasVec none = BiasVec::Zero();
      none[kRangeGain] = none[kTimeOffset] = std::numeric_limits<double>::infinity();
      spec.prior_sigma = rd.biasComponents(p, fp, ms, need, true, none);
    }
    if (r["prior_mean"].IsDefined()) {
      const YAML::Node m = r["prior_mean"];
      const std::string fm = f + ".prior_mean";
      if (!spec.prior_sigma) rd.error(m, fm, "needs prior_sigma (how well the mean is known)");
      spec.prior_mean = rd.biasComponents(m, fm, ms, {}, false);
    }
    if (r["sac_sic"].IsDefined()) {
      const YAML::Node n = r["sac_sic"];
      if (!n.IsSequence() || n.size() != 2)
        rd.error(n, f + ".sac_sic", "must be [SAC, SIC], got " + rd.show(n));
      int v[2];
      for (int k = 0; k < 2; ++k) {
        const std::string fk = f + ".sac_sic[" + std::to_string(k) + "]";
        const double x = rd.number(n[k], fk);
        if (!(x >= 0.0 && x <= 255.0 && x == std::floor(x)))
          rd.error(n[k], fk, "must be a whole number 0 .. 255, got " + rd.show(n[k]));
        v[k] = static_cast<int>(x);
      }
      for (std::size_t j = 0; j < sc.radars.size(); ++j)
        if (sc.radars[j].sac_sic && sc.radars[j].sac_sic->sac == v[0] &&
            sc.radars[j].sac_sic->sic == v[1])
          rd.error(n, f + ".sac_sic", "radars[" + std::to_string(j) + "] has it too");
      spec.sac_sic =
          pipeline::AsterixSource{static_cast<std::uint8_t>(v[0]), static_cast<std::uint8_t>(v[1])};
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
    sc.radars.push_back(spec);
  }
  if (root["origin_wgs84"].IsDefined()) {
    if (!sc.radars[0].wgs84)
      rd.error(root["origin_wgs84"], "origin_wgs84", "needs radars given by position_wgs84");
    sc.origin_wgs84 = rd.geodetic(root["origin_wgs84"], "origin_wgs84");
  }
  std::shared_ptr<const pipeline::GeodeticFrame> frame;
  if (sc.radars[0].wgs84) {  // the sites in the frame tangent at the origin
    frame = std::make_shared<const pipeline::GeodeticFrame>(sc.origin_wgs84 ? *sc.origin_wgs84
                                                                            : *sc.radars[0].wgs84);
    for (RadarSpec& r : sc.radars) {
      r.position = frame->position(*r.wgs84);
      r.axes = frame->axes(*r.wgs84);
      r.datum = pipeline::heightDatum(*r.wgs84);
    }
  }

  const YAML::Node targets = sites && !root["targets"].IsDefined()
                                 ? YAML::Node(YAML::NodeType::Sequence)
                                 : rd.required(root, "", "targets");
  if (!targets.IsSequence() || (targets.size() == 0 && !(sites && !root["targets"].IsDefined())))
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
  try {
    sc.validate(/*require_targets=*/!sites);  // the value rules, shared with programmatic ones
  } catch (const InputError& e) {
    const YAML::Node at = Reader::resolve(root, e.field());
    std::string where = source;
    if (at.IsDefined() && at.Mark().line >= 0) where += ":" + std::to_string(at.Mark().line + 1);
    throw InputError(e.field(), where + ": " + e.what(), InputError::Verbatim{});
  }
  return sc;
}

}  // namespace

namespace {

// A JSON document (its first character a brace) is held to JSON: a comma before a closing
// bracket, which YAML's flow style lets pass, is refused with its line.
void checkJsonCommas(const std::string& text, const std::string& source) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos || text[first] != '{') return;
  bool in_string = false, escaped = false;
  std::size_t line = 1, comma_line = 0;
  bool comma = false;
  for (const char c : text) {
    if (c == '\n') ++line;
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') continue;
    if ((c == '}' || c == ']') && comma)
      throw InputError("(file)",
                       source + ":" + std::to_string(comma_line) +
                           ": a comma before a closing bracket is not JSON",
                       InputError::Verbatim{});
    comma = c == ',';
    if (comma) comma_line = line;
    if (c == '"') in_string = true;
  }
}

}  // namespace

Scenario parseScenario(const std::string& text, const std::string& source) {
  checkJsonCommas(text, source);
  return parseDocument(text, source, false);
}

Scenario parseSites(const std::string& text, const std::string& source) {
  checkJsonCommas(text, source);
  return parseDocument(text, source, true);
}

namespace {

std::string readInputFile(const std::string& path, const char* what) {
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(st))
    throw InputError("(file)", path + ": is a folder, not a " + what + " file",
                     InputError::Verbatim{});
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st))
    throw InputError("(file)", path + ": is not a regular file", InputError::Verbatim{});
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError("(file)", path + ": cannot open the " + std::string(what) + " file",
                     InputError::Verbatim{});
  if (std::filesystem::file_size(path, ec) > kMaxScenarioBytes && !ec)
    throw InputError("(file)",
                     path + ": is larger than " + std::to_string(kMaxScenarioBytes) +
                         " bytes, the most a " + what + " file may have",
                     InputError::Verbatim{});
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

Scenario loadScenario(const std::string& path) {
  return parseScenario(readInputFile(path, "scenario"), path);
}

Scenario loadSites(const std::string& path) {
  return parseSites(readInputFile(path, "sites"), path);
}

std::string toYaml(const Scenario& sc) {
  YAML::Emitter out;
  out.SetDoublePrecision(std::numeric_limits<double>::max_digits10);
  out << YAML::BeginMap;
  out << YAML::Key << "name" << YAML::Value << sc.name;
  out << YAML::Key << "period_s" << YAML::Value << sc.period_s;
  out << YAML::Key << "duration_s" << YAML::Value << sc.duration_s;
  out << YAML::Key << "seed" << YAML::Value << sc.seed;
  auto vec = [&](const Vec3& v) {
    out << YAML::Flow << YAML::BeginSeq << v[0] << v[1] << v[2] << YAML::EndSeq;
  };
  Measures ms = Measures::kRangeAzimuthElevation;  // of the radar being written
  auto polar = [&](const Vec3& v, const std::string& suffix = "", double per = 1.0) {
    out << YAML::Flow << YAML::BeginMap;
    for (int k = 0; k < kPolarDim; ++k) {
      const ComponentUnits u = componentUnits(ms, k);
      out << YAML::Key << u.key + suffix << YAML::Value << v[k] * u.from_engine * per;
    }
    out << YAML::EndMap;
  };
  // A bias: its three components, and its range gain and time offset unless `unset` (what
  // reading the file back gives without the key).
  auto bias = [&](const BiasVec& v, double unset = 0.0, const std::string& suffix = "",
                  double per = 1.0) {
    out << YAML::Flow << YAML::BeginMap;
    for (int k = 0; k < kBiasDim; ++k) {
      if (isOptionalComponent(k) && v[k] == unset) continue;
      const ComponentUnits u = componentUnits(ms, k);
      out << YAML::Key << u.key + suffix << YAML::Value << v[k] * u.from_engine * per;
    }
    out << YAML::EndMap;
  };
  auto geodetic = [&](const pipeline::Geodetic& g) {
    out << YAML::Flow << YAML::BeginMap << YAML::Key << "lat_deg" << YAML::Value << g.lat_deg
        << YAML::Key << "lon_deg" << YAML::Value << g.lon_deg << YAML::Key << "height_m"
        << YAML::Value << g.height_m << YAML::EndMap;
  };
  if (sc.origin_wgs84) {
    out << YAML::Key << "origin_wgs84" << YAML::Value;
    geodetic(*sc.origin_wgs84);
  }
  out << YAML::Key << "radars" << YAML::Value << YAML::BeginSeq;
  for (const RadarSpec& r : sc.radars) {
    out << YAML::BeginMap << YAML::Key << "id" << YAML::Value << r.id;
    if (r.wgs84) {
      out << YAML::Key << "position_wgs84" << YAML::Value;
      geodetic(*r.wgs84);
    } else {
      out << YAML::Key << "position_m" << YAML::Value;
      vec(r.position);
    }
    ms = r.measures;
    if (ms == Measures::kRangeAzimuthHeight)
      out << YAML::Key << "measures" << YAML::Value << YAML::Flow << YAML::BeginSeq << "range"
          << "azimuth"
          << "height" << YAML::EndSeq;
    if (r.estimate != defaultEstimate(ms)) {
      out << YAML::Key << "estimate" << YAML::Value << YAML::Flow << YAML::BeginSeq;
      for (int k = 0; k < kBiasDim; ++k)
        if (r.estimate[static_cast<std::size_t>(k)]) out << componentUnits(ms, k).key;
      out << YAML::EndSeq;
    }
    if (r.refraction_k != 1.0) out << YAML::Key << "refraction_k" << YAML::Value << r.refraction_k;
    out << YAML::Key << "sigma" << YAML::Value;
    polar(r.sigma);
    out << YAML::Key << "bias" << YAML::Value;
    bias(r.bias);
    if (std::isfinite(r.max_range_m))
      out << YAML::Key << "max_range_m" << YAML::Value << r.max_range_m;
    if (r.min_elevation > -kPi / 2)
      out << YAML::Key << "min_elevation_deg" << YAML::Value << r.min_elevation * kRadToDeg;
    if (r.detection_probability < 1.0)
      out << YAML::Key << "detection_probability" << YAML::Value << r.detection_probability;
    if (r.period_s) out << YAML::Key << "period_s" << YAML::Value << *r.period_s;
    if (r.phase_s) out << YAML::Key << "phase_s" << YAML::Value << *r.phase_s;
    if (r.clutter_per_scan > 0.0)
      out << YAML::Key << "clutter_per_scan" << YAML::Value << r.clutter_per_scan;
    if (!r.silent.empty()) {
      out << YAML::Key << "silent" << YAML::Value << YAML::BeginSeq;
      for (const auto& [a, b] : r.silent)
        out << YAML::BeginMap << YAML::Key << "from_s" << YAML::Value << a << YAML::Key << "to_s"
            << YAML::Value << b << YAML::EndMap;
      out << YAML::EndSeq;
    }
    if (r.prior_sigma) {
      out << YAML::Key << "prior_sigma" << YAML::Value;
      bias(*r.prior_sigma, std::numeric_limits<double>::infinity());
    }
    if (r.prior_mean != BiasVec::Zero()) {
      out << YAML::Key << "prior_mean" << YAML::Value;
      bias(r.prior_mean);
    }
    if (r.reference) out << YAML::Key << "reference" << YAML::Value << true;
    if (r.sac_sic)
      out << YAML::Key << "sac_sic" << YAML::Value << YAML::Flow << YAML::BeginSeq
          << static_cast<int>(r.sac_sic->sac) << static_cast<int>(r.sac_sic->sic) << YAML::EndSeq;
    if (r.survey_error != Vec3::Zero()) {
      out << YAML::Key << "survey_error_m" << YAML::Value;
      vec(r.survey_error);
    }
    if (r.bias_drift != BiasVec::Zero()) {
      out << YAML::Key << "bias_drift" << YAML::Value;
      bias(r.bias_drift, 0.0, "_per_h", 3600.0);
    }
    if (r.bias_change) {
      out << YAML::Key << "bias_change" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
          << "time_s" << YAML::Value << r.bias_change->time_s;
      for (int k = 0; k < kBiasDim; ++k) {
        if (isOptionalComponent(k) && r.bias_change->bias[k] == 0.0) continue;
        const ComponentUnits u = componentUnits(ms, k);
        out << YAML::Key << u.key << YAML::Value << r.bias_change->bias[k] * u.from_engine;
      }
      out << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "targets" << YAML::Value << YAML::BeginSeq;
  for (const TargetSpec& t : sc.targets) {
    out << YAML::BeginMap << YAML::Key << "id" << YAML::Value << t.id;
    if (t.great_circle) {
      out << YAML::Key << "position_wgs84" << YAML::Value;
      geodetic(t.great_circle->start);
      out << YAML::Key << "speed_kmh" << YAML::Value << t.great_circle->speed_mps * 3.6;
      out << YAML::Key << "course_deg" << YAML::Value << t.great_circle->course_deg;
    } else {
      out << YAML::Key << "position_m" << YAML::Value;
      vec(t.position);
      out << YAML::Key << "velocity_mps" << YAML::Value;
      vec(t.velocity);
    }
    if (t.reference_sigma_m > 0.0)
      out << YAML::Key << "reference" << YAML::Value << YAML::Flow << YAML::BeginMap << YAML::Key
          << "sigma_m" << YAML::Value << t.reference_sigma_m << YAML::EndMap;
    if (!t.turns.empty()) {
      out << YAML::Key << "turns" << YAML::Value << YAML::BeginSeq;
      for (const Turn& tr : t.turns)
        out << YAML::Flow << YAML::BeginMap << YAML::Key << "from_s" << YAML::Value << tr.from_s
            << YAML::Key << "to_s" << YAML::Value << tr.to_s << YAML::Key << "rate_deg_s"
            << YAML::Value << tr.rate * kRadToDeg << YAML::EndMap;
      out << YAML::EndSeq;
    }
    if (t.random_acceleration_mps2 > 0.0)
      out << YAML::Key << "random_acceleration_mps2" << YAML::Value << t.random_acceleration_mps2;
    out << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace radreg::sim
