// radreg: the command-line client of the registration library.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <random>
#include <set>
#include <stdexcept>

#include "asterix_input.hpp"
#include "campaign.hpp"
#include "common.hpp"
#include "output.hpp"
#include "paper.hpp"
#include "process.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/pipeline/asterix.hpp"
#include "radreg/pipeline/asterix_recording.hpp"
#include "radreg/pipeline/reports_csv.hpp"
#include "radreg/pipeline/state_io.hpp"
#include "radreg/sim/asterix_writer.hpp"
#include "radreg/sim/campaign.hpp"
#include "radreg/sim/generator.hpp"
#include "radreg/sim/monte_carlo.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "radreg/sim/sweep.hpp"
#include "register.hpp"
#include "report.hpp"

namespace {

using radreg::cli::kExitBadInput;
using radreg::cli::kExitInternal;
using radreg::cli::kExitOk;
using radreg::cli::kExitOutput;
using radreg::cli::optionName;
using radreg::cli::underOption;

// A one-line progress counter on stderr, only when stderr is a terminal.
radreg::sim::ProgressFn makeProgress(bool quiet, const std::string& label) {
  if (quiet || !isatty(fileno(stderr))) return {};
  auto mu = std::make_shared<std::mutex>();
  return [mu, label](int done, int total) {
    std::lock_guard<std::mutex> lock(*mu);
    std::fprintf(stderr, "\r%s: run %d/%d", label.c_str(), done, total);
    if (done == total) std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
  };
}

// The campaign's progress on stderr, only when stderr is a terminal: runs done of the total
// and the time left at the rate so far.
radreg::sim::CampaignProgressFn makeCampaignProgress(bool quiet, const std::string& label) {
  if (quiet || !isatty(fileno(stderr))) return {};
  const auto start = std::chrono::steady_clock::now();
  return [start, label](std::int64_t done, std::int64_t total) {
    const double s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "\r\033[K%s: run %lld/%lld", label.c_str(), static_cast<long long>(done),
                 static_cast<long long>(total));
    if (done > 0 && done < total) {
      const long left =
          std::lround(s * static_cast<double>(total - done) / static_cast<double>(done));
      std::fprintf(stderr, ", %ld:%02ld left", left / 60, left % 60);
    }
    if (done == total) std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
  };
}

// <prefix>/share/radreg when the tool runs installed as <prefix>/bin/radreg; empty otherwise.
std::filesystem::path installedDataDir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const auto dir = exe.parent_path().parent_path() / RADREG_INSTALL_DATA_SUBDIR;
  return std::filesystem::exists(dir / "scenarios", ec) ? dir : std::filesystem::path{};
}

// A seed as typed: digits only (CLI11 would wrap "-5" to 2^64 - 5).
std::uint64_t parseSeed(const std::string& text, const std::string& option) {
  const auto bad = [&] {
    return radreg::InputError(option,
                              "must be a whole number in [0, 2^64 - 1], got '" + text + "'");
  };
  if (text.empty() || text.size() > 20) throw bad();
  unsigned long long v = 0;
  for (char c : text) {
    if (c < '0' || c > '9') throw bad();
    const auto d = static_cast<unsigned long long>(c - '0');
    if (v > (~0ULL - d) / 10) throw bad();
    v = v * 10 + d;
  }
  return v;
}

radreg::sim::Scenario loadWatched(const std::string& path) {
  return radreg::cli::loadScenarioWatched(path);
}

struct StudyArgs {
  int runs = 100, threads = 0;
  std::string seed_text, jacobian = "fused", fusion = "auto", estimator = "pseudo",
                         association = "estimated";
  double process_noise = 0.0, process_noise_scale = 1.0, window_s = 0.0;
  CLI::Option *seed = nullptr, *process_noise_opt = nullptr, *process_noise_scale_opt = nullptr;
};

void addStudyOptions(CLI::App* cmd, StudyArgs& a) {
  cmd->add_option("--runs", a.runs, "Monte Carlo runs")->capture_default_str();
  a.seed = cmd->add_option("--seed", a.seed_text,
                           "Seed of the study, 0 .. 2^64-1 (default: the scenario's)");
  cmd->add_option("--threads", a.threads, "Worker threads (0: all cores, 1: serial)")
      ->capture_default_str();
  cmd->add_option("--jacobian", a.jacobian,
                  "Where Jacobians are evaluated: fused (bias-corrected fused position, "
                  "re-linearised) or measured (the seed's literal recipe)")
      ->check(CLI::IsMember({"fused", "measured"}))
      ->capture_default_str();
  cmd->add_option("--fusion", a.fusion,
                  "How shared observations are fused: auto (pairwise for two radars, else graph), "
                  "pairwise, exact (reference), graph (production), naive (all pairs as "
                  "independent, over-confident)")
      ->check(CLI::IsMember({"auto", "pairwise", "exact", "graph", "naive"}))
      ->capture_default_str();
  cmd->add_option("--estimator", a.estimator,
                  "pseudo (the seed's pseudo-measurements), dynamic (per-target information "
                  "filters with the constant-velocity motion model; with estimated association "
                  "it takes the radars' plots labelled by the front end), "
                  "askf (augmented-state Kalman filter over all targets: the classical reference)")
      ->check(CLI::IsMember({"pseudo", "dynamic", "askf"}))
      ->capture_default_str();
  a.process_noise_opt =
      cmd->add_option("--process-noise", a.process_noise,
                      "dynamic/askf: assumed horizontal white acceleration std, m/s^2, for every "
                      "target (default: each target's true motion in the scenario)");
  a.process_noise_scale_opt =
      cmd->add_option("--process-noise-scale", a.process_noise_scale,
                      "dynamic/askf: multiplies the scenario-matched process noise (0.1: ten "
                      "times too small)")
          ->capture_default_str();
  cmd->add_option("--association", a.association,
                  "Which reports are the same aircraft: estimated (local trackers and "
                  "track-to-track association), truth (simulator labels), nearest (bias-unaware "
                  "nearest neighbour)")
      ->capture_default_str();
  cmd->add_option("--window-s", a.window_s,
                  "Information older than about this many seconds stops counting (drifting "
                  "biases); 0: all counts")
      ->capture_default_str();
}

// The study's options as typed, checked under the names the user typed.
radreg::sim::MonteCarloOptions studyOptions(const StudyArgs& a, bool time_series) {
  radreg::sim::MonteCarloOptions mc;
  mc.runs = a.runs;
  mc.threads = a.threads;
  if (*a.seed) mc.seed = parseSeed(a.seed_text, "--seed");
  mc.estimator =
      a.jacobian == "fused" ? radreg::PairwiseOptions{} : radreg::PairwiseOptions::seedLiteral();
  mc.time_series = time_series;
  mc.fusion = radreg::sim::parseFusion(a.fusion);
  mc.estimator_kind = radreg::sim::parseEstimatorKind(a.estimator);
  if (*a.process_noise_opt) mc.process_noise_mps2 = a.process_noise;
  if (*a.process_noise_scale_opt) mc.process_noise_scale = a.process_noise_scale;
  mc.window_s = a.window_s;
  mc.association.mode =
      radreg::association::associationModeFromString(a.association, "--association");
  try {
    mc.validate();
  } catch (const radreg::InputError& e) {
    throw underOption(e, optionName(e.field()));
  }
  return mc;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "radreg: registration of 3-D radar networks (estimation and removal of range, "
      "azimuth and elevation biases)"};
  app.require_subcommand(1);
  app.fallthrough();  // -q and -v work before or after the subcommand
  bool quiet = false, verbose = false;
  app.add_flag("-q,--quiet", quiet, "No progress display");
  app.add_flag("-v,--verbose", verbose, "Debug logging on stderr");

  // run
  auto* run = app.add_subcommand("run", "Monte Carlo registration study of a scenario");
  std::string run_scenario, run_out;
  run->add_option("scenario", run_scenario, "Scenario file (.yaml or .json)")->required();
  StudyArgs run_args;
  addStudyOptions(run, run_args);
  bool json = false;
  run->add_flag("--json", json, "Print the JSON report on stdout");
  run->add_option("--out", run_out,
                  "Directory to write report.json, timeseries.csv, geometry.json and map.png into");
  bool no_map = false;
  run->add_flag("--no-map", no_map, "With --out: no map.png");
  std::string python = "/usr/bin/python3";
  run->add_option("--python", python, "Python interpreter with matplotlib")->capture_default_str();

  // campaign
  auto* campaign = app.add_subcommand(
      "campaign",
      "Monte Carlo studies of many scenarios at once, in one process or over the processes of "
      "an MPI job (mpirun -np P radreg campaign ...); each scenario's report is that of run");
  std::vector<std::string> campaign_scenarios;
  std::string campaign_out;
  campaign->add_option("scenarios", campaign_scenarios, "Scenario files (.yaml or .json)")
      ->required();
  StudyArgs campaign_args;
  addStudyOptions(campaign, campaign_args);
  bool campaign_json = false, campaign_no_plot = false;
  campaign->add_flag("--json", campaign_json,
                     "Print {\"scenarios\": [report, ...]} on stdout, in the order given");
  campaign->add_option("--out", campaign_out,
                       "Directory to write a folder per scenario (report.json, timeseries.csv, "
                       "geometry.json), summary.csv and summary.png into");
  campaign->add_flag("--no-plot", campaign_no_plot, "With --out: no summary.png");
  campaign->add_option("--python", python, "Python interpreter with matplotlib")
      ->capture_default_str();

  // simulate
  auto* simulate = app.add_subcommand(
      "simulate",
      "Write one run of a scenario's radar reports as CSV or ASTERIX (what register reads)");
  std::string sim_scenario, sim_reports, sim_seed_text, sim_asterix, sim_framing = "raw";
  bool sim_labels = false;
  simulate->add_option("scenario", sim_scenario, "Scenario file (.yaml or .json)")->required();
  simulate->add_option("--reports", sim_reports, "Output CSV file, or - for standard output");
  simulate->add_option("--asterix", sim_asterix,
                       "Output ASTERIX recording: CAT048 plots (every radar needs sac_sic), "
                       "with Mode S addresses for real targets, and CAT021 ADS-B reports of "
                       "the cooperative targets");
  simulate
      ->add_option("--asterix-framing", sim_framing,
                   "raw (a concatenation of data blocks) or final (each block in an "
                   "envelope with its time, as recorders write)")
      ->check(CLI::IsMember({"raw", "final"}))
      ->capture_default_str();
  simulate->add_flag("--labels", sim_labels,
                     "Add a target column (the scenario target's index; empty for clutter): the "
                     "data `run --association truth` uses; without it, the data of `run "
                     "--association estimated`");
  auto* sim_seed_opt =
      simulate->add_option("--seed", sim_seed_text,
                           "Seed of the study, 0 .. 2^64-1 (default: the scenario's); the "
                           "reports are those of its run 0");

  // register
  auto* reg = app.add_subcommand("register",
                                 "Estimate the radars' biases from a reports file or a live feed");
  radreg::cli::RegisterArgs reg_args;
  radreg::cli::addRegisterOptions(*reg, reg_args);

  // bound
  auto* bound = app.add_subcommand("bound", "Static and dynamic Cramer-Rao bounds of a scenario");
  std::string bound_scenario;
  bool bound_json = false;
  bound->add_option("scenario", bound_scenario, "Scenario file (.yaml or .json)")->required();
  bound->add_flag("--json", bound_json, "Print JSON on stdout");

  // paper
  auto* paper = app.add_subcommand("paper", "Reproduce the seed paper's sections 4.2 and 4.3");
  radreg::cli::PaperOptions po;
  const auto data = installedDataDir();
  po.scenario_dir = data.empty() ? RADREG_SOURCE_SCENARIO_DIR : (data / "scenarios").string();
  po.plot_script = data.empty() ? RADREG_SOURCE_PLOT_SCRIPT : (data / "plot_paper.py").string();
  const std::string map_script =
      data.empty() ? RADREG_SOURCE_MAP_SCRIPT : (data / "plot_map.py").string();
  const std::string campaign_plot_script =
      data.empty() ? RADREG_SOURCE_CAMPAIGN_SCRIPT : (data / "plot_campaign.py").string();
  paper->add_option("--runs", po.runs, "Monte Carlo runs per scenario")->capture_default_str();
  paper->add_option("--threads", po.threads, "Worker threads (0: all cores)")
      ->capture_default_str();
  paper->add_option("--out", po.out_dir, "Output directory")->capture_default_str();
  paper->add_option("--scenarios", po.scenario_dir, "Directory of the paper scenarios")
      ->capture_default_str();
  paper->add_option("--python", po.python, "Python interpreter with matplotlib")
      ->capture_default_str();
  bool no_plots = false;
  paper->add_flag("--no-plots", no_plots, "Write the CSV files only");

  // generate
  auto* gen = app.add_subcommand("generate", "Write a synthetic network scenario");
  auto* grid = gen->add_subcommand("grid", "A grid of radars with random targets");
  gen->require_subcommand(1);
  radreg::sim::GridOptions go;
  std::string gen_out;
  double spacing_km = 100.0, coverage_km = 150.0;
  grid->add_option("--radars", go.radars, "Number of radars")->capture_default_str();
  grid->add_option("--targets", go.targets, "Number of targets")->capture_default_str();
  grid->add_option("--spacing-km", spacing_km, "Grid spacing")->capture_default_str();
  grid->add_option("--coverage-km", coverage_km, "Radar coverage (max range)")
      ->capture_default_str();
  grid->add_option("--duration", go.duration_s, "Duration, s")->capture_default_str();
  grid->add_option("--seed", go.seed, "Seed")->capture_default_str();
  grid->add_option("--out", gen_out, "Output file (.yaml)")->required();
  auto* sweep = gen->add_subcommand(
      "sweep", "A family of scenario files from a base scenario and a grid of parameters");
  std::string sweep_base, sweep_out;
  std::vector<std::string> sweep_params;
  sweep->add_option("base", sweep_base, "Base scenario file (.yaml or .json)")->required();
  sweep
      ->add_option("--param", sweep_params,
                   "NAME=V1,V2,... or NAME=FROM:TO:STEP, repeatable (every combination): "
                   "baseline_km, duration_s, period_s, seed, sigma_range_m, sigma_azimuth_deg, "
                   "sigma_elevation_deg, sigma_height_m, bias_range_m, bias_azimuth_deg, "
                   "bias_elevation_deg, bias_height_m, bias_range_gain, bias_time_offset_s, "
                   "clutter_per_scan, detection_probability; a radar's on every radar, or on one "
                   "as ID.NAME (R2.bias_azimuth_deg=0.1,0.3)")
      ->required();
  sweep->add_option("--out", sweep_out, "Folder to write the scenario files into")->required();
  std::vector<double> gen_wgs84;
  grid->add_option("--wgs84", gen_wgs84,
                   "LAT LON: the grid on the WGS-84 ellipsoid, its first radar at (LAT, LON) deg, "
                   "every radar in its own tangent plane, targets on great circles")
      ->expected(2);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitBadInput;
  }

  radreg::cli::installSignalCleanup();
  auto logger = spdlog::stderr_color_mt("radreg");
  spdlog::set_default_logger(logger);
  spdlog::set_level(verbose ? spdlog::level::debug : spdlog::level::warn);

  // A campaign's processes: they outlive the try block, so that a failure on one rank can end
  // the others (MPI_Abort) before this process leaves.
  std::unique_ptr<radreg::cli::CampaignRunner> runner;
  auto fail = [&](int code) {
    if (runner) runner->abortJob(code);
    return code;
  };
  try {
    // An interpreter that cannot run is found now, not after the whole run.
    for (auto* sub : {run, campaign})
      if (*sub && sub->count("--python") > 0) radreg::cli::checkExecutable(python, "--python");
    if (*reg && reg->count("--python") > 0)
      radreg::cli::checkExecutable(reg_args.python, "--python");
    if (*paper && paper->count("--python") > 0) radreg::cli::checkExecutable(po.python, "--python");
    if (*run) {
      const radreg::sim::Scenario sc = loadWatched(run_scenario);
      // The options are checked under the names the user typed, before any output is made.
      const radreg::sim::MonteCarloOptions mc = studyOptions(run_args, !run_out.empty());
      // Checked before the runs, not after them.
      std::optional<radreg::cli::OutputDir> out;
      if (!run_out.empty())
        out.emplace(run_out, "--out",
                    std::vector<std::string>{"report.json", "timeseries.csv", "fused_picture.csv",
                                             "fused_picture_before.csv", "geometry.json", "map.png",
                                             "picture.png"});
      spdlog::debug("running {} runs of {}", mc.runs, sc.name);
      const auto summary = radreg::sim::runMonteCarlo(sc, mc, makeProgress(quiet, sc.name));
      spdlog::debug("{}", summary.briefReport());
      const auto doc = radreg::cli::runJson(summary);
      if (out) {
        out->write("report.json", doc.dump(2) + "\n");
        out->write("timeseries.csv", radreg::cli::timeSeriesCsv(summary));
        if (summary.association.enabled) {
          auto picture = [](const std::vector<std::array<double, 5>>& rows) {
            std::ostringstream p;
            p << "time_s,x_m,y_m,z_m,tracks_fused\n";
            for (const auto& r : rows)
              p << r[0] << "," << r[1] << "," << r[2] << "," << r[3] << "," << r[4] << "\n";
            return p.str();
          };
          out->write("fused_picture.csv", picture(summary.association.picture_run0));
          out->write("fused_picture_before.csv", picture(summary.association.picture_before_run0));
        }
        out->write("geometry.json", radreg::cli::geometryJson(sc).dump(1) + "\n");
        radreg::cli::ProcessResult plot;
        if (!no_map) plot = radreg::cli::runProcess({python, map_script, out->staging().string()});
        out->commit();
        if (!no_map && !plot.ok())
          throw std::runtime_error("plotting the map failed (" + plot.describe() + "): " + python +
                                   " " + map_script +
                                   " (the JSON and CSV files are written; --no-map skips it)");
      }
      if (json)
        std::cout << doc.dump(2) << "\n";
      else
        std::cout << radreg::cli::runText(sc, summary);
    } else if (*campaign) {
      runner = std::make_unique<radreg::cli::CampaignRunner>(&argc, &argv);
      const std::vector<std::string> folders = radreg::cli::campaignFolders(campaign_scenarios);
      std::vector<radreg::sim::Scenario> scenarios;
      std::vector<radreg::sim::MonteCarloStudy> studies;
      std::optional<radreg::cli::OutputDir> summary_out;
      std::vector<std::unique_ptr<radreg::cli::OutputDir>> outs;
      // Every file and option is checked on every process before any run starts; one failure
      // anywhere ends the job on all of them.
      runner->setUp([&] {
        const radreg::sim::MonteCarloOptions mc =
            studyOptions(campaign_args, !campaign_out.empty());
        for (const std::string& file : campaign_scenarios) {
          radreg::sim::Scenario sc = loadWatched(file);
          try {
            studies.emplace_back(sc, mc);
          } catch (const radreg::InputError& e) {
            throw radreg::InputError(e.field(), file + ": " + e.what(),
                                     radreg::InputError::Verbatim{});
          }
          scenarios.push_back(std::move(sc));
        }
        if (runner->root() && !campaign_out.empty()) {
          summary_out.emplace(campaign_out, "--out",
                              std::vector<std::string>{"summary.csv", "summary.png"});
          for (const std::string& f : folders)
            outs.push_back(std::make_unique<radreg::cli::OutputDir>(
                std::filesystem::path(campaign_out) / f, "--out",
                std::vector<std::string>{"report.json", "timeseries.csv", "geometry.json"}));
        }
      });
      radreg::sim::Campaign c(std::move(studies));
      const auto summaries =
          runner->run(c, campaign_args.threads, makeCampaignProgress(quiet, "campaign"));
      if (!summaries) return kExitOk;  // another rank reports
      nlohmann::ordered_json doc;
      doc["scenarios"] = nlohmann::ordered_json::array();
      for (std::size_t i = 0; i < summaries->size(); ++i) {
        doc["scenarios"].push_back(radreg::cli::runJson((*summaries)[i]));
        if (outs.empty()) continue;
        outs[i]->write("report.json", doc["scenarios"].back().dump(2) + "\n");
        outs[i]->write("timeseries.csv", radreg::cli::timeSeriesCsv((*summaries)[i]));
        outs[i]->write("geometry.json", radreg::cli::geometryJson(scenarios[i]).dump(1) + "\n");
        outs[i]->commit();
      }
      if (summary_out) {
        summary_out->write("summary.csv", radreg::cli::campaignCsv(folders, *summaries));
        radreg::cli::ProcessResult plot;
        if (!campaign_no_plot)
          plot = radreg::cli::runProcess(
              {python, campaign_plot_script, summary_out->staging().string()});
        summary_out->commit();
        if (!campaign_no_plot && !plot.ok())
          throw std::runtime_error("plotting the summary failed (" + plot.describe() +
                                   "): " + python + " " + campaign_plot_script +
                                   " (the JSON and CSV files are written; --no-plot skips it)");
      }
      if (campaign_json)
        std::cout << doc.dump(2) << "\n";
      else
        std::cout << radreg::cli::campaignText(folders, *summaries);
    } else if (*simulate) {
      if (sim_reports.empty() && sim_asterix.empty())
        throw radreg::InputError("--reports", "give --reports FILE.csv, --asterix FILE, or both");
      if (!sim_reports.empty() && sim_reports != "-")
        radreg::cli::checkOutputFile(sim_reports, "--reports");
      if (!sim_asterix.empty()) radreg::cli::checkOutputFile(sim_asterix, "--asterix");
      const radreg::sim::Scenario sc = loadWatched(sim_scenario);
      const std::uint64_t seed = *sim_seed_opt ? parseSeed(sim_seed_text, "--seed") : sc.seed;
      const std::uint64_t run_seed = radreg::sim::runSeed(seed, 0);
      const radreg::AdditivePolarBias model;
      std::vector<radreg::pipeline::RadarScan> scans;
      if (sim_labels && sc.synchronous()) {  // what the direct path of `run` reads
        std::mt19937_64 rng(run_seed);
        for (const radreg::Scan& s : radreg::sim::simulateRun(sc, model, rng).scans)
          for (auto& rs : radreg::sim::radarScansOf(s)) scans.push_back(std::move(rs));
      } else {  // each radar at its own times, with clutter: what the trackers of `run` read
        for (const auto& s : radreg::sim::simulateRadarScans(sc, model, run_seed))
          scans.push_back(s);  // the pipeline's scan, without the truth beside it
      }
      bool cooperative = false;
      for (const auto& t : sc.targets) cooperative = cooperative || t.reference_sigma_m > 0.0;
      if (!sim_asterix.empty()) {
        // Real targets carry their Mode S address whatever --labels says (the scans hold the
        // truth labels either way): a recording has them.
        const auto rec = radreg::sim::asterixRecording(
            sc, scans, radreg::sim::simulatedReferences(sc, model, run_seed));

        const std::vector<std::uint8_t> out =
            sim_framing == "final" ? radreg::pipeline::asterix::wrapFinal(rec.bytes) : rec.bytes;
        radreg::cli::writeFileAtomic(sim_asterix, std::string(out.begin(), out.end()));
        std::cerr << "Wrote " << sim_asterix << ": " << rec.plots << " CAT048 plots of "
                  << sc.radars.size() << " radars and " << rec.adsb
                  << " CAT021 ADS-B reports (run 0 of seed " << seed << ")\n";
      }
      if (sim_reports.empty()) {
        radreg::cli::flushStdout();
        return kExitOk;
      }
      if (cooperative)
        spdlog::warn(
            "the cooperative targets' own position reports are not written (the CSV "
            "holds radar reports only)");
      std::ostringstream csv;
      radreg::pipeline::writeReportsCsv(csv, scans, sc.sites(), sim_labels);
      std::size_t n = 0;
      for (const auto& s : scans) n += s.reports.size();
      if (sim_reports == "-") {
        std::cout << csv.str();
      } else {
        radreg::cli::writeFileAtomic(sim_reports, csv.str());
        std::cerr << "Wrote " << sim_reports << ": " << n << " reports of " << sc.radars.size()
                  << " radars (run 0 of seed " << seed << ")\n";
      }
    } else if (*reg) {
      reg_args.map_script = map_script;
      radreg::cli::runRegister(reg_args);
    } else if (*bound) {
      const radreg::sim::Scenario sc = loadWatched(bound_scenario);
      const auto b = radreg::sim::computeBounds(sc, radreg::AdditivePolarBias{});
      if (bound_json)
        std::cout << radreg::cli::boundJson(sc, b).dump(2) << "\n";
      else
        std::cout << radreg::cli::boundText(sc, b);
    } else if (*gen && *sweep) {
      const radreg::sim::Scenario base = loadWatched(sweep_base);
      std::vector<radreg::sim::SweepAxis> axes;
      for (const std::string& p : sweep_params)
        axes.push_back(radreg::sim::parseSweepAxis(p, "--param"));
      std::vector<radreg::sim::SweepPoint> points;
      try {
        points = radreg::sim::sweepScenarios(base, axes);
      } catch (const radreg::InputError& e) {
        throw radreg::InputError("--param", std::string("--param: ") + e.what(),
                                 radreg::InputError::Verbatim{});
      }
      const std::filesystem::path dir(sweep_out);
      std::error_code ec;
      if (std::filesystem::exists(dir) && !std::filesystem::is_directory(dir))
        throw radreg::InputError("--out", "'" + sweep_out + "' exists and is not a folder");
      std::filesystem::create_directories(dir, ec);
      if (ec)
        throw radreg::InputError("--out", "cannot create '" + sweep_out + "': " + ec.message());
      // Every file is named and checked before the first is written: two points of one name
      // (a value given twice) would write one file and count two.
      std::vector<std::filesystem::path> paths;
      std::set<std::string> seen;
      for (const auto& p : points) {
        std::string file = p.name;
        for (char& c : file)
          if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'))
            c = '_';
        if (!seen.insert(file).second)
          throw radreg::InputError("--param", "two scenarios of the sweep would both be named '" +
                                                  file + ".yaml' (a value given twice?)");
        paths.push_back(radreg::cli::checkOutputFile(dir / (file + ".yaml"), "--out"));
      }
      for (std::size_t i = 0; i < points.size(); ++i) {
        radreg::cli::writeFileAtomic(paths[i], radreg::sim::toYaml(points[i].scenario));
        std::cout << paths[i].string() << "\n";
      }
      std::cerr << "Wrote " << points.size() << " scenarios into " << sweep_out << "\n";
    } else if (*gen) {
      go.spacing_m = spacing_km * 1000.0;
      go.coverage_m = coverage_km * 1000.0;
      if (!gen_wgs84.empty()) {
        go.wgs84_origin = radreg::pipeline::Geodetic{gen_wgs84[0], gen_wgs84[1], 0.0};
        try {
          go.wgs84_origin->validate("--wgs84");
        } catch (const radreg::InputError& e) {
          throw radreg::InputError("--wgs84", e.what(), radreg::InputError::Verbatim{});
        }
      }
      try {
        go.validate();
      } catch (const radreg::InputError& e) {
        static const std::map<std::string, std::string> kOption = {{"spacing_m", "--spacing-km"},
                                                                   {"coverage_m", "--coverage-km"},
                                                                   {"duration_s", "--duration"}};
        const auto it = kOption.find(e.field());
        throw underOption(e, it != kOption.end() ? it->second : optionName(e.field()));
      }
      radreg::cli::checkOutputFile(gen_out, "--out");
      const auto sc = radreg::sim::gridScenario(go);
      radreg::cli::writeFileAtomic(gen_out, radreg::sim::toYaml(sc));
      std::cout << "Wrote " << gen_out << ": " << sc.radars.size() << " radars, "
                << sc.targets.size() << " targets\n";
    } else if (*paper) {
      po.plots = !no_plots;
      po.quiet = quiet;
      runner = std::make_unique<radreg::cli::CampaignRunner>(&argc, &argv);
      std::vector<radreg::sim::MonteCarloStudy> studies;
      std::optional<radreg::cli::OutputDir> out;
      runner->setUp([&] {
        if (po.runs < 1)
          throw radreg::InputError("--runs", "must be >= 1, got " + std::to_string(po.runs));
        studies = radreg::cli::paperStudies(po);
        if (runner->root()) out.emplace(po.out_dir, "--out", radreg::cli::paperOutputNames());
      });
      radreg::sim::Campaign c(std::move(studies));
      const auto summaries = runner->run(c, po.threads, makeCampaignProgress(quiet, "paper"));
      if (!summaries) return kExitOk;
      std::cout << radreg::cli::writePaper(po, *out, c, *summaries);
    }
    radreg::cli::flushStdout();
  } catch (const radreg::cli::SetupFailedElsewhere&) {
    return kExitBadInput;
  } catch (const radreg::InputError& e) {
    std::cerr << "radreg: error: " << e.what() << "\n";
    return fail(kExitBadInput);
  } catch (const radreg::OutputError& e) {
    std::cerr << "radreg: error: " << e.what() << "\n";
    return fail(kExitOutput);
  } catch (const std::exception& e) {
    std::cerr << "radreg: internal error: " << e.what() << "\n";
    return fail(kExitInternal);
  }
  return kExitOk;
}
