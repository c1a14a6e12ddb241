#include "radreg/pipeline/state_io.hpp"

#include <algorithm>
#include <cmath>
#include <istream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <vector>

#include "radreg/engine/error.hpp"
#include "radreg/engine/state_node.hpp"

namespace radreg::pipeline {
namespace {

using json = nlohmann::json;

constexpr const char* kFormat = "radreg-state";
// Version 4: five bias components per radar (range gain and time offset), smoothed states of
// six values.
constexpr int kVersion = 4;

// ---------------------------------------------------------------------------------------------
// Writing

json vec(const VecX& v) {
  json a = json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v[i]);
  return a;
}

json mat(const MatX& m) {
  json a = json::array();
  for (int i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (int j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    a.push_back(std::move(row));
  }
  return a;
}

json time(double t) { return std::isfinite(t) ? json(t) : json(nullptr); }

// A number that may be infinite (a time or period not known yet): "inf" and "-inf" as text.
json extended(double v) {
  if (std::isfinite(v)) return v;
  return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
}

json trackReport(const association::LocalTrackReport& r) {
  return {{"time_s", r.time_s},
          {"radar", r.radar},
          {"local_id", r.local_id},
          {"state", vec(r.state)},
          {"covariance", mat(r.covariance)},
          {"polar", vec(r.polar)}};
}

json trackerJson(const association::LocalTracker::State& t) {
  json tracks = json::array();
  for (const auto& k : t.tracks)
    tracks.push_back({{"id", k.id},
                      {"time_s", k.time_s},
                      {"x", vec(k.x)},
                      {"P", mat(k.P)},
                      {"hits", k.hits},
                      {"misses", k.misses},
                      {"age", k.age},
                      {"confirmed", k.confirmed}});
  return {{"next_id", t.next_id}, {"tracks", std::move(tracks)}};
}

json frontEndJson(const association::AssociationFrontEnd::State& f) {
  json tracks = json::array(), links = json::array(), divs = json::array(), last = json::array(),
       period = json::array();
  for (const auto& t : f.tracks)
    tracks.push_back({{"latest", trackReport(t.latest)}, {"used", t.used}, {"partner", t.partner}});
  for (const auto& l : f.links)
    links.push_back({l.ra, l.rb, l.ia, l.ib, l.hits, l.misses, l.isolated_hits, l.confirmed});
  for (const auto& d : f.divergences)
    divs.push_back({{"time_s", d.time_s},
                    {"radar", d.radar},
                    {"statistic", d.statistic},
                    {"threshold", d.threshold}});
  json labels = json::array();
  for (const auto& [k, l] : f.labels) labels.push_back({k.first, k.second, l});
  for (const double t : f.last_batch_s) last.push_back(extended(t));
  for (const double t : f.period_s) period.push_back(extended(t));
  const auto& c = f.counts;
  return {{"tracks", std::move(tracks)},
          {"last_batch_s", std::move(last)},
          {"period_s", std::move(period)},
          {"links", std::move(links)},
          {"b_hat", vec(f.b_hat)},
          {"b0", vec(f.b0)},
          {"P_b", mat(f.P_b)},
          {"divergences", std::move(divs)},
          {"restart_pending", f.restart_pending},
          {"last_time_s", extended(f.last_time_s)},
          {"counts",
           {{"received", c.received},
            {"used", c.used},
            {"unassociated", c.unassociated},
            {"not_aligned", c.not_aligned},
            {"rejected_inconsistent", c.rejected_inconsistent},
            {"rejected_invalid", c.rejected_invalid},
            {"rejected_geometry", c.rejected_geometry},
            {"rejected_unknown_radar", c.rejected_unknown_radar},
            {"rejected_out_of_order", c.rejected_out_of_order},
            {"rejected_duplicate", c.rejected_duplicate},
            {"pending", c.pending}}},
          {"labels", std::move(labels)},
          {"next_label", f.next_label}};
}

// A state tree (engine/state_node.hpp) as JSON, and JSON as a state tree: the estimators' part
// of the file is theirs (RegistrationEstimator::saveState), written as they give it.
json toJson(const StateNode& n) {
  if (n.isNull()) return nullptr;
  if (n.isBool()) return n.boolValue();
  if (n.isInteger()) return n.integerValue();
  if (n.isUnsigned()) return n.unsignedValue();
  if (n.isNumber()) return n.numberValue();  // NaN and infinities are written as null
  if (n.isString()) return n.stringValue();
  if (n.isArray()) {
    json a = json::array();
    for (const StateNode& e : n.elements()) a.push_back(toJson(e));
    return a;
  }
  json o = json::object();
  for (const auto& [k, v] : n.members()) o[k] = toJson(v);
  return o;
}

StateNode fromJson(const json& j) {
  switch (j.type()) {
    case json::value_t::boolean:
      return j.get<bool>();
    case json::value_t::number_integer:
      return j.get<std::int64_t>();
    case json::value_t::number_unsigned:
      return j.get<std::uint64_t>();
    case json::value_t::number_float:
      return j.get<double>();
    case json::value_t::string:
      return j.get<std::string>();
    case json::value_t::array: {
      StateNode::Array a;
      a.reserve(j.size());
      for (const json& e : j) a.push_back(fromJson(e));
      return a;
    }
    case json::value_t::object: {
      StateNode::Members m;
      m.reserve(j.size());
      for (const auto& [k, v] : j.items()) m.emplace_back(k, fromJson(v));
      return m;
    }
    default:
      return {};
  }
}

json intake(const IntakeCounts& c) { return toJson(intakeNode(c)); }

// The network checks' records, each a flat array: [part, a, b, block, n, cost, y (2 kBiasDim),
// the upper triangle of Y row by row].
constexpr const char* kMonitorParts[] = {"first_half", "second_half", "pair_only", "block"};
constexpr int kPairDim = 2 * kBiasDim;
constexpr int kMonitorRecordSize = 6 + kPairDim + kPairDim * (kPairDim + 1) / 2;

json monitorJson(const graph::EdgeMonitor::State& m) {
  json records = json::array();
  for (const auto& r : m.records) {
    json a = {kMonitorParts[static_cast<int>(r.part)], r.a, r.b, r.block, r.acc.n, r.acc.cost};
    for (int i = 0; i < kPairDim; ++i) a.push_back(r.acc.y[i]);
    for (int i = 0; i < kPairDim; ++i)
      for (int j = i; j < kPairDim; ++j) a.push_back(r.acc.Y(i, j));
    records.push_back(std::move(a));
  }
  return {{"block_s", m.block_s},
          {"first_s", time(m.first_s)},
          {"last_s", time(m.last_s)},
          {"records", std::move(records)}};
}

// ---------------------------------------------------------------------------------------------
// Reading: the document as a state tree, read by StateReader (every access names its field
// path, every object's keys are checked).

using Reader = StateReader;

template <int R, int C>
Eigen::Matrix<double, R, C> fixedMatrix(const Reader& r) {
  const MatX m = r.matrix();
  if (m.rows() != R || m.cols() != C)
    r.fail("must be " + std::to_string(R) + " x " + std::to_string(C) + ", got " +
           std::to_string(m.rows()) + " x " + std::to_string(m.cols()));
  return m;
}

association::LocalTracker::State readTracker(const Reader& r) {
  r.object({"next_id", "tracks"});
  association::LocalTracker::State s;
  s.next_id = r.at("next_id").unsignedInteger();
  const Reader tracks = r.at("tracks");
  for (std::size_t i = 0, n = tracks.size(); i < n; ++i) {
    const Reader t = tracks.at(i);
    t.object({"id", "time_s", "x", "P", "hits", "misses", "age", "confirmed"});
    association::LocalTrack k;
    k.id = t.at("id").unsignedInteger();
    k.time_s = t.at("time_s").number();
    k.x = t.at("x").fixed<6>();
    k.P = fixedMatrix<6, 6>(t.at("P"));
    k.hits = t.at("hits").smallInt(0, std::numeric_limits<int>::max());
    k.misses = t.at("misses").smallInt(0, std::numeric_limits<int>::max());
    k.age = t.at("age").smallInt(0, std::numeric_limits<int>::max());
    k.confirmed = t.at("confirmed").boolean();
    s.tracks.push_back(k);
  }
  return s;
}

association::AssociationFrontEnd::State readFrontEnd(const Reader& r) {
  r.object({"tracks", "last_batch_s", "period_s", "links", "b_hat", "b0", "P_b", "divergences",
            "restart_pending", "last_time_s", "counts", "labels", "next_label"});
  association::AssociationFrontEnd::State s;
  constexpr std::int64_t kIntMax = std::numeric_limits<int>::max();
  constexpr std::int64_t kRadarMax = std::numeric_limits<RadarIndex>::max();
  const Reader tracks = r.at("tracks");
  for (std::size_t i = 0, n = tracks.size(); i < n; ++i) {
    const Reader t = tracks.at(i);
    t.object({"latest", "used", "partner"});
    association::AssociationFrontEnd::State::TrackEntry e;
    const Reader l = t.at("latest");
    l.object({"time_s", "radar", "local_id", "state", "covariance", "polar"});
    e.latest.time_s = l.at("time_s").number();
    e.latest.radar = static_cast<RadarIndex>(l.at("radar").smallInt(0, kRadarMax));
    e.latest.local_id = l.at("local_id").unsignedInteger();
    e.latest.state = l.at("state").fixed<6>();
    e.latest.covariance = fixedMatrix<6, 6>(l.at("covariance"));
    e.latest.polar = l.at("polar").fixed<3>();
    e.used = t.at("used").boolean();
    e.partner = t.at("partner").boolean();
    s.tracks.push_back(e);
  }
  s.last_batch_s = r.at("last_batch_s").list<double>(&Reader::extendedNumber);
  s.period_s = r.at("period_s").list<double>(&Reader::extendedNumber);
  const Reader links = r.at("links");
  for (std::size_t i = 0, n = links.size(); i < n; ++i) {
    const Reader l = links.at(i);
    if (l.size() != 8) l.fail("must be [ra, rb, ia, ib, hits, misses, isolated_hits, confirmed]");
    association::AssociationFrontEnd::State::LinkEntry e;
    e.ra = static_cast<RadarIndex>(l.at(std::size_t{0}).smallInt(0, kRadarMax));
    e.rb = static_cast<RadarIndex>(l.at(1).smallInt(0, kRadarMax));
    e.ia = l.at(2).unsignedInteger();
    e.ib = l.at(3).unsignedInteger();
    e.hits = l.at(4).smallInt(0, kIntMax);
    e.misses = l.at(5).smallInt(0, kIntMax);
    e.isolated_hits = l.at(6).smallInt(0, kIntMax);
    e.confirmed = l.at(7).boolean();
    s.links.push_back(e);
  }
  s.b_hat = r.at("b_hat").vector();
  s.b0 = r.at("b0").vector();
  s.P_b = r.at("P_b").matrix();
  const Reader divs = r.at("divergences");
  for (std::size_t i = 0, n = divs.size(); i < n; ++i) {
    const Reader d = divs.at(i);
    d.object({"time_s", "radar", "statistic", "threshold"});
    association::Divergence v;
    v.time_s = d.at("time_s").number();
    v.radar = static_cast<RadarIndex>(d.at("radar").smallInt(0, kRadarMax));
    v.statistic = d.at("statistic").number();
    v.threshold = d.at("threshold").number();
    s.divergences.push_back(v);
  }
  s.restart_pending = r.at("restart_pending").boolean();
  s.last_time_s = r.at("last_time_s").extendedNumber();
  const Reader c = r.at("counts");
  c.object({"received", "used", "unassociated", "not_aligned", "rejected_inconsistent",
            "rejected_invalid", "rejected_geometry", "rejected_unknown_radar",
            "rejected_out_of_order", "rejected_duplicate", "pending"});
  s.counts.received = c.at("received").integer();
  s.counts.used = c.at("used").integer();
  s.counts.unassociated = c.at("unassociated").integer();
  s.counts.not_aligned = c.at("not_aligned").integer();
  s.counts.rejected_inconsistent = c.at("rejected_inconsistent").integer();
  s.counts.rejected_invalid = c.at("rejected_invalid").integer();
  s.counts.rejected_geometry = c.at("rejected_geometry").integer();
  s.counts.rejected_unknown_radar = c.at("rejected_unknown_radar").integer();
  s.counts.rejected_out_of_order = c.at("rejected_out_of_order").integer();
  s.counts.rejected_duplicate = c.at("rejected_duplicate").integer();
  s.counts.pending = c.at("pending").integer();
  const Reader labels = r.at("labels");
  for (std::size_t i = 0, n = labels.size(); i < n; ++i) {
    const Reader l = labels.at(i);
    if (l.size() != 3) l.fail("must be [radar, local_id, label]");
    s.labels.push_back({{static_cast<RadarIndex>(l.at(std::size_t{0}).smallInt(0, kRadarMax)),
                         l.at(1).unsignedInteger()},
                        l.at(2).unsignedInteger()});
  }
  s.next_label = r.at("next_label").unsignedInteger();
  return s;
}

graph::EdgeMonitor::State readMonitor(const Reader& r) {
  r.object({"block_s", "first_s", "last_s", "records"});
  graph::EdgeMonitor::State m;
  m.block_s = r.at("block_s").number();
  m.first_s = r.at("first_s").time();
  m.last_s = r.at("last_s").time();
  const Reader records = r.at("records");
  for (std::size_t i = 0, n = records.size(); i < n; ++i) {
    const Reader rec = records.at(i);
    if (rec.size() != static_cast<std::size_t>(kMonitorRecordSize))
      rec.fail("must be [part, a, b, block, n, cost, y (" + std::to_string(kPairDim) +
               "), upper triangle of Y] (" + std::to_string(kMonitorRecordSize) + " values)");
    graph::EdgeMonitor::State::Record out;
    const std::string part = rec.at(std::size_t{0}).string();
    const auto* it = std::find(std::begin(kMonitorParts), std::end(kMonitorParts), part);
    if (it == std::end(kMonitorParts))
      rec.at(std::size_t{0})
          .fail("must be first_half, second_half, pair_only or block, got \"" + part + "\"");
    out.part = static_cast<graph::EdgeMonitor::State::Part>(it - std::begin(kMonitorParts));
    constexpr int kMaxIndex = std::numeric_limits<RadarIndex>::max();
    out.a = static_cast<RadarIndex>(rec.at(1).smallInt(0, kMaxIndex));
    out.b = static_cast<RadarIndex>(rec.at(2).smallInt(0, kMaxIndex));
    out.block = static_cast<int>(rec.at(3).smallInt(0, kMaxIndex));
    out.acc.n = rec.at(4).integer();
    out.acc.cost = rec.at(5).number();
    std::size_t k = 6;
    for (int a = 0; a < kPairDim; ++a) out.acc.y[a] = rec.at(k++).number();
    for (int a = 0; a < kPairDim; ++a)
      for (int b = a; b < kPairDim; ++b) out.acc.Y(a, b) = out.acc.Y(b, a) = rec.at(k++).number();
    m.records.push_back(out);
  }
  return m;
}

// nlohmann recurses per level: bound the nesting before it parses.
// The nesting depth and, before any tree is built, the values: each comma and each opening
// bracket outside strings starts one more (the parser's own count, below, also counts the
// containers' ends). A hostile file of a hundred million short values is refused at the cost of its
// text, not of its tree (tens of bytes per value).
void checkShape(const std::string& text, const std::string& source) {
  int depth = 0;
  std::int64_t values = 1;
  bool in_string = false, escaped = false;
  for (const char c : text) {
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') in_string = true;
    if (c == ',' || c == '[' || c == '{') ++values;
    if (c == '[' || c == '{') {
      if (++depth > kMaxStateDepth)
        throw InputError("(file)",
                         source + ": nested deeper than " + std::to_string(kMaxStateDepth) +
                             " levels; not a radreg state",
                         InputError::Verbatim{});
    }
    if (c == ']' || c == '}') --depth;
  }
  // An array or object of n entries has n - 1 commas and its opening bracket (keys follow
  // colons): this counts each scalar once and each container once, at most the parser's count.
  if (values > kMaxStateValues)
    throw InputError("(file)",
                     source + ": has more than " + std::to_string(kMaxStateValues) +
                         " values, more than any radreg state of a network within the limits",
                     InputError::Verbatim{});
}

PipelineState readDocument(const json& doc) {
  const StateNode tree = fromJson(doc);
  const Reader r(tree, "");
  if (!doc.is_object() || !doc.contains("format") || !doc["format"].is_string() ||
      doc["format"] != kFormat)
    r.fail("format", std::string("must be \"") + kFormat + "\": not a radreg state file");
  if (r.at("version").integer() != kVersion)
    r.fail("version", "must be " + std::to_string(kVersion) + " (this radreg reads version " +
                          std::to_string(kVersion) + "), got " + doc["version"].dump());
  r.object(
      {"format", "version", "sites", "estimator_kind", "fusion", "window_s", "direct_labels",
       "estimator", "younger", "started", "started_s", "younger_started_s", "intake_before_younger",
       "intake_replaced", "trackers", "front_end", "track_labels", "counts", "last_time_s"},
      {"monitor"});
  PipelineState s;
  const Reader sites = r.at("sites");
  for (std::size_t i = 0, n = sites.size(); i < n; ++i) {
    const Reader site = sites.at(i);
    site.object({"id", "position_m", "axes", "sigma"}, {"measures", "datum", "refraction_k"});
    RadarSite rs;
    rs.id = site.at("id").string();
    rs.position = site.at("position_m").fixed<3>();
    rs.sigma = site.at("sigma").fixed<3>();
    rs.axes = fixedMatrix<3, 3>(site.at("axes"));
    if (site.has("measures")) {
      const std::string m = site.at("measures").string();
      if (m != "height")
        site.at("measures").fail("must be \"height\" (or left out), got \"" + m + "\"");
      rs.measures = Measures::kRangeAzimuthHeight;
    }
    if (site.has("refraction_k")) rs.refraction_k = site.at("refraction_k").number();
    if (site.has("datum")) {
      const Vec3 d = site.at("datum").fixed<3>();
      rs.datum = {d[0], d[1], d[2]};
    }
    s.sites.push_back(rs);
  }
  try {
    s.kind = parseEstimatorKind(r.at("estimator_kind").string());
    s.fusion = parseFusion(r.at("fusion").string());
  } catch (const InputError& e) {
    r.fail(e.what());
  }
  s.window_s = r.at("window_s").number();
  s.direct_labels = r.at("direct_labels").boolean();
  s.estimator = r.at("estimator").node();
  if (!doc["younger"].is_null()) s.younger = r.at("younger").node();
  s.started = r.at("started").boolean();
  s.started_s = r.at("started_s").number();
  s.younger_started_s = r.at("younger_started_s").number();
  s.intake_before_younger = readIntake(r.at("intake_before_younger"));
  s.intake_replaced = readIntake(r.at("intake_replaced"));
  const Reader trackers = r.at("trackers");
  for (std::size_t i = 0, n = trackers.size(); i < n; ++i)
    s.trackers.push_back(readTracker(trackers.at(i)));
  if (!doc["front_end"].is_null()) s.front_end = readFrontEnd(r.at("front_end"));
  const Reader labels = r.at("track_labels");
  for (std::size_t i = 0, n = labels.size(); i < n; ++i) {
    const Reader l = labels.at(i);
    if (l.size() != 3) l.fail("must be [radar, local_id, label]");
    s.track_labels.push_back(
        {{static_cast<RadarIndex>(
              l.at(std::size_t{0}).smallInt(0, std::numeric_limits<RadarIndex>::max())),
          l.at(1).unsignedInteger()},
         l.at(2).unsignedInteger()});
  }
  const Reader c = r.at("counts");
  c.object({"received", "rejected_out_of_order", "rejected_out_of_order_references", "untracked",
            "tracked", "direct", "restarts", "window_replacements", "references_not_used"},
           {"rejected_implausible"});
  s.counts.received = c.at("received").integer();
  s.counts.rejected_out_of_order = c.at("rejected_out_of_order").integer();
  s.counts.rejected_out_of_order_references = c.at("rejected_out_of_order_references").integer();
  s.counts.untracked = c.at("untracked").integer();
  s.counts.tracked = c.at("tracked").integer();
  s.counts.direct = c.at("direct").integer();
  s.counts.restarts = c.at("restarts").integer();
  s.counts.window_replacements = c.at("window_replacements").integer();
  s.counts.references_not_used = c.at("references_not_used").integer();
  if (c.has("rejected_implausible"))  // states written before the check have none
    s.counts.rejected_implausible = c.at("rejected_implausible").integer();
  s.last_time_s = r.at("last_time_s").time();
  // States written before the network checks, or with them off, have none.
  if (r.has("monitor") && !doc["monitor"].is_null()) s.monitor = readMonitor(r.at("monitor"));
  return s;
}

}  // namespace

std::string stateToJson(const PipelineState& s) {
  json sites = json::array();
  for (const RadarSite& r : s.sites) {
    json site = {{"id", r.id},
                 {"position_m", vec(r.position)},
                 {"axes", mat(r.axes)},
                 {"sigma", vec(r.sigma)}};
    // Written only when not the default: states of elevation radars read as before.
    if (r.measures == Measures::kRangeAzimuthHeight) site["measures"] = toString(r.measures);
    if (r.refraction_k != 1.0) site["refraction_k"] = r.refraction_k;
    if (!r.datum.flat())
      site["datum"] = {r.datum.site_height_m, r.datum.meridian_radius_m, r.datum.normal_radius_m};
    sites.push_back(site);
  }
  json trackers = json::array();
  for (const auto& t : s.trackers) trackers.push_back(trackerJson(t));
  json trackLabels = json::array();
  for (const auto& [k, l] : s.track_labels) trackLabels.push_back({k.first, k.second, l});
  json doc = {{"format", kFormat},
              {"version", kVersion},
              {"sites", std::move(sites)},
              {"estimator_kind", toString(s.kind)},
              {"fusion", toString(s.fusion)},
              {"window_s", s.window_s},
              {"direct_labels", s.direct_labels},
              {"estimator", toJson(s.estimator)},
              {"younger", s.younger ? toJson(*s.younger) : json(nullptr)},
              {"started", s.started},
              {"started_s", s.started_s},
              {"younger_started_s", s.younger_started_s},
              {"intake_before_younger", intake(s.intake_before_younger)},
              {"intake_replaced", intake(s.intake_replaced)},
              {"trackers", trackers},
              {"front_end", s.front_end ? frontEndJson(*s.front_end) : json(nullptr)},
              {"track_labels", trackLabels},
              {"monitor", s.monitor ? monitorJson(*s.monitor) : json(nullptr)},
              {"counts",
               {{"received", s.counts.received},
                {"rejected_out_of_order", s.counts.rejected_out_of_order},
                {"rejected_out_of_order_references", s.counts.rejected_out_of_order_references},
                {"rejected_implausible", s.counts.rejected_implausible},
                {"untracked", s.counts.untracked},
                {"tracked", s.counts.tracked},
                {"direct", s.counts.direct},
                {"restarts", s.counts.restarts},
                {"window_replacements", s.counts.window_replacements},
                {"references_not_used", s.counts.references_not_used}}},
              {"last_time_s", time(s.last_time_s)}};
  return doc.dump(1) + "\n";
}

PipelineState stateFromJson(const std::string& text, const std::string& source) {
  if (static_cast<std::int64_t>(text.size()) > kMaxStateBytes)
    throw InputError(
        "(file)",
        source + ": larger than the " + std::to_string(kMaxStateBytes) + " bytes a state may have",
        InputError::Verbatim{});
  checkShape(text, source);
  // Duplicate keys are an error, not a silent choice of one value.
  std::vector<std::set<std::string>> keys;
  std::int64_t values = 0;
  const json::parser_callback_t dup = [&](int, json::parse_event_t event, json& parsed) {
    // The parsed document costs memory per value, whatever the bytes: a short token ("0,")
    // takes 2 bytes of text and tens in the tree. Bounded by count, not only by size.
    if ((event == json::parse_event_t::value || event == json::parse_event_t::array_start ||
         event == json::parse_event_t::object_start) &&
        ++values > kMaxStateValues)
      throw InputError("(file)",
                       source + ": has more than " + std::to_string(kMaxStateValues) +
                           " values, more than any radreg state of a network within the limits",
                       InputError::Verbatim{});
    if (event == json::parse_event_t::object_start) keys.emplace_back();
    if (event == json::parse_event_t::object_end && !keys.empty()) keys.pop_back();
    if (event == json::parse_event_t::key && !keys.empty() &&
        !keys.back().insert(parsed.get<std::string>()).second)
      throw InputError("(file)", source + ": key '" + parsed.get<std::string>() + "' given twice",
                       InputError::Verbatim{});
    return true;
  };
  json doc;
  try {
    doc = json::parse(text, dup);
  } catch (const json::exception& e) {
    throw InputError("(file)", source + ": not a radreg state (JSON): " + e.what(),
                     InputError::Verbatim{});
  }
  // Every refusal below names its field; the file is named here.
  try {
    return readDocument(doc);
  } catch (const InputError& e) {
    throw InputError(e.field(), source + ": " + e.what(), InputError::Verbatim{});
  }
}

PipelineState readState(std::istream& in, const std::string& source) {
  std::string text;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    text.append(buf, static_cast<std::size_t>(in.gcount()));
    if (static_cast<std::int64_t>(text.size()) > kMaxStateBytes)
      throw InputError("(file)",
                       source + ": larger than the " + std::to_string(kMaxStateBytes) +
                           " bytes a state may have",
                       InputError::Verbatim{});
  }
  return stateFromJson(text, source);
}

BiasPrior posteriorPrior(const Pipeline& pipeline) {
  const Network& n = pipeline.network();
  const int dim = kBiasDim * static_cast<int>(n.sites.size());
  BiasInformation info = pipeline.estimator().information();
  const BiasInformation p = priorTerm(n.priors, n.prior, dim);
  info.Y += p.Y;
  const BiasEstimate e = pipeline.estimate();
  BiasPrior out;
  out.information = 0.5 * (info.Y + info.Y.transpose());
  out.mean = VecX::Zero(dim);
  // The estimate's minimum-norm mean: along its null space the information says nothing, so
  // the values there do not count (and a combination such as b1 - b2 that is observable while
  // b1 and b2 are not keeps its value).
  if (e.status != SolveStatus::kNoData)
    for (int i = 0; i < dim; ++i)
      if (std::isfinite(e.mean[i])) out.mean[i] = e.mean[i];
  return out;
}

}  // namespace radreg::pipeline
