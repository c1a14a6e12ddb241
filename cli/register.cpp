#include "register.hpp"

#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>

#include "asterix_input.hpp"
#include "common.hpp"
#include "output.hpp"
#include "process.hpp"
#include "radreg/engine/compensation.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/pipeline/feed.hpp"
#include "radreg/pipeline/registration.hpp"
#include "radreg/pipeline/reports_csv.hpp"
#include "radreg/pipeline/state_io.hpp"
#include "radreg/pipeline/unit_check.hpp"
#include "radreg/report/report.hpp"
#include "radreg/sim/scenario_io.hpp"

namespace radreg::cli {

void addRegistrationTuning(CLI::App& cmd, RegisterArgs& a) {
  cmd.add_option("--process-noise", a.process_noise,
                 "dynamic: assumed horizontal white acceleration std of every target, m/s^2")
      ->capture_default_str()
      ->each([&a](const std::string&) { a.process_noise_given = true; });
  cmd.add_option("--time-stamps", a.time_stamps,
                 "How the radars stamp their reports: auto (told per radar: reports of one time "
                 "spread in azimuth are a scan), scan (every report of a scan at its time) or "
                 "plot (each at the time the beam passed it; the trackers take antenna "
                 "revolutions)")
      ->check(CLI::IsMember({"auto", "scan", "plot"}))
      ->capture_default_str();
  cmd.add_option("--checks", a.checks,
                 "Network checks: components, edges, consistency, bias-change and fit alarms "
                 "(auto: on for three radars or more; on; off)")
      ->check(CLI::IsMember({"auto", "on", "off"}));
  cmd.add_option("--window-s", a.window_s,
                 "Information older than about this many seconds stops counting (drifting "
                 "biases); 0: all counts")
      ->capture_default_str();
}

void addRegisterOptions(CLI::App& reg, RegisterArgs& a) {
  reg.add_option("--sites", a.sites,
                 "Sites file (YAML or JSON): a radars list with a scenario's radar keys; a "
                 "scenario file is one")
      ->required();
  reg.add_option("reports", a.reports,
                 "Reports CSV (time_s,radar,range_m,azimuth_deg,elevation_deg[,target]), or - "
                 "for standard input");
  reg.add_option("--asterix", a.asterix,
                 "An ASTERIX recording instead (CAT048 plots matched to the sites' sac_sic, "
                 "CAT021 ADS-B as reference positions; raw data blocks or final framing)");
  reg.add_option("--asterix-framing", a.framing,
                 "auto (detected from the first octets), raw, final or gps (a recorder's "
                 "2200-octet header, 10 octets after each block)")
      ->check(CLI::IsMember({"auto", "raw", "final", "gps"}))
      ->capture_default_str();
  reg.add_option("--estimator", a.estimator,
                 "pseudo (pseudo-measurements), dynamic (with the motion model; without labels "
                 "it takes the radars' plots labelled by the front end)")
      ->check(CLI::IsMember({"pseudo", "dynamic"}))
      ->capture_default_str();
  reg.add_option("--association", a.association,
                 "labels (the target column), estimated (local trackers and track-to-track "
                 "association), nearest (the naive baseline); default labels if the file has a "
                 "target column, else estimated")
      ->check(CLI::IsMember({"labels", "estimated", "nearest"}));
  reg.add_option("--fusion", a.fusion, "pseudo: auto, pairwise, exact, graph or naive")
      ->check(CLI::IsMember({"auto", "pairwise", "exact", "graph", "naive"}))
      ->capture_default_str();
  reg.add_option("--follow", a.follow,
                 "Print the estimate every this many seconds of report time as the reports "
                 "stream in (a live feed; a line of JSON each with --json)");
  reg.add_option("--max-latency-s", a.max_latency_s,
                 "With --follow: reports are held this many seconds of report time and released "
                 "in time order (radars whose feeds lag or interleave); one later than that is "
                 "counted late and not used")
      ->capture_default_str();
  addRegistrationTuning(reg, a);
  reg.add_option("--state-in", a.state_in,
                 "Resume from a state file written by --state-out (same sites, estimator, "
                 "fusion, window and association)");
  reg.add_option("--state-out", a.state_out,
                 "Write the estimator's state to this file at the end (JSON), to resume from or "
                 "to seed another run with --prior-from");
  reg.add_option("--prior-from", a.prior_from,
                 "Start from a saved state's estimate as the prior (its information and mean, "
                 "which already hold the sites file's prior_sigma: those are not added again)");
  reg.add_flag("--json", a.json, "Print the JSON report on stdout");
  reg.add_option("--out", a.out,
                 "Directory to write report.json, timeseries.csv, geometry.json and map.png into");
  reg.add_flag("--no-map", a.no_map, "With --out: no map.png");
  reg.add_option("--compensated", a.compensated,
                 "Write every report with the final estimate removed to this CSV file (the "
                 "reports format; times less an applied time offset; not with --follow)");
  a.python_opt = reg.add_option("--python", a.python, "Python interpreter with matplotlib")
                     ->capture_default_str();
}

// An error of the library's registration under the option the user typed.
InputError underRegisterOption(const InputError& e) {
  if (e.field() == "resume")
    return InputError("--state-in", std::string("--state-in: ") + e.what(), InputError::Verbatim{});
  if (e.field() == "prior_from")
    return InputError("--prior-from", std::string("--prior-from: ") + e.what(),
                      InputError::Verbatim{});
  return underOption(e, optionName(e.field()));
}

// The reorder window of a live feed and what it did.
nlohmann::ordered_json reorderJson(const pipeline::ReorderFeed& r) {
  const pipeline::ReorderFeed::Counts& c = r.counts();
  return {{"max_latency_s", r.maxLatency()},
          {"items", c.items},
          {"reordered", c.reordered},
          {"late", c.late},
          {"forced", c.forced}};
}

pipeline::PipelineState loadState(const std::string& path, const char* option) {
  checkInputFile(path, option, "state");
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(option, "'" + path + "': cannot open the state file");
  try {
    return pipeline::readState(f, path);
  } catch (const InputError& e) {
    throw InputError(option, std::string(option) + ": " + e.what(), InputError::Verbatim{});
  }
}

pipeline::RegistrationSettings registrationSettings(const RegisterArgs& a) {
  pipeline::RegistrationSettings s;
  s.estimator = a.estimator;
  s.association = a.association;
  s.fusion = a.fusion;
  s.time_stamps = a.time_stamps;
  s.checks = a.checks;
  s.window_s = a.window_s;
  s.process_noise = a.process_noise;
  return s;
}

pipeline::Network networkOf(const pipeline::Sites& sites, const RegisterArgs& a) {
  return pipeline::registrationNetwork(sites, registrationSettings(a));
}

pipeline::RegistrationOptions registrationOptions(const RegisterArgs& a) {
  pipeline::RegistrationSettings settings = registrationSettings(a);
  if (!a.process_noise_given) settings.process_noise.reset();  // the default, never refused
  pipeline::RegistrationOptions o;
  try {
    o = pipeline::registrationOptions(settings);
  } catch (const InputError& e) {
    throw underOption(e, optionName(e.field()));
  }
  if (!a.state_in.empty() && !a.prior_from.empty())
    throw InputError("--prior-from",
                     "give --state-in (continue a run) or --prior-from (a new run seeded by an "
                     "old estimate), not both");
  if (!a.prior_from.empty()) o.prior_from = loadState(a.prior_from, "--prior-from");
  if (!a.state_in.empty()) o.resume = loadState(a.state_in, "--state-in");
  return o;
}

namespace {

// What a run writes besides the report: the estimate after every time (timeseries.csv) and a
// sample of the reports for the map, every `stride`-th, the stride doubling whenever the
// sample exceeds its size, so that it spans the whole feed.
struct Outputs {
  std::optional<OutputDir> dir;
  std::ostringstream series;
  std::vector<Report> sample;
  std::size_t stride = 1, seen = 0;
  static constexpr std::size_t kMapPlots = 4000;
  // A reports CSV carries units in its column names: values in another unit are told.
  std::optional<pipeline::UnitCheck> units;
  // Every scan as the pipeline took it, for --compensated.
  bool keep_scans = false;
  std::vector<pipeline::RadarScan> kept;

  explicit Outputs(const RegisterArgs& a, const std::vector<RadarSite>& sites) {
    if (a.asterix.empty()) units.emplace(sites);
    keep_scans = !a.compensated.empty();
    if (a.out.empty()) return;
    dir.emplace(
        a.out, "--out",
        std::vector<std::string>{"report.json", "timeseries.csv", "geometry.json", "map.png"});
    series << "time_s";
    for (const auto& r : sites)
      for (int k = 0; k < kBiasDim; ++k)
        series << "," << r.id << "_" << componentUnits(r.measures, k).key;  // with its unit
    series << "\n";
  }
  void record(const pipeline::Pipeline& p) {
    if (!dir) return;
    const BiasEstimate e = p.estimate();
    series << p.time();
    for (int i = 0; i < static_cast<int>(e.mean.size()); ++i) {
      series << ",";
      if (!e.observable[i]) continue;
      const ComponentUnits u =
          componentUnits(p.network().sites[i / kBiasDim].measures, i % kBiasDim);
      series << (u.from_engine == 1.0 ? e.mean[i] : wrapAngle(e.mean[i]) * u.from_engine);
    }
    series << "\n";
  }
  void scan(const pipeline::RadarScan& s) {
    for (Report r : s.reports) {
      r.radar = s.radar;
      keep(r);
      if (units) units->observe(r);
    }
    if (keep_scans) kept.push_back(s);
  }
  void keep(const Report& r) {
    if (!dir || seen++ % stride != 0) return;
    sample.push_back(r);
    if (sample.size() < 2 * kMapPlots) return;
    std::vector<Report> half;
    for (std::size_t i = 0; i < sample.size(); i += 2) half.push_back(sample[i]);
    sample = std::move(half);
    stride *= 2;
  }
};

std::string reorderText(const pipeline::ReorderFeed& r) {
  const pipeline::ReorderFeed::Counts& c = r.counts();
  std::ostringstream os;
  os << "Reorder window " << r.maxLatency() << " s: " << c.items << " items, " << c.reordered
     << " put back in time order, " << c.late << " late (not used)";
  if (c.forced > 0) os << ", " << c.forced << " released early (the window was full)";
  os << ".\n";
  return os.str();
}

// Columns that look like another unit (pipeline/unit_check.hpp), as the document's `warnings`.
void addUnitWarnings(const pipeline::UnitCheck& units, nlohmann::ordered_json& doc) {
  const std::vector<std::string> w = units.warnings();
  if (!w.empty()) doc["warnings"] = w;
}

// The estimate every `follow` seconds of report time, as soon as a report past that time has
// come (the pipeline has then decided everything before it).
struct Follower {
  const RegisterArgs& args;
  const std::optional<pipeline::RecordingCounts>* asterix = nullptr;
  const std::optional<pipeline::ReorderFeed>* reorder = nullptr;
  const std::optional<pipeline::UnitCheck>* units = nullptr;
  double next_print = -std::numeric_limits<double>::infinity();

  void operator()(const pipeline::Pipeline& p) {
    if (!(args.follow > 0.0)) return;
    if (!std::isfinite(next_print)) next_print = p.time() + args.follow;
    if (p.time() < next_print) return;
    const pipeline::NetworkDiagnostics diag = p.diagnostics();
    const BiasEstimate e = pipeline::Pipeline::withheld(p.estimate(), diag);
    if (args.json) {
      auto j = report::registerJson(p, e, diag);
      j["time_s"] = p.time();
      if (asterix && *asterix) j["intake"]["asterix"] = asterixCountsJson(**asterix);
      if (reorder && *reorder) j["intake"]["reorder"] = reorderJson(**reorder);
      if (units && *units) addUnitWarnings(**units, j);
      std::cout << j.dump() << "\n";
    } else {
      std::cout << "t = " << p.time() << " s\n" << report::registerText(p, e, diag) << "\n";
    }
    std::cout.flush();
    next_print +=
        args.follow * std::max(1.0, std::floor((p.time() - next_print) / args.follow) + 1.0);
  }
};

// The report, the state file and the output folder once everything is registered.
void finish(const RegisterArgs& a, const pipeline::Pipeline& pl, const std::string& state_text,
            const std::optional<pipeline::RecordingCounts>& asterix,
            const std::optional<pipeline::ReorderFeed>& reorder, Outputs& outs,
            const std::string& source) {
  const std::optional<pipeline::UnitCheck>& units = outs.units;
  // Before the report's outputs: a state that cannot be written is an error of this run.
  if (!a.state_out.empty()) writeFileAtomic(a.state_out, state_text);
  const pipeline::NetworkDiagnostics diag = pl.diagnostics();
  const BiasEstimate e = pipeline::Pipeline::withheld(pl.estimate(), diag);
  auto doc = report::registerJson(pl, e, diag);
  if (asterix) doc["intake"]["asterix"] = asterixCountsJson(*asterix);
  if (reorder) doc["intake"]["reorder"] = reorderJson(*reorder);
  if (units) addUnitWarnings(*units, doc);
  if (outs.dir) {
    outs.dir->write("report.json", doc.dump(2) + "\n");
    outs.dir->write("timeseries.csv", outs.series.str());
    outs.dir->write("geometry.json",
                    report::registerGeometryJson(pl, e, outs.sample).dump(1) + "\n");
    ProcessResult plot;
    if (!a.no_map) plot = runProcess({a.python, a.map_script, outs.dir->staging().string()});
    outs.dir->commit();
    if (!a.no_map && !plot.ok())
      throw std::runtime_error("plotting the map failed (" + plot.describe() + "): " + a.python +
                               " " + a.map_script +
                               " (the JSON and CSV files are written; --no-map skips it)");
  }
  if (asterix && asterix->plots_used == 0 && asterix->references_used == 0)
    std::cerr << "radreg: warning: " << source
              << ": no CAT048 plot or CAT021 report could be used (" << asterix->plots << " plots, "
              << asterix->adsb << " ADS-B reports; " << skippedText(*asterix)
              << "): nothing was registered\n";
  else if (pl.counts().received == 0)
    std::cerr << "radreg: warning: " << source
              << " holds no report (a header and no rows): nothing was registered\n";
  if (units)
    for (const std::string& w : units->warnings())
      std::cerr << "radreg: warning: " << source << ": " << w << "\n";
  if (a.follow > 0.0 && a.json)
    std::cout << doc.dump() << "\n";
  else if (a.json)
    std::cout << doc.dump(2) << "\n";
  else
    std::cout << report::registerText(pl, e, diag) << (asterix ? asterixCountsText(*asterix) : "")
              << (reorder ? reorderText(*reorder) : "");
}

// A live ASTERIX feed is registered by the plots' Mode S addresses with the motion model,
// which takes plots each at its own time.
void checkLiveAsterix(const RegisterArgs& a, const pipeline::RegistrationOptions& o,
                      const std::optional<pipeline::asterix::Framing>& framing) {
  if (!framing)
    throw InputError("--asterix-framing",
                     "a live feed (--follow) cannot be detected before it has come: give raw or "
                     "final");
  if (o.pipeline.estimator.kind != pipeline::EstimatorKind::kDynamic ||
      (!a.association.empty() && a.association != "labels"))
    throw InputError("--follow",
                     "a live ASTERIX feed is registered by the plots' Mode S addresses with "
                     "--estimator dynamic (and --association labels, the default)");
}

// The reports or the recording: a regular file, or standard input ("-"), which may be a pipe.
// `source` is set to the name errors give.
std::istream* openInput(const RegisterArgs& a, std::ifstream& file, std::string& source) {
  const std::string input = a.asterix.empty() ? a.reports : a.asterix;
  checkInputFile(input, a.asterix.empty() ? "REPORTS" : "--asterix",
                 a.asterix.empty() ? "reports" : "recording");
  source = input == "-" ? std::string("(stdin)") : input;
  if (input == "-") return &std::cin;
  file.open(input, std::ios::binary);
  if (!file) throw InputError("(file)", input + ": cannot open the reports file");
  return &file;
}

// The whole input read at once: a reports CSV or an ASTERIX recording.
struct WholeInput {
  std::unique_ptr<pipeline::RecordedFeed> feed;
  bool together = false;  // the radars scan at the same times (scansTogether)
  std::optional<pipeline::RecordingCounts> asterix;
};
WholeInput readWhole(const RegisterArgs& a, std::istream& in, const std::string& source,
                     const pipeline::Sites& sites) {
  WholeInput w;
  bool labelled = false;
  std::vector<pipeline::RadarScan> scans;
  std::vector<pipeline::TimedReference> references;
  std::vector<pipeline::NorthMarker> north;
  if (!a.asterix.empty()) {
    pipeline::Recording rec = readAsterix(in, source, sites, parseFraming(a.framing));
    w.asterix = rec.counts;
    scans = std::move(rec.scans);
    references = std::move(rec.references);
    north = std::move(rec.north);
    labelled = rec.labelled;
  } else {
    scans = pipeline::readReportsCsv(in, source, sites.sites(), &labelled);
  }
  w.together = pipeline::scansTogether(scans);
  w.feed = std::make_unique<pipeline::RecordedFeed>(std::move(scans), std::move(references),
                                                    labelled, std::move(north));
  return w;
}

// The arguments' own rules, before anything is read.
void checkRegisterArgs(const RegisterArgs& a, const pipeline::Sites& sites) {
  if (sites.radars.size() < 2)
    throw InputError("--sites", "registration needs at least 2 radars, the sites file has " +
                                    std::to_string(sites.radars.size()));
  if (!(a.follow >= 0.0 && std::isfinite(a.follow)))
    throw InputError("--follow",
                     "must be a number of seconds >= 0, got " + std::to_string(a.follow));
  if (!(a.max_latency_s >= 0.0 && std::isfinite(a.max_latency_s)))
    throw InputError("--max-latency-s",
                     "must be a number of seconds >= 0, got " + std::to_string(a.max_latency_s));
  if (a.reports.empty() == a.asterix.empty())
    throw InputError("reports", "give a reports CSV file (or -) or --asterix FILE");
  if (!a.compensated.empty() && a.follow > 0.0)
    throw InputError("--compensated",
                     "needs the whole input: the final estimate is removed from every report "
                     "(not with --follow)");
}

// The reports with the final estimate's applied components removed (the estimate withheld
// when the checks or the divergence guard say so), in the reports format: what a tracker
// downstream would take. A 2-D radar's report keeps its flight level.
void writeCompensated(const std::string& path, const pipeline::Pipeline& p,
                      std::vector<pipeline::RadarScan> scans) {
  const BiasEstimate e = pipeline::Pipeline::withheld(p.estimate(), p.diagnostics());
  bool labels = false;
  for (pipeline::RadarScan& s : scans) {
    labels = labels || !s.labels.empty();
    for (Report& r : s.reports) {
      r.radar = s.radar;
      r.polar = p.compensate(r, e);
    }
    s.time_s = compensatedTime(e, s.radar, s.time_s);
  }
  std::ostringstream csv;
  pipeline::writeReportsCsv(csv, scans, p.network().sites, labels);
  writeFileAtomic(path, csv.str());
}

}  // namespace

void runRegister(RegisterArgs a) {
  if (a.python_opt && *a.python_opt) checkExecutable(a.python, "--python");
  const pipeline::Sites sites = loadSitesWatched(a.sites);
  checkRegisterArgs(a, sites);
  const pipeline::Network net = networkOf(sites, a);
  const pipeline::RegistrationOptions ro = registrationOptions(a);
  std::optional<pipeline::Registration> reg;
  try {
    reg.emplace(net, std::make_shared<const AdditivePolarBias>(), ro);
  } catch (const InputError& e) {
    throw underRegisterOption(e);
  }
  if (!a.state_out.empty()) checkOutputFile(a.state_out, "--state-out");
  if (!a.compensated.empty()) checkOutputFile(a.compensated, "--compensated");
  Outputs outs(a, net.sites);
  std::ifstream file;
  std::string source;
  std::istream* in = openInput(a, file, source);
  std::optional<pipeline::RecordingCounts> asterix;
  std::optional<pipeline::ReorderFeed> reorder;
  Follower follower{a, &asterix, &reorder, &outs.units};
  auto on_time = [&](const pipeline::Pipeline& p) {
    outs.record(p);
    follower(p);
  };
  auto on_scan = [&](const pipeline::RadarScan& s) { outs.scan(s); };
  auto start = [&](bool labelled, bool together) {
    try {
      reg->start(labelled, together);
    } catch (const InputError& e) {
      throw underRegisterOption(e);
    }
  };
  std::unique_ptr<pipeline::Feed> feed;
  const std::optional<pipeline::GeodeticFrame> frame = sites.frame();  // outlives the feeds
  std::optional<pipeline::AsterixStreamFeed>* live = nullptr;
  std::optional<pipeline::AsterixStreamFeed> live_feed;
  if (a.follow > 0.0 && !a.asterix.empty()) {
    const auto framing = parseFraming(a.framing);
    checkLiveAsterix(a, ro, framing);
    live_feed.emplace(*in, source, net.sites, sites.asterixSources(), frame ? &*frame : nullptr,
                      *framing);
    live = &live_feed;
    start(true, false);
  } else if (a.follow > 0.0) {
    feed = std::make_unique<pipeline::CsvFeed>(*in, source, net.sites);
    start(feed->labelled(), false);
  } else {
    WholeInput whole = readWhole(a, *in, source, sites);
    asterix = whole.asterix;
    start(whole.feed->labelled(), whole.together);
    feed = std::move(whole.feed);
  }
  // A live feed goes through the reorder window.
  if (a.follow > 0.0)
    reorder.emplace(live ? static_cast<pipeline::Feed&>(**live) : *feed, a.max_latency_s);
  pipeline::Feed& input = reorder ? static_cast<pipeline::Feed&>(*reorder) : *feed;
  if (live) {
    auto on_live = [&](const pipeline::Pipeline& p) {
      asterix = (*live)->counts();
      on_time(p);
    };
    reg->feed(input, on_live, on_scan);
    asterix = (*live)->counts();
  } else {
    reg->feed(input, on_time, on_scan);
  }
  pipeline::Pipeline& pl = reg->pipeline();
  std::string state_text;  // taken before finish(), which decides pending reports
  if (!a.state_out.empty()) state_text = pipeline::stateToJson(pl.state());
  pl.finish();
  outs.record(pl);
  finish(a, pl, state_text, asterix, reorder, outs, source);
  if (!a.compensated.empty()) writeCompensated(a.compensated, pl, std::move(outs.kept));
}

}  // namespace radreg::cli
