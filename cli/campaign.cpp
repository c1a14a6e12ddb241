#include "campaign.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#include "output.hpp"
#include "process.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/report/report.hpp"
#if RADREG_HAVE_MPI
#include "radreg/sim/mpi_campaign.hpp"
#endif

namespace radreg::cli {
namespace {

std::string num(double v) {
  if (!std::isfinite(v)) return "";
  std::ostringstream os;
  os << std::setprecision(6) << v;
  return os.str();
}

// The bound the study's estimator is measured against: the dynamic one for the estimators that
// use the targets' motion.
double boundOver(const sim::MonteCarloSummary& s, const sim::ComponentStats& c) {
  return s.estimator_kind == sim::EstimatorKind::kPseudo ? c.crlb_over_sigma
                                                         : c.crlb_dynamic_over_sigma;
}

// The number of processes an MPI launcher says it started, 1 when it says nothing.
[[maybe_unused]] int launchedSize() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* s = std::getenv(v)) return std::max(1, std::atoi(s));
  return 1;
}

}  // namespace

#if RADREG_HAVE_MPI
struct CampaignRunner::Job {
  Job(int* argc, char*** argv) : job(argc, argv) {}
  sim::mpi::Job job;
};
#else
struct CampaignRunner::Job {};
#endif

CampaignRunner::CampaignRunner(int* argc, char*** argv) {
#if RADREG_HAVE_MPI
  if (sim::mpi::launched()) job_ = std::make_unique<Job>(argc, argv);
#else
  (void)argc;
  (void)argv;
  if (launchedSize() > 1)
    throw InputError("campaign",
                     "this radreg was built without MPI, so each of the " +
                         std::to_string(launchedSize()) +
                         " processes mpirun started would make the whole campaign: install "
                         "libopenmpi-dev and rebuild, or run it without mpirun");
#endif
}

CampaignRunner::~CampaignRunner() = default;

bool CampaignRunner::distributed() const { return job_ != nullptr; }

bool CampaignRunner::root() const {
#if RADREG_HAVE_MPI
  return !job_ || job_->job.rank() == 0;
#else
  return true;
#endif
}

void CampaignRunner::setUp(const std::function<void()>& prepare) {
  std::exception_ptr error;
  try {
    prepare();
  } catch (...) {
    error = std::current_exception();
  }
#if RADREG_HAVE_MPI
  if (job_) {
    const std::vector<bool> ok = job_->job.gather(error == nullptr);
    int first = -1;
    for (std::size_t r = 0; r < ok.size() && first < 0; ++r)
      if (!ok[r]) first = static_cast<int>(r);
    if (first < 0) return;
    setup_failed_ = true;  // every process knows: each ends with exit 2, none aborts the job
    if (first != job_->job.rank()) throw SetupFailedElsewhere{};
    if (first > 0) {
      char host[256] = {};
      ::gethostname(host, sizeof host - 1);
      std::cerr << "radreg: on rank " << first << " of " << ok.size() << " (host " << host
                << "):\n";
    }
  }
#endif
  if (error) {
    setup_failed_ = true;
    std::rethrow_exception(error);
  }
}

std::optional<std::vector<sim::MonteCarloSummary>> CampaignRunner::run(
    sim::Campaign& campaign, int threads, const sim::CampaignProgressFn& progress) const {
#if RADREG_HAVE_MPI
  if (job_) return job_->job.run(campaign, threads, progress);
#endif
  campaign.runAll(threads, progress);
  return campaign.summaries(threads);
}

void CampaignRunner::abortJob(int code) const {
#if RADREG_HAVE_MPI
  if (job_ && !setup_failed_) job_->job.abort(code);
#endif
  (void)code;
}

std::vector<std::string> campaignFolders(const std::vector<std::string>& files) {
  std::vector<std::string> out;
  // Every folder distinct from every other and from the campaign's own files, whatever the
  // stems (x/a.yaml, y/a.yaml and a-2.yaml give a, a-2 and a-2-2).
  std::set<std::string> taken = {"summary.csv", "summary.png"};
  for (const std::string& f : files) {
    std::string stem = std::filesystem::path(f).stem().string();
    if (stem.empty() || stem[0] == '.') stem = "scenario" + stem;
    std::string name = stem;
    for (int n = 2; taken.count(name) > 0; ++n) name = stem + "-" + std::to_string(n);
    taken.insert(name);
    out.push_back(name);
  }
  return out;
}

namespace {
// A CSV field (RFC 4180): quoted when it holds a comma, a quote or a line break.
std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\r\n") == std::string::npos) return s;
  std::string out = "\"";
  for (const char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}
}  // namespace

std::string campaignCsv(const std::vector<std::string>& folders,
                        const std::vector<sim::MonteCarloSummary>& summaries) {
  std::ostringstream os;
  os << "folder,scenario,estimator,runs,status,nees_mean,nees_dof,nees_lo,nees_hi,radar,"
        "component,rms_over_sigma,crlb_over_sigma,crlb_dynamic_over_sigma,rms_over_bound\n";
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    const sim::MonteCarloSummary& s = summaries[i];
    for (const sim::RadarStats& r : s.radars)
      for (int k = 0; k < kBiasDim; ++k) {
        if (!r.estimated[static_cast<std::size_t>(k)]) continue;
        const sim::ComponentStats& c = r.components[k];
        os << csvField(folders[i]) << "," << csvField(s.scenario) << ","
           << sim::toString(s.estimator_kind) << "," << s.runs << "," << sim::toString(s.status)
           << "," << (s.nees_runs > 0 ? num(s.nees_mean) : "") << "," << s.nees_dof << ","
           << (s.nees_runs > 0 ? num(s.nees_interval95.lo) : "") << ","
           << (s.nees_runs > 0 ? num(s.nees_interval95.hi) : "") << "," << csvField(r.id) << ","
           << biasComponentName(r.measures, k) << "," << num(c.rms_over_sigma) << ","
           << num(c.crlb_over_sigma) << "," << num(c.crlb_dynamic_over_sigma) << ","
           << num(c.rms_over_sigma / boundOver(s, c)) << "\n";
      }
  }
  return os.str();
}

std::string campaignText(const std::vector<std::string>& folders,
                         const std::vector<sim::MonteCarloSummary>& summaries) {
  std::size_t w = 8;
  for (const std::string& f : folders) w = std::max(w, f.size());
  std::ostringstream os;
  os << std::left << std::setw(static_cast<int>(w)) << "scenario" << std::right << std::setw(6)
     << "runs"
     << "  " << std::left << std::setw(22) << "status" << std::right << std::setw(9) << "NEES"
     << std::setw(5) << "dof"
     << "  " << std::left << std::setw(16) << "95% interval"
     << "worst RMS / bound\n";
  for (std::size_t i = 0; i < summaries.size(); ++i) {
    const sim::MonteCarloSummary& s = summaries[i];
    double worst = -1.0;
    std::string where;
    for (const sim::RadarStats& r : s.radars)
      for (int k = 0; k < kBiasDim; ++k) {
        if (!r.estimated[static_cast<std::size_t>(k)]) continue;
        const double q = r.components[k].rms_over_sigma / boundOver(s, r.components[k]);
        if (std::isfinite(q) && q > worst) {
          worst = q;
          where = r.id + " " + std::string(biasComponentName(r.measures, k));
        }
      }
    std::ostringstream nees, interval;
    nees << std::fixed << std::setprecision(2);
    interval << std::fixed << std::setprecision(2);
    if (s.nees_runs > 0) {
      nees << s.nees_mean;
      interval << "[" << s.nees_interval95.lo << ", " << s.nees_interval95.hi << "]";
    } else {
      nees << "n/a";
    }
    os << std::left << std::setw(static_cast<int>(w)) << folders[i] << std::right << std::setw(6)
       << s.runs << "  " << std::left << std::setw(22) << sim::toString(s.status) << std::right
       << std::setw(9) << nees.str() << std::setw(5) << s.nees_dof << "  " << std::left
       << std::setw(16) << interval.str();
    if (worst >= 0.0)
      os << std::fixed << std::setprecision(2) << worst << " (" << where << ")";
    else
      os << "n/a";
    os << "\n";
  }
  os << "(RMS error over the runs against the Cramer-Rao bound: the static one for the "
        "pseudo-measurements, the dynamic one for the estimators with a motion model.)\n";
  return os.str();
}

void addCampaignOptions(CLI::App& cmd, CampaignArgs& a) {
  cmd.add_option("scenarios", a.scenarios, "Scenario files (.yaml or .json)")->required();
  addStudyOptions(&cmd, a.study);
  cmd.add_flag("--json", a.json,
               "Print {\"scenarios\": [report, ...]} on stdout, in the order given");
  cmd.add_option("--out", a.out,
                 "Directory to write a folder per scenario (report.json, timeseries.csv, "
                 "geometry.json), summary.csv and summary.png into");
  cmd.add_flag("--no-plot", a.no_plot, "With --out: no summary.png");
  a.python_opt = cmd.add_option("--python", a.python, "Python interpreter with matplotlib")
                     ->capture_default_str();
}

void runCampaign(const CampaignArgs& a, const GlobalArgs& global, int* argc, char*** argv,
                 std::unique_ptr<CampaignRunner>& runner) {
  if (*a.python_opt) checkExecutable(a.python, "--python");
  runner = std::make_unique<CampaignRunner>(argc, argv);
  const std::vector<std::string> folders = campaignFolders(a.scenarios);
  std::vector<sim::Scenario> scenarios;
  std::vector<sim::MonteCarloStudy> studies;
  std::optional<OutputDir> summary_out;
  std::vector<std::unique_ptr<OutputDir>> outs;
  // Every file and option is checked on every process before any run starts; one failure
  // anywhere ends the job on all of them.
  runner->setUp([&] {
    const sim::MonteCarloOptions mc = studyOptions(a.study, !a.out.empty());
    for (const std::string& file : a.scenarios) {
      sim::Scenario sc = loadScenarioWatched(file);
      try {
        studies.emplace_back(sc, mc);
      } catch (const InputError& e) {
        throw InputError(e.field(), file + ": " + e.what(), InputError::Verbatim{});
      }
      scenarios.push_back(std::move(sc));
    }
    if (runner->root() && !a.out.empty()) {
      summary_out.emplace(a.out, "--out", std::vector<std::string>{"summary.csv", "summary.png"});
      for (const std::string& f : folders)
        outs.push_back(std::make_unique<OutputDir>(
            std::filesystem::path(a.out) / f, "--out",
            std::vector<std::string>{"report.json", "timeseries.csv", "geometry.json"}));
    }
  });
  sim::Campaign c(std::move(studies));
  const auto summaries =
      runner->run(c, a.study.threads, makeCampaignProgress(global.quiet, "campaign"));
  if (!summaries) return;  // another rank reports
  nlohmann::ordered_json doc;
  doc["scenarios"] = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < summaries->size(); ++i) {
    doc["scenarios"].push_back(report::runJson((*summaries)[i]));
    if (outs.empty()) continue;
    outs[i]->write("report.json", doc["scenarios"].back().dump(2) + "\n");
    outs[i]->write("timeseries.csv", report::timeSeriesCsv((*summaries)[i]));
    outs[i]->write("geometry.json", report::geometryJson(scenarios[i]).dump(1) + "\n");
    outs[i]->commit();
  }
  if (summary_out) {
    summary_out->write("summary.csv", campaignCsv(folders, *summaries));
    const std::string& script = global.data.campaign_plot;
    ProcessResult plot;
    if (!a.no_plot) plot = runProcess({a.python, script, summary_out->staging().string()});
    summary_out->commit();
    if (!a.no_plot && !plot.ok())
      throw std::runtime_error("plotting the summary failed (" + plot.describe() +
                               "): " + a.python + " " + script +
                               " (the JSON and CSV files are written; --no-plot skips it)");
  }
  if (a.json)
    std::cout << doc.dump(2) << "\n";
  else
    std::cout << campaignText(folders, *summaries);
}

}  // namespace radreg::cli
