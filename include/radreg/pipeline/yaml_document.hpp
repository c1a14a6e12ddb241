// YAML and JSON documents (scenario and sites files) as radreg reads them: the text is checked
// before yaml-cpp sees it (UTF-8, no control characters or directives, one document, JSON held
// to JSON), every key is unique and plain, aliases are bounded, and every error names the file,
// the line and the field ("<file>:<line>: <field>: <what>").
#pragma once

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <unordered_set>
#include <vector>

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/pipeline/geodesy.hpp"
#include "radreg/pipeline/sites.hpp"

namespace radreg::pipeline {

// Walks the YAML tree keeping the path of the current field, so that every error names it.
class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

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
  Geodetic geodetic(const YAML::Node& node, const std::string& field) const {
    checkKeys(node, field, {"lat_deg", "lon_deg", "height_m"});
    Geodetic g;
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

/// Checks and parses `text` (named `source` in errors) into its root node, with every key of the
/// tree checked by `rd`. Throws InputError "<source>:<line>: ..." for text that is not one
/// YAML or JSON document within kMaxDocumentBytes, or an empty one.
YAML::Node loadDocument(const std::string& text, const std::string& source, YamlReader& rd);

/// A regular file's text; `what` names it in errors ("scenario", "sites"). Throws InputError
/// for a folder, a file that cannot be opened or one over kMaxDocumentBytes.
std::string readDocumentFile(const std::string& path, const char* what);

/// `e` (an error of a value rule, naming a field path) again with the file and the line of
/// that field in `root`.
[[noreturn]] void rethrowAtLine(const YAML::Node& root, const std::string& source,
                                const InputError& e);

// ---------------------------------------------------------------------------------------------
// The parts a scenario reader shares (sim/scenario_io.cpp): a scenario's radars are sites with
// more keys.

/// The radar keys of a sites file.
const std::vector<std::string>& siteKeys();
/// The radar keys only the simulator reads: allowed in a sites file (a scenario is one), not
/// read from it.
inline constexpr const char* kSimulatorRadarKeys[] = {"bias",
                                                      "detection_probability",
                                                      "min_elevation_deg",
                                                      "survey_error_m",
                                                      "bias_change",
                                                      "bias_drift",
                                                      "period_s",
                                                      "phase_s",
                                                      "clutter_per_scan",
                                                      "silent"};

/// A sites or scenario file's `atmosphere: {qnh_hpa, temperature_offset_k, known}`: `known`
/// (default true) false makes it the simulator's truth only, for the registration to estimate.
struct AtmosphereSpec {
  Atmosphere value;
  bool known = true;
};
AtmosphereSpec readAtmosphere(const YamlReader& rd, const YAML::Node& n);

/// Reads the site keys of radar entry `node` (field `field`, e.g. "radars[2]") into `spec`;
/// `before` are the radars read before it (their ids, SAC/SICs and kind of position must
/// differ or agree). Throws InputError naming the file, line and field.
void readSite(const YamlReader& rd, const YAML::Node& node, const std::string& field,
              const std::vector<const SiteSpec*>& before, SiteSpec& spec);

/// Reads `origin_wgs84` of `root` (if any), and for radars on WGS-84 sites puts each one's
/// position, axes and height datum in the common frame; returns that frame (null when flat).
std::shared_ptr<const GeodeticFrame> placeSites(const YamlReader& rd, const YAML::Node& root,
                                                const std::vector<SiteSpec*>& radars,
                                                std::optional<Geodetic>& origin_wgs84);

}  // namespace radreg::pipeline
