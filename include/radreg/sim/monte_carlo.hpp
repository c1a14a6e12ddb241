// Monte Carlo studies of the registration estimator on a scenario, on oneTBB.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "radreg/association/front_end.hpp"
#include "radreg/engine/askf_estimator.hpp"
#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/dynamic_estimator.hpp"
#include "radreg/engine/estimator.hpp"
#include "radreg/engine/pairwise_estimator.hpp"
#include "radreg/engine/statistics.hpp"
#include "radreg/graph/consistency.hpp"
#include "radreg/pipeline/pipeline.hpp"
#include "radreg/sim/association_score.hpp"
#include "radreg/sim/scenario.hpp"
#include "radreg/sim/simulator.hpp"

namespace radreg::sim {

/// Cramer-Rao bounds (posterior std per bias component, radar-major; +inf if unobservable).
struct Bounds {
  VecX static_sigma;
  VecX dynamic_sigma;
  SolveStatus static_status = SolveStatus::kNoData;
  SolveStatus dynamic_status = SolveStatus::kNoData;
};
Bounds computeBounds(const Scenario& scenario, const BiasModel& model);
/// The bounds on given true tracks (one run's paths).
Bounds computeBounds(const Scenario& scenario, const std::vector<TruthTrack>& tracks,
                     const BiasModel& model);

// The estimator choices are the pipeline's (one definition), named here as well.
using pipeline::EstimatorKind;
using pipeline::Fusion;
using pipeline::parseEstimatorKind;
using pipeline::parseFusion;
using pipeline::toString;

/// The largest `process_noise_scale`: a thousand times the scenario's true motion.
inline constexpr double kMaxProcessNoiseScale = 1000.0;

struct MonteCarloOptions {
  int runs = 100;  ///< Number of runs, in [1, Limits::kMaxRuns]; runs x scans <= kMaxRunScans.
  std::optional<std::uint64_t> seed;  ///< Default: the scenario's seed.
  int threads = 0;                    ///< 0: all cores; 1: the serial path; else at most this many.
  PairwiseOptions estimator;          ///< Default: Jacobian at the fused position, re-linearised.
  Fusion fusion = Fusion::kAuto;
  EstimatorKind estimator_kind = EstimatorKind::kPseudo;  ///< Default: pseudo-measurements.
  /// kDynamic / kAskf: their options. The process noise and priors are set from the scenario
  /// and the two fields below; observability from `estimator`.
  DynamicOptions dynamic;
  AskfOptions askf;
  /// The process noise the dynamic estimators assume, m/s^2 for every target. Unset (default):
  /// each target's true motion (Scenario::matchedProcessNoise) times `process_noise_scale`
  /// (default 1; 0.1 is a model ten times too quiet).
  std::optional<double> process_noise_mps2;
  double process_noise_scale = 1.0;
  bool time_series = true;  ///< Record the estimate after every scan (for figures).
  /// Information older than about this many seconds stops counting (PipelineOptions::window_s;
  /// drifting biases). Default 0: everything counts.
  double window_s = 0.0;
  /// Network fusion only: test every edge against the network solution and the two halves of
  /// the run against each other (graph::EdgeMonitor), at a family-wise false-alarm
  /// probability. Default on, 0.01.
  bool consistency = true;
  double consistency_alpha = 0.01;
  /// Who decides which reports are the same aircraft. kTruth on a synchronous scenario gives
  /// the simulator's scans to the estimator directly; otherwise every radar's own tracker
  /// feeds the track-to-track association front end (association/), which feeds the
  /// estimator with time-aligned target-scans. The library default is kTruth; the CLI's is
  /// estimated.
  association::AssociationOptions association = [] {
    association::AssociationOptions o;
    o.mode = association::AssociationMode::kTruth;
    return o;
  }();
  /// Association cycles at or after this time are scored against the truth (precision,
  /// recall), s; < 0 (default): the second half of the run.
  double score_from_s = -1.0;
  association::TrackerOptions tracker;
  /// The fused-picture scores: GOSPA cut-off c (m), with alpha = 2 and p = 2. Default 1000 m.
  double gospa_cutoff_m = 1000.0;
  /// Throws InputError naming the bad option.
  void validate() const;
};

struct ComponentStats {
  double truth = 0.0;            ///< True bias (m or rad).
  double mean_estimate = 0.0;    ///< Over runs where the component was observable.
  double rms_error = 0.0;        ///< RMS over those runs of (final estimate - truth).
  double rms_over_sigma = 0.0;   ///< rms_error / sensor noise sigma.
  double crlb_over_sigma = 0.0;  ///< Static CRLB std / sensor sigma.
  double crlb_dynamic_over_sigma = 0.0;
  double mean_sigma_over_sigma = 0.0;  ///< Reported posterior std / sensor sigma (mean).
  double applied_fraction = 0.0;       ///< Runs whose decision rule applied the component.
  int observable_runs = 0;
};

struct RadarStats {
  std::string id;
  Measures measures = Measures::kRangeAzimuthElevation;  ///< Its third component's kind.
  /// Which components were estimated (not a reference's, nor one left out of `estimate`).
  BiasMask estimated = defaultEstimate(Measures::kRangeAzimuthElevation);
  std::array<ComponentStats, kBiasDim> components;
  double position_rms_raw_m = 0.0;          ///< Reports against truth, uncompensated.
  double position_rms_compensated_m = 0.0;  ///< With the applied final estimate removed.
};

enum class MonteCarloStatus {
  kOk,                   ///< Every run ended fully observable.
  kPartiallyObservable,  ///< Some runs or components were not observable.
  kUnobservable,         ///< No run gave a usable estimate.
  /// Some run's final estimate was diverged (SolveStatus::kDiverged): not applied there.
  kDiverged,
};
const char* toString(MonteCarloStatus s);

/// A connected component of the radar-pair graph: a separate registration problem.
struct ComponentReport {
  std::vector<RadarIndex> radars;
  bool observable = false;  ///< Every bias component of its radars observable in every run.
};

struct EdgeReport {
  RadarIndex a = 0, b = 0;
  /// In run 0. The estimators without pair units (dynamic, ASKF) give the number of
  /// measurements for two radars and 0 (not counted) for more, and no eigenvalue.
  std::int64_t common_target_scans = 0;
  double min_eigenvalue = 0.0;  ///< Noise-normalised pair information, run 0.
};

struct ConsistencySummary {
  bool enabled = false;
  double alpha = 0.0;
  double alarm_rate = 0.0;           ///< Runs with at least one failing test.
  std::vector<double> suspect_rate;  ///< Per radar: runs naming it as the only suspect.
  graph::ConsistencyReport run0;     ///< The tests of run 0.
};

/// The dynamic estimator's motion-model test (eq. 22), over runs.
struct MotionConsistencySummary {
  bool enabled = false;
  double alpha = 0.0;
  double flagged_rate = 0.0;          ///< Runs whose test rejects the motion model.
  double mean_chi2_over_dof = 0.0;    ///< Mean over runs of chi2 / dof (1 when the model fits).
  double targets_flagged_rate = 0.0;  ///< Share of (run, target) failing alone.
  MotionConsistency run0;
};

/// Track-to-track association, scored against the simulator's truth (summed over runs).
struct AssociationSummary {
  bool enabled = false;
  association::AssociationMode mode = association::AssociationMode::kTruth;
  std::vector<PairScore> pairs;  ///< Steady state: from score_from_s on.
  double score_from_s = 0.0;
  /// Median over runs of the scans (scenario periods) until association stays at >= 99 %
  /// precision and within 1 point of its steady-state recall, in windows of 5 scans; NaN if
  /// it never does.
  double convergence_scans = 0.0;
  /// Fused air picture in steady state, mean over picture times and runs: GOSPA (m) and the
  /// number of tracks beyond one per real target, before registration (raw positions,
  /// bias-unaware gating) and after (compensated, confirmed associations).
  double gospa_before = 0.0, gospa_after = 0.0;
  double duplicates_before = 0.0, duplicates_after = 0.0;
  association::FrontEndCounts counts;
  /// Divergences of the joint loop (AssociationOptions::divergence_alpha): mean per run, the
  /// runs with at least one, and run 0's.
  double divergences = 0.0;
  int runs_diverged = 0;
  std::vector<association::Divergence> divergences_run0;
  /// Run 0's fused pictures, for the CSV and figure: (time, x, y, z, tracks fused).
  std::vector<std::array<double, 5>> picture_run0, picture_before_run0;
};

struct MonteCarloSummary {
  MonteCarloStatus status = MonteCarloStatus::kOk;
  AssociationSummary association;
  ConsistencySummary consistency;
  MotionConsistencySummary motion;
  EstimatorKind estimator_kind = EstimatorKind::kPseudo;
  /// The process noise assumed (dynamic estimators): "matched" (x scale) or one value.
  std::string process_noise;
  std::vector<std::string> warnings;  ///< Plain-words notes on the scenario's geometry.
  Fusion fusion = Fusion::kPairwise;  ///< The one used (never kAuto).
  std::vector<ComponentReport> components;
  std::vector<EdgeReport> edges;
  std::string scenario;
  int runs = 0;
  std::uint64_t seed = 0;
  PairwiseOptions estimator;
  std::vector<RadarStats> radars;
  double nees_mean = 0.0;  ///< Over runs whose final estimate was fully observable.
  int nees_dof = 0;
  int nees_runs = 0;
  Interval nees_interval95;
  std::array<int, kSolveStatusCount> final_status_counts{};  ///< Indexed by SolveStatus.
  double condition_median = 0.0;  ///< Of the final noise-normalised information; inf if singular.
  int rank_min = 0;     ///< Smallest final information rank over the runs (estimated components).
  IntakeCounts intake;  ///< Summed over runs.
  std::vector<double> scan_times_s;
  /// RMS over runs of (estimate after scan k - truth) / sigma; rows scans, columns components
  /// (radar-major). NaN where no run was observable yet.
  MatX rms_over_sigma_series;

  /// One line: status, runs, NEES against its interval.
  std::string briefReport() const;
};

/// Called after each finished run with the number finished so far; from worker threads.
/// The pipeline a run of `scenario` feeds (the one data path from reports to estimates): its
/// network (sites, priors, the process noise the options assume, cooperative targets), its
/// estimator, and its options for the run seeded `seed` (the direct path when the scenario is
/// synchronous and the association is the truth labels).
pipeline::Network scenarioNetwork(const Scenario& scenario, const MonteCarloOptions& options);
pipeline::EstimatorChoice estimatorChoice(const MonteCarloOptions& options);
pipeline::PipelineOptions pipelineOptions(const Scenario& scenario,
                                          const MonteCarloOptions& options, std::uint64_t seed);
/// True when the run goes through the local trackers and the front end (not the direct path).
bool usesAssociation(const Scenario& scenario, const MonteCarloOptions& options);
/// The pipeline's input from a synchronous scan: one per radar (labels the reports' targets).
std::vector<pipeline::RadarScan> radarScansOf(const Scan& scan);
/// The reports of one run seeded `run_seed` as a feed would carry them (`radreg simulate`,
/// the Python module's simulate): with `labels` on a synchronous scenario, the direct path's
/// scans; otherwise every radar at its own times, with clutter (simulateRadarScans). Labels
/// hold the truth either way (the scenario's target index, kNoLabel for clutter).
std::vector<pipeline::RadarScan> simulatedReports(const Scenario& scenario, const BiasModel& model,
                                                  std::uint64_t run_seed, bool labels);

using ProgressFn = std::function<void(int done, int total)>;

/// A Monte Carlo study taken apart into its runs, for runners that spread them over threads or
/// processes (`runMonteCarlo`, the campaign runner): run k is the same wherever it is made (its
/// own random stream runSeed(seed, k)), and the summary reduces the runs in run order, so it is
/// the same however the runs were shared out.
class MonteCarloStudy {
 public:
  /// Checks the scenario, the options and their combination (throws InputError naming the
  /// field): everything that must fail before a run starts.
  MonteCarloStudy(Scenario scenario, MonteCarloOptions options);
  ~MonteCarloStudy();
  MonteCarloStudy(MonteCarloStudy&&) noexcept;
  MonteCarloStudy& operator=(MonteCarloStudy&&) noexcept;

  const Scenario& scenario() const;
  const MonteCarloOptions& options() const;
  int runs() const;
  std::uint64_t seed() const;  ///< The options' seed, else the scenario's.

  /// Makes run k and keeps its result. Different runs may be made at once on different
  /// threads (each writes only its own slot).
  void run(int k);
  bool done(int k) const;
  /// Runs done so far (made here or unpacked); when it equals runs(), every run's result is
  /// visible to the thread that read it.
  int completed() const;
  /// The results of runs `ks` (all done) as bytes, for `unpack` in another process's study of
  /// the same scenario and options.
  std::string pack(const std::vector<int>& ks) const;
  /// Takes results written by `pack`. Throws Error if the bytes are not such results.
  void unpack(std::string_view bytes);
  /// The study's static and dynamic bounds (from the truth; once). May run beside run().
  void computeBounds();
  /// The reduction of every run (all done; throws Error otherwise).
  MonteCarloSummary summary() const;
  /// Frees the runs' results (once the summary is taken): a long campaign keeps only the
  /// studies still under way. summary() and unpack() then throw Error.
  void release();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Runs `options.runs` independent simulations and estimations. Run k uses its own random
/// stream runSeed(seed, k) and results are reduced in run order, so the summary is identical
/// for any thread count.
MonteCarloSummary runMonteCarlo(const Scenario& scenario, const MonteCarloOptions& options,
                                const ProgressFn& progress = {});

}  // namespace radreg::sim
