#include "radreg/pipeline/state_io.hpp"

#include <algorithm>
#include <cmath>
#include <istream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <vector>

#include "detail/state_io_tracks.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/state_node.hpp"

namespace radreg::pipeline {
namespace {

using detail::extended;
using detail::fixedMatrix;
using detail::frontEndJson;
using detail::heldPlotsJson;
using detail::json;
using detail::mat;
using detail::readFrontEnd;
using detail::readHeldPlots;
using detail::readRadarIndex;
using detail::readRevolution;
using detail::readTracker;
using detail::readTrackLabels;
using detail::revolutionJson;
using detail::trackerJson;
using detail::vec;

constexpr const char* kFormat = "radreg-state";
// Version 4: five bias components per radar (range gain and time offset), smoothed states of
// six values.
constexpr int kVersion = 4;

// ---------------------------------------------------------------------------------------------
// Writing

json time(double t) { return std::isfinite(t) ? json(t) : json(nullptr); }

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

RadarSite readSiteOf(const Reader& site) {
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
  return rs;
}

PipelineCounts readPipelineCounts(const Reader& c) {
  PipelineCounts n;
  c.object({"received", "rejected_out_of_order", "rejected_out_of_order_references", "untracked",
            "tracked", "direct", "restarts", "window_replacements", "references_not_used"},
           {"rejected_implausible", "north_markers", "rejected_out_of_order_markers",
            "in_open_revolutions"});
  n.received = c.at("received").integer();
  n.rejected_out_of_order = c.at("rejected_out_of_order").integer();
  n.rejected_out_of_order_references = c.at("rejected_out_of_order_references").integer();
  n.untracked = c.at("untracked").integer();
  n.tracked = c.at("tracked").integer();
  n.direct = c.at("direct").integer();
  n.restarts = c.at("restarts").integer();
  n.window_replacements = c.at("window_replacements").integer();
  n.references_not_used = c.at("references_not_used").integer();
  if (c.has("rejected_implausible"))  // states written before the check have none
    n.rejected_implausible = c.at("rejected_implausible").integer();
  // States written before revolutions were kept have none of these.
  if (c.has("north_markers")) n.north_markers = c.at("north_markers").integer();
  if (c.has("rejected_out_of_order_markers"))
    n.rejected_out_of_order_markers = c.at("rejected_out_of_order_markers").integer();
  if (c.has("in_open_revolutions")) n.in_open_revolutions = c.at("in_open_revolutions").integer();
  return n;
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
      {"monitor", "revolutions", "held_plots"});
  PipelineState s;
  const Reader sites = r.at("sites");
  for (std::size_t i = 0, n = sites.size(); i < n; ++i) s.sites.push_back(readSiteOf(sites.at(i)));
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
  for (const auto& entry : readTrackLabels(r.at("track_labels"))) s.track_labels.push_back(entry);
  if (r.has("revolutions")) {  // states written before revolutions were kept have none
    const Reader revs = r.at("revolutions");
    for (std::size_t i = 0, n = revs.size(); i < n; ++i)
      s.revolutions.push_back(readRevolution(revs.at(i)));
  }
  if (r.has("held_plots")) s.held_plots = readHeldPlots(r.at("held_plots"));
  s.counts = readPipelineCounts(r.at("counts"));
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
  json revolutions = json::array();
  for (const auto& v : s.revolutions) revolutions.push_back(revolutionJson(v));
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
              {"revolutions", revolutions},
              {"held_plots", heldPlotsJson(s.held_plots)},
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
                {"references_not_used", s.counts.references_not_used},
                {"north_markers", s.counts.north_markers},
                {"rejected_out_of_order_markers", s.counts.rejected_out_of_order_markers},
                {"in_open_revolutions", s.counts.in_open_revolutions}}},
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
