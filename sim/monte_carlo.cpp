#include "radreg/sim/monte_carlo.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cassert>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string_view>

#include "detail/run_result.hpp"
#include "radreg/association/assignment.hpp"
#include "radreg/engine/bounds.hpp"
#include "radreg/engine/compensation.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/engine/network_estimator.hpp"
#include "radreg/engine/solver.hpp"
#include "radreg/graph/executor.hpp"
#include "radreg/graph/graph_fusion.hpp"
#include "radreg/graph/radar_graph.hpp"
#include "radreg/pipeline/registration.hpp"
#include "radreg/sim/simulator.hpp"

namespace radreg::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using detail::RunResult;

// The process noise the dynamics-aware estimators assume: one value for every target, or the
// scenario's true motion (scaled).
ProcessNoiseOptions assumedProcessNoise(const Scenario& sc, const MonteCarloOptions& o) {
  if (o.process_noise_mps2) {
    ProcessNoiseOptions p;
    p.default_mps2 = *o.process_noise_mps2;
    return p;
  }
  return sc.matchedProcessNoise(o.process_noise_scale);
}

}  // namespace

bool usesAssociation(const Scenario& sc, const MonteCarloOptions& o) {
  return o.association.mode != association::AssociationMode::kTruth || !sc.synchronous();
}

pipeline::Network scenarioNetwork(const Scenario& sc, const MonteCarloOptions& o) {
  pipeline::Network n;
  n.sites = sc.sites();
  n.priors = sc.priors();
  n.process_noise = assumedProcessNoise(sc, o);
  for (const TargetSpec& t : sc.targets)
    if (t.reference_sigma_m > 0.0) n.has_references = true;
  if (const auto frame = sc.frame()) n.earth_centre_m = frame->earthCentre();
  return n;
}

pipeline::EstimatorChoice estimatorChoice(const MonteCarloOptions& o) {
  pipeline::EstimatorChoice c;
  c.kind = o.estimator_kind;
  c.fusion = o.fusion;
  c.pseudo = o.estimator;
  c.dynamic = o.dynamic;
  c.askf = o.askf;
  return c;
}

pipeline::PipelineOptions pipelineOptions(const Scenario& sc, const MonteCarloOptions& o,
                                          std::uint64_t seed) {
  pipeline::PipelineOptions p;
  p.estimator = estimatorChoice(o);
  p.association = o.association;
  p.direct_labels = !usesAssociation(sc, o);
  p.tracker = o.tracker;
  p.window_s = o.window_s;
  // Local numbers that mean nothing, one per site (an atmosphere block's tracker has no
  // reports).
  const std::size_t sites = sc.sites().size();
  for (std::size_t r = 0; r < sites; ++r)
    p.first_track_id.push_back(1 + runSeed(seed, 77 + r) % 100000 * 1000);
  // The consistency checks of a labelled synchronous network run: one estimator followed over
  // the run (not with a window, whose estimator is replaced as it goes), its halves split at
  // mid-run.
  p.checks = pipeline::PipelineOptions::Checks::kOff;
  if (p.direct_labels && o.consistency && o.window_s == 0.0 &&
      p.estimator.kind == pipeline::EstimatorKind::kPseudo &&
      pipeline::resolveFusion(p.estimator.fusion, scenarioNetwork(sc, o)) !=
          pipeline::Fusion::kPairwise) {
    p.checks = pipeline::PipelineOptions::Checks::kOn;
    p.check_options = graph::ConsistencyOptions{};
    p.check_options.alpha = o.consistency_alpha;
    p.check_options.split_time_s = 0.5 * (sc.scanTime(0) + sc.scanTime(sc.numScans() - 1));
  }
  return p;
}

std::vector<pipeline::RadarScan> radarScansOf(const Scan& scan) {
  std::vector<pipeline::RadarScan> out;
  for (const Report& r : scan.reports) {
    if (out.empty() || out.back().radar != r.radar) {
      out.emplace_back();
      out.back().time_s = scan.time_s;
      out.back().radar = r.radar;
    }
    out.back().reports.push_back(r);
    out.back().labels.push_back(r.target);
  }
  return out;
}

// A registration takes the process noise a scenario's targets can have.
static_assert(Limits::kMaxAccelerationMps2 == pipeline::kMaxProcessNoiseMps2);

std::vector<pipeline::RadarScan> simulatedReports(const Scenario& scenario, const BiasModel& model,
                                                  std::uint64_t run_seed, bool labels) {
  std::vector<pipeline::RadarScan> scans;
  if (labels && scenario.synchronous()) {  // what the direct path of a run reads
    std::mt19937_64 rng(run_seed);
    for (const Scan& s : simulateRun(scenario, model, rng).scans)
      for (pipeline::RadarScan& rs : radarScansOf(s)) scans.push_back(std::move(rs));
  } else {  // each radar at its own times, with clutter: what the trackers of a run read
    for (SimulatedScan& s : simulateRadarScans(scenario, model, run_seed))
      scans.push_back(std::move(static_cast<pipeline::RadarScan&>(s)));  // without the truth
  }
  return scans;
}

Bounds computeBounds(const Scenario& scenario, const BiasModel& model) {
  return computeBounds(scenario, scenario.truthTracks(), model);
}

Bounds computeBounds(const Scenario& scenario, const std::vector<TruthTrack>& tracks,
                     const BiasModel& model) {
  const auto sites = scenario.trueSites();  // 2-D radars in the true atmosphere
  Bounds b;
  // The bounds see the same gauge as the estimator: priors added, references fixed.
  const std::vector<RadarPrior> priors = scenario.priors();
  BiasInformation st = staticCrlbInformation(sites, tracks, model);
  BiasInformation dy = dynamicCrlbInformation(sites, tracks, model);
  const VecX prior = priorInformation(priors, st.dim());
  st.Y.diagonal() += prior;
  dy.Y.diagonal() += prior;
  const std::vector<bool> fixed = referenceMask(priors, st.dim());
  const BiasEstimate s = solveBias(st, sites, fixed);
  const BiasEstimate d = solveBias(dy, sites, fixed);
  b.static_sigma = s.sigma;
  b.dynamic_sigma = d.sigma;
  b.static_status = s.status;
  b.dynamic_status = d.status;
  return b;
}

void MonteCarloOptions::validate() const {
  if (runs < 1 || runs > Limits::kMaxRuns)
    throw InputError("runs", "must be in [1, " + std::to_string(Limits::kMaxRuns) + "], got " +
                                 std::to_string(runs));
  if (threads < 0 || threads > Limits::kMaxThreads)
    throw InputError("threads", "must be in [0, " + std::to_string(Limits::kMaxThreads) +
                                    "], got " + std::to_string(threads));
  estimator.validate();
  association.validate();
  tracker.validate();
  if (!(window_s >= 0.0 && std::isfinite(window_s)))
    throw InputError("window_s", "must be a finite number of seconds >= 0 (0: no window), got " +
                                     std::to_string(window_s));
  if (!(gospa_cutoff_m > 0.0))
    throw InputError("gospa_cutoff_m", "must be > 0, got " + std::to_string(gospa_cutoff_m));
  if (process_noise_mps2 &&
      !(*process_noise_mps2 >= 0.0 && *process_noise_mps2 <= Limits::kMaxAccelerationMps2)) {
    std::ostringstream os;
    os << "must be in [0, " << Limits::kMaxAccelerationMps2
       << "] m/s^2 (no aircraft accelerates harder), got " << *process_noise_mps2;
    throw InputError("process_noise", os.str());
  }
  if (!(process_noise_scale >= 0.0 && process_noise_scale <= kMaxProcessNoiseScale)) {
    std::ostringstream os;
    os << "must be in [0, " << kMaxProcessNoiseScale << "], got " << process_noise_scale;
    throw InputError("process_noise_scale", os.str());
  }
  if (estimator_kind == EstimatorKind::kPseudo &&
      (process_noise_mps2 || process_noise_scale != 1.0))
    throw InputError(process_noise_mps2 ? "process_noise" : "process_noise_scale",
                     "only the dynamic and askf estimators use a process noise; the pseudo "
                     "estimator would ignore it");
}

const char* toString(MonteCarloStatus s) {
  switch (s) {
    case MonteCarloStatus::kOk:
      return "ok";
    case MonteCarloStatus::kPartiallyObservable:
      return "partially-observable";
    case MonteCarloStatus::kUnobservable:
      return "unobservable";
    case MonteCarloStatus::kDiverged:
      return "diverged";
  }
  return "unknown";
}

std::string MonteCarloSummary::briefReport() const {
  std::ostringstream os;
  os << scenario << ": " << toString(status) << ", " << runs << " runs, seed " << seed
     << ", jacobian " << toString(estimator.jacobian);
  if (nees_runs > 0) {
    os << ", NEES " << nees_mean << " (dof " << nees_dof << ", 95% [" << nees_interval95.lo << ", "
       << nees_interval95.hi << "] over " << nees_runs << " runs"
       << (nees_interval95.contains(nees_mean) ? ", consistent)" : ", INCONSISTENT)");
  } else {
    os << ", NEES n/a (no fully observable run)";
  }
  return os.str();
}

MonteCarloStudy::MonteCarloStudy(Scenario scenario, MonteCarloOptions options)
    : impl_(std::make_unique<Impl>()) {
  scenario.validate();
  options.validate();
  const double run_scans = options.runs * scenario.maxScansPerRadar();
  if (run_scans > Limits::kMaxRunScans) {
    std::ostringstream os;
    os << options.runs << " runs x " << scenario.maxScansPerRadar() << " scans = " << run_scans
       << " is over the limit of " << Limits::kMaxRunScans << " run-scans";
    throw InputError("runs", os.str());
  }
  if (scenario.radars.size() < 2)
    throw InputError("radars", "registration needs at least 2 radars, got " +
                                   std::to_string(scenario.radars.size()));
  // Bad combinations fail here, not inside the parallel runs: the pipeline of run 0 is made
  // once with no data.
  (void)pipeline::Pipeline(scenarioNetwork(scenario, options),
                           std::make_shared<const AdditivePolarBias>(),
                           pipelineOptions(scenario, options, 0));
  Impl& s = *impl_;
  s.truth = scenario.trueBias();
  s.noise_sigma = noiseScale(scenario.sites());
  s.seed = options.seed.value_or(scenario.seed);
  s.results.resize(static_cast<std::size_t>(options.runs));
  s.done.assign(static_cast<std::size_t>(options.runs), 0);
  s.scenario = std::move(scenario);
  s.options = std::move(options);
}

MonteCarloStudy::~MonteCarloStudy() = default;
MonteCarloStudy::MonteCarloStudy(MonteCarloStudy&&) noexcept = default;
MonteCarloStudy& MonteCarloStudy::operator=(MonteCarloStudy&&) noexcept = default;

const Scenario& MonteCarloStudy::scenario() const { return impl_->scenario; }
const MonteCarloOptions& MonteCarloStudy::options() const { return impl_->options; }
int MonteCarloStudy::runs() const { return impl_->options.runs; }
std::uint64_t MonteCarloStudy::seed() const { return impl_->seed; }

void MonteCarloStudy::run(int k) {
  Impl& s = *impl_;
  assert(k >= 0 && k < runs() && !s.released);
  RunResult r = detail::runOnce(s.scenario, s.options, s.model, s.truth, s.noise_sigma,
                                runSeed(s.seed, static_cast<std::uint64_t>(k)), k == 0);
  r.final_estimate.covariance = MatX();  // as unpack() gives it (run_result.hpp)
  s.results[static_cast<std::size_t>(k)] = std::move(r);
  if (s.done[static_cast<std::size_t>(k)] == 0) {
    s.done[static_cast<std::size_t>(k)] = 1;
    s.completed.fetch_add(1, std::memory_order_release);
  }
}

int MonteCarloStudy::completed() const { return impl_->completed.load(std::memory_order_acquire); }

void MonteCarloStudy::release() {
  impl_->results = std::vector<RunResult>();
  impl_->released = true;
}

bool MonteCarloStudy::done(int k) const { return impl_->done.at(static_cast<std::size_t>(k)) != 0; }

std::string MonteCarloStudy::pack(const std::vector<int>& ks) const {
  std::string out;
  for (int k : ks) {
    assert(done(k));
    detail::appendRun(out, k, impl_->results[static_cast<std::size_t>(k)]);
  }
  return out;
}

void MonteCarloStudy::unpack(std::string_view bytes) {
  Impl& s = *impl_;
  const detail::RunShape shape{runs(), static_cast<int>(s.scenario.radars.size()),
                               s.options.time_series ? s.scenario.numScans() : 0};
  if (s.released) throw Error("Monte Carlo study: results came after it was reduced");
  for (auto& [k, r] : detail::readRuns(bytes, shape)) {
    s.results[static_cast<std::size_t>(k)] = std::move(r);
    if (s.done[static_cast<std::size_t>(k)] == 0) {
      s.done[static_cast<std::size_t>(k)] = 1;
      s.completed.fetch_add(1, std::memory_order_release);
    }
  }
}

void MonteCarloStudy::computeBounds() {
  if (!impl_->bounds) impl_->bounds = sim::computeBounds(impl_->scenario, *impl_->model);
}

MonteCarloSummary runMonteCarlo(const Scenario& scenario, const MonteCarloOptions& options,
                                const ProgressFn& progress) {
  MonteCarloStudy study(scenario, options);
  std::atomic<int> done{0};
  auto one = [&](int k) {
    study.run(k);
    const int n = ++done;
    if (progress) progress(n, options.runs);
  };
  // Item 0 is the bounds, which depend on the truth only: computed beside the runs (items 1 ..
  // runs), not after them.
  graph::makeExecutor(options.threads)
      ->forRange(static_cast<std::size_t>(options.runs) + 1, 1,
                 [&](std::size_t begin, std::size_t end) {
                   for (std::size_t i = begin; i < end; ++i) {
                     if (i == 0)
                       study.computeBounds();
                     else
                       one(static_cast<int>(i - 1));
                   }
                 });
  return study.summary();
}

}  // namespace radreg::sim
