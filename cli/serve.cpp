#include "serve.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "asterix_input.hpp"
#include "common.hpp"
#include "output.hpp"
#include "radreg/engine/compensation.hpp"
#include "radreg/pipeline/cat063.hpp"
#include "radreg/pipeline/datagram_feed.hpp"
#include "radreg/pipeline/reports_csv.hpp"
#include "radreg/pipeline/state_io.hpp"
#include "radreg/report/report.hpp"
#include "radreg/service/service.hpp"

namespace radreg::cli {

void addServeOptions(CLI::App& cmd, ServeArgs& a) {
  RegisterArgs& r = a.reg;
  cmd.add_option("--sites", r.sites, "Sites file (YAML or JSON) with every radar's sac_sic")
      ->required();
  cmd.add_option("--udp", a.udp,
                 "ADDR:PORT to take ASTERIX datagrams from (a multicast group is joined); "
                 "repeat for several sockets")
      ->required();
  cmd.add_option("--http", a.http,
                 "ADDR:PORT of the dashboard, /api/estimate, /api/health, /metrics and "
                 "/api/events (loopback unless an address is given)")
      ->capture_default_str();
  cmd.add_option("--cat063", a.cat063, "ADDR:PORT to send the estimate to as CAT063 records");
  cmd.add_option("--sac-sic", a.sac_sic, "This service's own SAC/SIC, in CAT063's I063/010")
      ->capture_default_str();
  cmd.add_option("--publish-s", a.publish_s, "Publish the estimate every this many seconds")
      ->capture_default_str();
  cmd.add_option("--state", a.state,
                 "State file: read at start when it exists (a restart resumes), written "
                 "atomically at every publication and at SIGTERM/SIGINT");
  cmd.add_option("--max-latency-s", r.max_latency_s,
                 "Reports are held this many seconds of report time and released in time "
                 "order; one later than that is counted late and not used")
      ->capture_default_str();
  addRegistrationTuning(cmd, r);
  cmd.add_option("--web", a.web, "The dashboard's folder (default: the installed one)");
  cmd.add_option("--compensated", a.compensated,
                 "Append every report, with the estimate published when it came removed, to "
                 "this CSV file (the reports format); whole rows, flushed at every publication");
  cmd.add_option("--max-queued", a.max_queued,
                 "Datagrams waiting for the registration at most; past it they are dropped "
                 "and counted")
      ->capture_default_str();
  cmd.add_option("--max-held", a.max_held,
                 "Items the reorder window holds at most; past it the earliest is released "
                 "early and counted")
      ->capture_default_str();
  cmd.add_option("--max-history", a.max_history, "Publications kept for the dashboard's charts")
      ->capture_default_str();
  cmd.add_option("--max-clients", a.max_clients, "HTTP connections open at once")
      ->capture_default_str();
}

namespace {

using nlohmann::ordered_json;

pipeline::AsterixSource parseSacSic(const std::string& text) {
  const std::size_t slash = text.find('/');
  auto octet = [&](const std::string& t) {
    if (t.empty() || t.size() > 3 || t.find_first_not_of("0123456789") != std::string::npos ||
        std::stoi(t) > 255)
      throw InputError("--sac-sic",
                       "expected SAC/SIC, two numbers in [0, 255], got '" + text + "'");
    return static_cast<std::uint8_t>(std::stoi(t));
  };
  if (slash == std::string::npos)
    throw InputError("--sac-sic", "expected SAC/SIC, two numbers in [0, 255], got '" + text + "'");
  return {octet(text.substr(0, slash)), octet(text.substr(slash + 1))};
}

service::ServiceOptions serviceOptions(const ServeArgs& a) {
  service::ServiceOptions o;
  for (const std::string& u : a.udp) o.udp.push_back(service::parseEndpoint(u, "--udp"));
  o.http = service::parseEndpoint(a.http, "--http");
  if (!a.cat063.empty()) o.cat063 = service::parseEndpoint(a.cat063, "--cat063");
  o.web_root = a.web;
  o.max_queued = a.max_queued;
  o.max_history = a.max_history;
  o.max_clients = a.max_clients;
  o.validate();
  return o;
}

// Prometheus label value: backslash, quote and newline escaped.
std::string label(const std::string& v) {
  std::string out;
  for (char c : v) {
    if (c == '\\' || c == '"') out += '\\';
    out += c == '\n' ? 'n' : c;
  }
  return out;
}

// What every publication renders: the estimate document, health, metrics, the history entry
// and CAT063, from the pipeline as it stands.
struct Publisher {
  const ServeArgs& args;
  service::Service& service;
  const pipeline::DatagramFeed& feed;
  const pipeline::ReorderFeed& reorder;
  std::vector<pipeline::AsterixSource> sources;
  pipeline::AsterixSource self;
  // The latest reports, for the dashboard's map.
  std::deque<Report> recent;
  std::int64_t publications = 0;
  double render_s = 0.0;  // the last publication's cost (and its state write's)
  // Why the last state write failed (empty: it did not), and how many failed.
  std::string state_error;
  std::int64_t state_failures = 0;
  // --compensated: the reports with the estimate last published removed, as a tracker that
  // applies each CAT063 as it comes would have them.
  std::optional<std::ofstream> compensated;
  std::optional<BiasEstimate> last_applied;
  const pipeline::Pipeline* pipeline = nullptr;

  void scan(const pipeline::RadarScan& s) {
    for (Report r : s.reports) {
      r.radar = s.radar;
      recent.push_back(r);
      if (recent.size() > args.map_plots) recent.pop_front();
    }
    if (!compensated || !pipeline) return;
    pipeline::RadarScan c = s;
    if (last_applied) {
      for (Report& r : c.reports) {
        r.radar = s.radar;
        r.polar = pipeline->compensate(r, *last_applied);
      }
      c.time_s = compensatedTime(*last_applied, s.radar, s.time_s);
    }
    // Rows only: the header was written when the file was made.
    std::ostringstream rows;
    pipeline::writeReportsCsv(rows, {c}, pipeline->network().sites, true);
    const std::string text = rows.str();
    *compensated << text.substr(text.find('\n') + 1);
  }

  ordered_json document(const pipeline::Pipeline& p, const BiasEstimate& e,
                        const pipeline::NetworkDiagnostics& diag) const {
    ordered_json doc = report::registerJson(p, e, diag);
    doc["time_s"] = p.time();
    doc["intake"]["asterix"] = asterixCountsJson(feed.counts());
    doc["intake"]["reorder"] = reorderJson(reorder);
    const pipeline::DatagramCounts& d = feed.datagramCounts();
    const service::IntakeCounts u = service.intake();
    doc["intake"]["udp"] = {{"datagrams", u.datagrams},
                            {"octets", u.octets},
                            {"dropped_queue_full", u.dropped_queue_full},
                            {"receive_errors", u.receive_errors},
                            {"queued", u.queued},
                            {"decoded", d.datagrams},
                            {"blocks", d.blocks},
                            {"malformed", d.malformed}};
    if (!d.last_malformed.empty()) doc["intake"]["udp"]["last_malformed"] = d.last_malformed;
    return doc;
  }

  // ok; starting while no estimated component is observable; else degraded, naming each radar
  // and why: a diverged estimator, the network checks' alarms (the radars they withhold), a
  // component the data do not determine.
  std::pair<ordered_json, bool> health(const pipeline::Pipeline& p, const BiasEstimate& e,
                                       const pipeline::NetworkDiagnostics& diag,
                                       const ordered_json& doc) const {
    ordered_json problems = ordered_json::array();
    const auto& sites = p.network().sites;
    if (e.status == SolveStatus::kDiverged)
      problems.push_back({{"radar", nullptr},
                          {"reason", "the estimator diverged: " +
                                         doc.value("diverged", std::string("(no reason)"))}});
    for (RadarIndex r : diag.withheld)
      problems.push_back({{"radar", sites[static_cast<std::size_t>(r)].id},
                          {"reason", "withheld by the network checks' alarms"}});
    // Of the estimated components (a reference radar has none): observable or not.
    int observable = 0, unobservable = 0;
    for (const ordered_json& jr : doc["radars"]) {
      if (jr.contains("estimated") && jr["estimated"].empty()) continue;
      for (const auto& [k, v] : jr["observable"].items()) {
        ++(v.get<bool>() ? observable : unobservable);
        if (!v.get<bool>())
          problems.push_back({{"radar", jr["id"]}, {"reason", k + " not observable"}});
      }
    }
    // A state that could not be written: a restart would lose what came since the last one.
    if (!state_error.empty())
      problems.push_back({{"radar", nullptr}, {"reason", "--state not written: " + state_error}});
    const bool diverged = e.status == SolveStatus::kDiverged;
    const std::string status =
        observable == 0 ? "starting"
        : (diverged || !diag.withheld.empty() || unobservable > 0 || !state_error.empty())
            ? "degraded"
            : "ok";
    ordered_json h = {{"status", status},
                      {"time_s", p.time()},
                      {"published_unix_s", doc["published_unix_s"]},
                      {"publications", publications},
                      {"problems", problems},
                      {"intake", doc["intake"]["udp"]}};
    return {h, status == "ok"};
  }

  // Every whole number of `j`, nested objects' under their path ("plots_rejected.no_height").
  static void counts(std::ostream& m, const char* name, const std::string& path,
                     const ordered_json& j) {
    for (const auto& [k, v] : j.items()) {
      const std::string key = path.empty() ? k : path + "." + k;
      if (v.is_object())
        counts(m, name, key, v);
      else if (v.is_number_integer())
        m << name << "{outcome=\"" << label(key) << "\"} " << v.get<std::int64_t>() << "\n";
    }
  }

  std::string metrics(const pipeline::Pipeline& p, const ordered_json& doc) const {
    std::ostringstream m;
    m << "# HELP radreg_bias The applied-or-not estimate of each bias component (m, deg, ...).\n"
         "# TYPE radreg_bias gauge\n";
    std::ostringstream sig, applied, observable;
    for (const ordered_json& jr : doc["radars"]) {
      const std::string id = label(jr["id"].get<std::string>());
      for (const auto& [k, v] : jr["estimate"].items()) {
        if (v.is_null()) continue;
        m << "radreg_bias{radar=\"" << id << "\",component=\"" << k << "\"} " << v.get<double>()
          << "\n";
        const ordered_json& s = jr["sigma"][k];
        if (!s.is_null())
          sig << "radreg_bias_sigma{radar=\"" << id << "\",component=\"" << k << "\"} "
              << s.get<double>() << "\n";
      }
      for (const auto& [k, v] : jr["applied"].items())
        applied << "radreg_bias_applied{radar=\"" << id << "\",component=\"" << label(k) << "\"} "
                << (v.get<bool>() ? 1 : 0) << "\n";
      for (const auto& [k, v] : jr["observable"].items())
        observable << "radreg_bias_observable{radar=\"" << id << "\",component=\"" << label(k)
                   << "\"} " << (v.get<bool>() ? 1 : 0) << "\n";
    }
    m << "# HELP radreg_bias_sigma Its standard deviation.\n# TYPE radreg_bias_sigma gauge\n"
      << sig.str()
      << "# HELP radreg_bias_applied 1 when the component is applied (sent in CAT063).\n"
         "# TYPE radreg_bias_applied gauge\n"
      << applied.str()
      << "# HELP radreg_bias_observable 1 when the data determine the component.\n"
         "# TYPE radreg_bias_observable gauge\n"
      << observable.str();
    m << "# HELP radreg_radar_alarm 1 when the network checks withhold the radar's estimate.\n"
         "# TYPE radreg_radar_alarm gauge\n";
    std::vector<bool> withheld(p.network().sites.size(), false);
    for (const ordered_json& id :
         doc.value("network", ordered_json::object()).value("withheld", ordered_json::array()))
      for (std::size_t r = 0; r < p.network().sites.size(); ++r)
        if (p.network().sites[r].id == id.get<std::string>()) withheld[r] = true;
    for (std::size_t r = 0; r < p.network().sites.size(); ++r)
      if (p.network().sites[r].measures != Measures::kAtmosphere)
        m << "radreg_radar_alarm{radar=\"" << label(p.network().sites[r].id) << "\"} "
          << (withheld[r] ? 1 : 0) << "\n";
    m << "# HELP radreg_estimator_diverged 1 when the estimator diverged (nothing applied).\n"
         "# TYPE radreg_estimator_diverged gauge\nradreg_estimator_diverged "
      << (doc.contains("diverged") ? 1 : 0) << "\n";
    // Every record and report: used, or rejected with its reason.
    m << "# HELP radreg_records_total ASTERIX records by category and outcome.\n"
         "# TYPE radreg_records_total counter\n";
    counts(m, "radreg_records_total", "", doc["intake"]["asterix"]);
    m << "# HELP radreg_reports_total Reports by outcome in the registration.\n"
         "# TYPE radreg_reports_total counter\n";
    ordered_json reports = doc["intake"];
    for (const char* k : {"asterix", "reorder", "udp"}) reports.erase(k);  // their own metrics
    counts(m, "radreg_reports_total", "", reports);
    m << "# HELP radreg_reorder_total Items of the reorder window by outcome.\n"
         "# TYPE radreg_reorder_total counter\n";
    for (const char* k : {"items", "reordered", "late", "forced"})
      m << "radreg_reorder_total{outcome=\"" << k << "\"} "
        << doc["intake"]["reorder"][k].get<std::int64_t>() << "\n";
    const ordered_json& udp = doc["intake"]["udp"];
    m << "# HELP radreg_datagrams_malformed_total Datagrams with a malformed framing or block.\n"
         "# TYPE radreg_datagrams_malformed_total counter\nradreg_datagrams_malformed_total "
      << udp["malformed"].get<std::int64_t>() << "\n"
      << "# HELP radreg_report_time_seconds The registration's report time.\n"
         "# TYPE radreg_report_time_seconds gauge\nradreg_report_time_seconds "
      << p.time() << "\n"
      << "# HELP radreg_state_write_failures_total --state writes that failed.\n"
         "# TYPE radreg_state_write_failures_total counter\nradreg_state_write_failures_total "
      << state_failures << "\n"
      << "# HELP radreg_publication_render_seconds What the publication before took: the "
         "estimate, the network checks, the documents and the state.\n"
         "# TYPE radreg_publication_render_seconds gauge\nradreg_publication_render_seconds "
      << render_s << "\n";
    return m.str();
  }

  // The dashboard's entry of this publication: each radar's estimate, sigma and applied.
  static ordered_json historyEntry(const ordered_json& doc, const ordered_json& health,
                                   double unix_s) {
    ordered_json radars = ordered_json::array();
    for (const ordered_json& jr : doc["radars"])
      radars.push_back({{"id", jr["id"]},
                        {"estimate", jr["estimate"]},
                        {"sigma", jr["sigma"]},
                        {"applied", jr["applied"]}});
    return {{"seq", health["publications"]},
            {"time_s", doc["time_s"]},
            {"unix_s", unix_s},
            {"status", health["status"]},
            {"radars", radars}};
  }

  void operator()(const pipeline::Pipeline& p) {
    const pipeline::NetworkDiagnostics diag = p.diagnostics();
    const BiasEstimate e = pipeline::Pipeline::withheld(p.estimate(), diag);
    ordered_json doc = document(p, e, diag);
    std::vector<Report> plots(recent.begin(), recent.end());
    doc["geometry"] = report::registerGeometryJson(p, e, plots);
    const double unix_s =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    doc["published_unix_s"] = unix_s;
    ++publications;
    auto [h, healthy] = health(p, e, diag, doc);
    service::Publication pub;
    pub.sequence = publications;
    pub.history_entry = historyEntry(doc, h, unix_s).dump();
    pub.estimate_json = doc.dump();
    pub.health_json = h.dump();
    pub.healthy = healthy;
    pub.metrics = metrics(p, doc);
    if (std::isfinite(p.time())) {
      const double tod = std::fmod(std::fmod(p.time(), 86400.0) + 86400.0, 86400.0);
      const auto records = pipeline::asterix::cat063Records(p, e, sources, self, tod);
      pub.cat063 = pipeline::asterix::encodeCat063(records);
    }
    service.publish(std::move(pub));
    last_applied = e;
    if (compensated) {
      compensated->flush();
      if (!*compensated)
        throw OutputError("--compensated: writing " + args.compensated + " failed");
    }
  }
};

// The --compensated file: appended to when it exists (a restart goes on), else made with the
// reports format's header.
void openCompensated(Publisher& p, const std::string& path, const pipeline::Pipeline& pl) {
  if (path.empty()) return;
  checkOutputFile(path, "--compensated");
  const bool exists = std::filesystem::exists(path);
  p.compensated.emplace(path, std::ios::app | std::ios::binary);
  if (!*p.compensated) throw OutputError("--compensated: cannot open " + path);
  if (!exists) {
    std::ostringstream header;
    pipeline::writeReportsCsv(header, {}, pl.network().sites, true);
    *p.compensated << header.str();
  }
}

volatile std::sig_atomic_t g_signal = 0;

// The arguments' own rules, before any socket is opened.
void checkServeArgs(const ServeArgs& a, const pipeline::Sites& sites) {
  if (sites.radars.size() < 2)
    throw InputError("--sites", "registration needs at least 2 radars, the sites file has " +
                                    std::to_string(sites.radars.size()));
  if (!(a.publish_s > 0.0 && std::isfinite(a.publish_s)))
    throw InputError("--publish-s",
                     "must be a number of seconds > 0, got " + std::to_string(a.publish_s));
  if (!(a.reg.max_latency_s >= 0.0 && std::isfinite(a.reg.max_latency_s)))
    throw InputError("--max-latency-s", "must be a number of seconds >= 0, got " +
                                            std::to_string(a.reg.max_latency_s));
}

// The live registration (dynamic estimator, Mode S labels), resumed from --state if given.
void startRegistration(std::optional<pipeline::Registration>& reg, const pipeline::Network& net,
                       const RegisterArgs& r) {
  try {
    reg.emplace(net, std::make_shared<const AdditivePolarBias>(), registrationOptions(r));
    reg->start(true, false);
  } catch (const InputError& e) {
    throw underRegisterOption(e);
  }
}

// The ports bound, on stderr (a port 0 asked for is the one the system chose).
void announce(const ServeArgs& a, const service::Service& svc) {
  std::cerr << "radreg serve: http://" << a.http.substr(0, a.http.rfind(':')) << ":"
            << svc.httpPort() << "/ ; ASTERIX on";
  for (std::uint16_t port : svc.udpPorts()) std::cerr << " udp:" << port;
  std::cerr << std::endl;
}

// Closed by a signal: the state as it stands (before finish() decides what is pending), the
// last publication, and the final estimate on stdout.
void finishServe(const ServeArgs& a, pipeline::Pipeline& pl, Publisher& publish,
                 service::Service& svc) {
  // The last state: one that cannot be written now is this run's error (exit 3).
  if (!a.state.empty()) writeFileAtomic(a.state, pipeline::stateToJson(pl.state()));
  pl.finish();
  publish(pl);
  svc.stop();
  const pipeline::NetworkDiagnostics diag = pl.diagnostics();
  const BiasEstimate e = pipeline::Pipeline::withheld(pl.estimate(), diag);
  std::cout << publish.document(pl, e, diag).dump() << "\n";
  std::cerr << "radreg serve: stopped by signal " << g_signal << "\n";
}

}  // namespace

void runServe(ServeArgs a) {
  RegisterArgs& r = a.reg;
  r.estimator = "dynamic";  // the live feed's: plots each at its own time, by Mode S address
  const pipeline::Sites sites = loadSitesWatched(r.sites);
  checkServeArgs(a, sites);
  const std::vector<pipeline::AsterixSource> sources = sites.asterixSources();
  const pipeline::AsterixSource self = parseSacSic(a.sac_sic);
  if (a.web.empty()) a.web = dataFiles().web_dir;
  const service::ServiceOptions so = serviceOptions(a);
  if (!a.state.empty()) {
    checkOutputFile(a.state, "--state");
    if (std::filesystem::exists(a.state)) r.state_in = a.state;  // a restart resumes
  }
  const pipeline::Network net = networkOf(sites, r);
  std::optional<pipeline::Registration> reg;
  startRegistration(reg, net, r);
  service::Service svc(so);
  const std::optional<pipeline::GeodeticFrame> frame = sites.frame();
  pipeline::DatagramFeed feed(svc, "udp", net.sites, sources, frame ? &*frame : nullptr);
  pipeline::ReorderFeed reorder(feed, r.max_latency_s, a.max_held);
  Publisher publish{a, svc, feed,          reorder, sources,      self,        {},
                    0, 0.0, std::string(), 0,       std::nullopt, std::nullopt};
  publish.pipeline = &reg->pipeline();
  openCompensated(publish, a.compensated, reg->pipeline());
  // A state that cannot be written (a full disk) does not stop the service: it is told on
  // stderr, in /api/health (degraded) and /metrics, and tried again at the next publication.
  auto writeState = [&] {  // Pipeline::state() is not const: the registration's own
    if (a.state.empty()) return;
    try {
      writeFileAtomic(a.state, pipeline::stateToJson(reg->pipeline().state()));
      publish.state_error.clear();
    } catch (const OutputError& e) {
      if (publish.state_error.empty()) std::cerr << "radreg serve: warning: " << e.what() << "\n";
      publish.state_error = e.what();
      ++publish.state_failures;
    }
  };
  if (!r.state_in.empty())
    std::cerr << "radreg serve: resumed from " << a.state << " (report time "
              << reg->pipeline().time() << " s, " << reg->pipeline().counts().received
              << " reports)\n";
  publish(reg->pipeline());  // what is known before any datagram (a resumed state's estimate)
  svc.start([](int sig) { g_signal = sig; });
  announce(a, svc);
  using Clock = std::chrono::steady_clock;
  const auto period =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(a.publish_s));
  Clock::time_point next = Clock::now() + period;
  // Published between two batches, where the state is the one the run passes through anyway.
  auto on_batch = [&](pipeline::Pipeline& p) {
    const Clock::time_point now = Clock::now();
    if (now < next) return;
    p.flush();  // the complete batch, processed now rather than at the next item's add
    writeState();
    publish(p);
    publish.render_s = std::chrono::duration<double>(Clock::now() - now).count();
    next = Clock::now() + period;
  };
  // While no datagram comes: the counts of what came (plots of no radar of the sites, a
  // malformed datagram) are published all the same; the batch being collected waits for the
  // rest of its time, so neither it nor the state is touched.
  svc.setIdle(
      [&] {
        if (Clock::now() < next) return;
        publish(reg->pipeline());
        next = Clock::now() + period;
      },
      std::max(std::chrono::milliseconds(10),
               std::chrono::duration_cast<std::chrono::milliseconds>(period / 4)));
  reg->feed(
      reorder, {}, [&](const pipeline::RadarScan& s) { publish.scan(s); }, on_batch);
  finishServe(a, reg->pipeline(), publish, svc);
}

}  // namespace radreg::cli
