// The public pipeline: each radar's time-stamped reports in, the network's bias estimate and
// compensated reports out. The CLI (`radreg run`, `radreg register`), the Monte Carlo runner
// and an embedder all go through it: one data path from reports to estimates.
//
// Two paths, chosen by the options:
// - direct: the reports carry target labels and every radar scans at the same times, so the
//   reports of one time with one label are one target-scan, given to the estimator as they are;
// - tracked: every radar's own tracker (association::LocalTracker) turns its reports into local
//   tracks, and the track-to-track front end (association::AssociationFrontEnd) decides which
//   are the same aircraft (from the labels in its truth mode), feeding the estimator and
//   reading its information back (joint association and registration, docs/model.md sec. 11):
//   the pseudo estimator takes time-aligned target-scans, the dynamic estimator the radars'
//   own plots labelled with the front end's aircraft labels (sec. 12.8).
//
// Threading: a Pipeline is not safe for concurrent calls; const calls may run concurrently with
// each other. Different Pipelines share nothing. The estimator may use oneTBB inside a call.
// Cost: addRadarScan() only buffers; the work is done when a later time arrives or at flush():
// the trackers and front end are O(reports log tracks) per batch, the estimator's update is
// linear in the target-scans. estimate() solves the 3M x 3M information of M radars
// (O(M^3) dense; call it when needed, not per report).
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "radreg/association/front_end.hpp"
#include "radreg/association/revolution.hpp"
#include "radreg/association/tracker.hpp"
#include "radreg/engine/askf_estimator.hpp"
#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/dynamic_estimator.hpp"
#include "radreg/engine/estimator.hpp"
#include "radreg/engine/network_estimator.hpp"
#include "radreg/engine/pairwise_estimator.hpp"
#include "radreg/engine/state_node.hpp"
#include "radreg/graph/consistency.hpp"

namespace radreg::pipeline {

/// How the estimator turns shared observations into information.
enum class Fusion {
  kAuto,      ///< kPairwise for two radars without priors, references or cooperative targets; else
              ///< kGraph.
  kPairwise,  ///< The two-radar pseudo-measurement estimator (PairwiseEstimator).
  kExact,     ///< Network estimator, exact Schur complement per target-scan (reference).
  kGraph,     ///< Network estimator, graph-scheduled pair and clique units (production).
  kNaive,     ///< Network estimator, all pairs as independent (over-confident baseline).
};
const char* toString(Fusion f);
/// Parses "pairwise", "exact", "graph", "naive" or "auto"; throws InputError otherwise.
Fusion parseFusion(const std::string& name);

/// Which estimator turns the reports into biases.
enum class EstimatorKind {
  kPseudo,   ///< Pseudo-measurements z1 - z2, pairwise or network (`fusion`).
  kDynamic,  ///< Per-target information filters with the motion model (DynamicEstimator).
  kAskf,     ///< The augmented-state Kalman filter over all targets (AskfEstimator).
};
const char* toString(EstimatorKind k);
/// Parses "pseudo", "dynamic" or "askf"; throws InputError otherwise.
EstimatorKind parseEstimatorKind(const std::string& name);

/// The radars being registered and what is known about them beforehand.
struct Network {
  std::vector<RadarSite> sites;
  std::vector<RadarPrior> priors;  ///< Empty, or one per radar.
  /// A prior over all radars at once (any mean, full information), for example a saved
  /// estimate (priorFromState, pipeline/state_io.hpp). Default: none.
  BiasPrior prior;
  /// The process noise the dynamics-aware estimators assume. Default: 1 m/s^2 for every target
  /// (a scenario gives each target its own true motion instead). Per-target profiles are keyed
  /// by report labels: on the tracked path, whose labels are the front end's, every target is
  /// given the most agile profile's largest value.
  ProcessNoiseOptions process_noise = [] {
    ProcessNoiseOptions p;
    p.default_mps2 = 1.0;
    return p;
  }();
  /// Cooperative targets report their own positions (ReferenceReport). Default false.
  bool has_references = false;
  /// The earth's centre in the common frame for a network on WGS-84 sites
  /// (GeodeticFrame::earthCentre): the dynamic estimator's targets then fly level over it.
  /// Default none: a flat frame; the dynamic estimator refuses sites with a WGS-84 height
  /// datum without it (InputError "earth_centre_m").
  std::optional<Vec3> earth_centre_m;
  /// Any prior, reference radar or cooperative target: something fixes the absolute frame.
  bool hasGauge() const;
  /// Throws InputError naming the bad field: no radars, duplicate ids, bad sigmas or priors.
  void validate() const;
};

/// The estimator and its settings.
struct EstimatorChoice {
  EstimatorKind kind = EstimatorKind::kPseudo;  ///< Default: pseudo-measurements.
  Fusion fusion = Fusion::kAuto;                ///< kPseudo only.
  PairwiseOptions pseudo;  ///< Default: Jacobian at the fused position, re-linearised.
  /// kDynamic / kAskf: their options; the process noise and priors come from the Network, the
  /// observability rule from `pseudo`.
  DynamicOptions dynamic;
  AskfOptions askf;
  /// Where the network fusion's work runs (graph::makeExecutor): 0 (default) the caller's
  /// oneTBB arena, 1 the serial path, N an arena of N threads. The numbers do not depend on it.
  int threads = 0;
  void validate() const;
};

/// The fusion actually used on `network` (kAuto resolved).
Fusion resolveFusion(Fusion fusion, const Network& network);
/// A new estimator with no data. Throws InputError when the choice does not fit the network
/// (pairwise on more than two radars, or with a gauge).
std::unique_ptr<RegistrationEstimator> makeEstimator(const Network& network,
                                                     const std::shared_ptr<const BiasModel>& model,
                                                     const EstimatorChoice& choice);

struct PipelineOptions {
  EstimatorChoice estimator;
  /// Who decides which reports are the same aircraft: kTruth uses the reports' labels;
  /// kEstimated (default) the front end's bias-aware association; kNearest the naive baseline.
  association::AssociationOptions association;
  /// With labels (kTruth): the radars scan at the same times, so the reports of one time with
  /// one label go to the estimator directly as one target-scan (no local tracking). Default
  /// false: labelled reports go through the trackers and the front end's truth mode.
  bool direct_labels = false;
  association::TrackerOptions tracker;
  /// How the radars stamp their reports, on the tracked path (docs/model.md sec. 11c):
  /// kUnknown (default) tells it per radar from the data (a time whose reports spread in
  /// azimuth is a scan); kPerScan, every report of one radar and time is one antenna
  /// revolution; kPerPlot, each report carries the time the beam passed it, and the local
  /// trackers take them a revolution at a time (`revolution` says where one ends). The direct
  /// path's estimators take reports at any times.
  association::TimeStamps time_stamps = association::TimeStamps::kUnknown;
  association::RevolutionOptions revolution;
  /// Where each radar's local track numbers start (one per radar); empty (default): radar r
  /// numbers from 1000 * (r + 1). Numbers mean nothing beyond their radar.
  std::vector<std::uint64_t> first_track_id;
  /// Biases drift (heat, maintenance): information older than about `window_s` seconds of
  /// report time stops counting. Two estimators run staggered by window_s / 2; the estimate
  /// is the older one's, which holds the last window_s / 2 to window_s of data, and it is
  /// replaced by the younger when its data reach window_s (docs/model.md sec. 13). The
  /// reported sigma is that of the data it holds. 0 (default): everything counts.
  double window_s = 0.0;
  /// The pseudo-measurement estimators' residual test on the tracked path, in place of
  /// estimator.pseudo.residuals: the time-aligned reports of local tracks have errors
  /// correlated in time, so the chi-square test, which takes them as independent, would alarm
  /// on consistent data (and a few misassociations weigh on it). The variance-factor test
  /// bounds the misfit instead (docs/model.md eq. 33d). Default: off for the chi-square, and
  /// the reported sigmas at most 20 % too small (a factor of 1.2^2 = 1.44).
  ResidualTestOptions tracked_residuals{0.0, 1.44};
  /// The network checks (docs/model.md sec. 10): the radar-pair graph of the data the
  /// estimator takes, each edge against the network solution, cycle closure, each edge's bias
  /// changes over time and its goodness of fit, and the radar they point at. kAuto (default):
  /// on for three radars or more without a window (whose estimator is replaced as it goes).
  enum class Checks { kAuto, kOn, kOff };
  Checks checks = Checks::kAuto;
  /// Their settings. Default: alpha 0.01 over all tests of one check; blocks of 60 s for the
  /// change tests; the fit of the last 600 s at alpha 0.01 over the edges. On the tracked path
  /// the variance factor and the fit's bound come from tracked_residuals instead (the track
  /// reports' errors are correlated in time; a chi-square alpha does not hold there).
  graph::ConsistencyOptions check_options = [] {
    graph::ConsistencyOptions c;
    c.block_s = 60.0;
    c.fit = {0.01, std::numeric_limits<double>::infinity()};
    c.fit_window_s = 600.0;
    return c;
  }();
  void validate() const;
};

/// What the network checks found (Pipeline::diagnostics()).
struct NetworkDiagnostics {
  bool enabled = false;
  /// The connected components of the radar-pair graph, and the component of each radar.
  int components = 0;
  std::vector<int> component_of;
  /// Per component: every estimated component of its radars observable.
  std::vector<bool> component_observable;
  std::vector<graph::EdgeInfo> edges;
  graph::ConsistencyReport consistency;
  /// The radars whose estimate the alarms forbid applying: the suspect when one is named,
  /// else every radar of a failing test.
  std::vector<RadarIndex> withheld;
};

/// One radar's reports of one scan. `labels` (empty, or one per report) are target labels: on
/// the direct path the estimator's targets; on the tracked path they label the local tracks
/// (trackLabels()), which the kTruth association uses; association::kNoLabel marks a report
/// of no known target (clutter).
struct RadarScan {
  double time_s = 0.0;
  RadarIndex radar = 0;
  std::vector<Report> reports;
  std::vector<std::uint64_t> labels;
};

/// A cooperative target's own position report at its own time.
struct TimedReference {
  double time_s = 0.0;
  ReferenceReport reference;
};

/// A radar's antenna passing north at its own time (an ASTERIX CAT034 north marker).
struct NorthMarker {
  double time_s = 0.0;
  RadarIndex radar = 0;
};

/// What became of every report the pipeline received.
struct PipelineCounts {
  std::int64_t received = 0;                          ///< Radar reports given to addRadarScan().
  std::int64_t rejected_out_of_order = 0;             ///< Older than a time already processed.
  std::int64_t rejected_out_of_order_references = 0;  ///< Reference reports, the same.
  /// Values no radar of the network can have measured (plausiblePolar): beyond the radar's
  /// instrumented range (max_range_m), |azimuth| > 720 deg, |height| > 100 km. Refused before
  /// any tracker or estimator sees them.
  std::int64_t rejected_implausible = 0;
  /// Not part of a confirmed local track (tracked path): clutter, or a track still forming.
  std::int64_t untracked = 0;
  std::int64_t tracked = 0;   ///< Updated a confirmed local track, given to the front end.
  std::int64_t direct = 0;    ///< Given to the estimator in a target-scan (direct path).
  std::int64_t restarts = 0;  ///< Estimator restarts after a divergence of the joint loop.
  std::int64_t window_replacements = 0;  ///< The window's older estimator replaced.
  /// Reference reports given on the tracked path, which does not use them (the front end
  /// associates radar tracks only): counted here, not lost.
  std::int64_t references_not_used = 0;
  /// North markers received (addNorthMarker), and those older than a time already processed.
  std::int64_t north_markers = 0;
  std::int64_t rejected_out_of_order_markers = 0;
  /// Plots held on the tracked path in an antenna revolution not yet complete (per-plot time
  /// stamps): a snapshot, given to the trackers when the revolution ends or at finish().
  std::int64_t in_open_revolutions = 0;
};

/// Everything a Pipeline has learnt, as plain data (written and read by pipeline/state_io.hpp).
struct PipelineState {
  /// An estimator's own saved state (RegistrationEstimator::saveState), with its "type".
  using EstimatorState = StateNode;
  /// What it was made with, checked on restore.
  std::vector<RadarSite> sites;
  EstimatorKind kind = EstimatorKind::kPseudo;
  Fusion fusion = Fusion::kAuto;  ///< Resolved (kAuto for the dynamic estimator).
  double window_s = 0.0;
  bool direct_labels = false;
  /// The estimator whose estimate is reported and, with a window, the younger one.
  EstimatorState estimator;
  std::optional<EstimatorState> younger;
  bool started = false;
  double started_s = 0.0, younger_started_s = 0.0;
  IntakeCounts intake_before_younger, intake_replaced;
  /// The tracked path's local trackers (one per radar) and front end.
  std::vector<association::LocalTracker::State> trackers;
  std::optional<association::AssociationFrontEnd::State> front_end;
  /// The tracked path's antenna revolutions in progress (one per radar), and the radars' own
  /// plots labelled by the front end but not yet given to the dynamic estimator (held until no
  /// revolution still open can hold an earlier plot).
  std::vector<association::RevolutionSplitter::State> revolutions;
  std::vector<std::pair<double, Report>> held_plots;
  /// The tracked path's labelled tracks (TrackLabels::entries()).
  std::vector<std::pair<association::TrackLabels::Key, std::uint64_t>> track_labels;
  PipelineCounts counts;
  double last_time_s = -std::numeric_limits<double>::infinity();
  /// The network checks' data, when they were on (a state without them, or a pipeline with
  /// them off, starts the checks afresh).
  std::optional<graph::EdgeMonitor::State> monitor;
};

/// Throws InputError ("state.sites...") unless `state` was made on `network`'s radars (ids,
/// positions and sigmas, in order): a check that needs no pipeline, made before reading data.
void checkStateNetwork(const PipelineState& state, const Network& network);

class Pipeline {
 public:
  /// Throws InputError naming the bad field of `network` or `options`.
  Pipeline(Network network, std::shared_ptr<const BiasModel> model, PipelineOptions options);

  /// Buffers one radar's scan. Times must not decrease across calls; the reports of one time
  /// are processed together once a later time arrives, or at flush(). A scan older than what
  /// was processed is counted (rejected_out_of_order), not used.
  void addRadarScan(const RadarScan& scan);
  /// Cooperative targets' own positions at `time_s` (used on the direct path). Also marks a
  /// batch at `time_s`: on the direct path the estimator then sees a scan at that time even if
  /// no radar reported.
  void addReferences(double time_s, std::vector<ReferenceReport> references);
  /// `radar`'s antenna passed north at `time_s` (an ASTERIX CAT034 north marker): on the
  /// tracked path its open revolution is complete. Times as for addRadarScan; a marker goes
  /// before the reports of its own time.
  void addNorthMarker(RadarIndex radar, double time_s);
  /// Processes the buffered reports.
  void flush();
  /// Processes the buffered reports and decides the front end's pending ones.
  void finish();

  /// The current estimate (see the cost note above).
  BiasEstimate estimate() const { return estimator_->estimate(); }
  /// The network checks at the current estimate (enabled false when they are off). They cover
  /// every report the run has taken, across a restore from a state that holds them. Cost: a solve
  /// of the estimate and, per edge, small solves per change boundary (at most
  /// check_options.max_blocks).
  NetworkDiagnostics diagnostics() const;
  /// `estimate` with nothing applied of the radars `diagnostics` withholds.
  static BiasEstimate withheld(BiasEstimate estimate, const NetworkDiagnostics& diagnostics);
  /// `report` of `radar` with the applied components of `estimate` removed.
  Vec3 compensate(const Report& report, const BiasEstimate& estimate) const;

  /// The estimator whose estimate is reported (with a window, the older of the two).
  const RegistrationEstimator& estimator() const { return *estimator_; }
  /// What became of every target-scan report given to the estimators: each counted once, also
  /// across the window's estimator replacements.
  IntakeCounts intake() const;
  /// The front end on the tracked path, else null.
  const association::AssociationFrontEnd* frontEnd() const { return front_end_.get(); }
  /// On the tracked path: the local track reports of the last batch given to the front end,
  /// and the live tracks' labels (from the labels of their reports; those of the truth mode).
  const std::vector<association::LocalTrackReport>& lastTrackBatch() const { return batch_; }
  const association::TrackLabels& trackLabels() const { return *track_labels_; }
  const Network& network() const { return network_; }
  const PipelineOptions& options() const { return options_; }
  const BiasModel& model() const { return *model_; }
  Fusion fusion() const { return fusion_; }
  const PipelineCounts& counts() const { return counts_; }
  /// Time of the last batch processed (-inf before the first).
  double time() const { return last_time_; }
  /// The time of the batch being collected (reports of one time wait for the rest of their
  /// time), or none.
  std::optional<double> pendingTime() const {
    return pending_batch_ ? std::optional<double>(pending_time_) : std::nullopt;
  }

  /// Processes what is buffered (flush()) and returns the state: the estimators', and on the
  /// tracked path the local trackers' and the front end's. Take it before finish(), which
  /// decides the front end's pending reports. Cost: a copy of the estimators' information
  /// (and, for the dynamic estimator, of the open targets' filters and stored reports).
  PipelineState state();
  /// Continues from `state` as the pipeline that saved it would have: the estimates then
  /// equal an uninterrupted run's to round-off. Only on a pipeline that has processed nothing
  /// yet. Throws InputError naming the field when `state` was made on another network
  /// (sites), with another estimator, fusion, window or path, or does not fit them.
  void restore(const PipelineState& state);

 private:
  void process();
  // The tracked path (pipeline_tracked.cpp): this batch's scans split into revolutions, the
  // complete ones tracked, the track reports associated, and the estimator fed.
  void processTracked(double t);
  void trackRevolution(RadarIndex radar, const association::Revolution& rev, bool& any_labels);
  // Ends every radar's open revolution (all of them at the data's end, else those open past
  // the slowest turn before t) and tracks it.
  void endRevolutions(double t, bool all, bool& any_labels);
  void finishTracked();
  void associate(double t, bool any_labels);
  // The held plots no open revolution can precede, to the dynamic estimator in time order
  // (all of them with `all`).
  void releasePlots(double t, bool all);
  void feed(const Scan& scan);
  // The state's trackers, front end and labels, restored into the given new objects.
  void restoreTrackedPath(const PipelineState& s, std::vector<association::LocalTracker>& trackers,
                          std::vector<association::RevolutionSplitter>& splitters,
                          std::unique_ptr<association::AssociationFrontEnd>& front_end,
                          association::TrackLabels& labels) const;
  void addPlausible(const RadarScan& scan);
  void monitor(const Scan& scan);

  Network network_;
  std::shared_ptr<const BiasModel> model_;
  PipelineOptions options_;
  Fusion fusion_;
  std::unique_ptr<RegistrationEstimator> estimator_;
  // The window: the younger estimator, the report times both started at, the older one's
  // intake when the younger started, and the intake of the estimators replaced.
  std::unique_ptr<RegistrationEstimator> younger_;
  double started_s_ = 0.0, younger_started_s_ = 0.0;
  bool started_ = false;
  IntakeCounts intake_before_younger_, intake_replaced_;
  std::unique_ptr<association::AssociationFrontEnd> front_end_;
  std::vector<association::LocalTracker> trackers_;
  std::shared_ptr<association::TrackLabels> track_labels_;  // shared with the front end
  std::vector<RadarScan> pending_;
  std::vector<ReferenceReport> pending_references_;
  std::vector<RadarIndex> pending_north_;
  std::vector<association::RevolutionSplitter> splitters_;  // tracked path, one per radar
  std::vector<std::pair<double, Report>> held_plots_;       // tracked path, dynamic estimator
  bool pending_batch_ = false;
  double pending_time_;
  double last_time_;
  PipelineCounts counts_;
  std::unique_ptr<graph::EdgeMonitor> monitor_;  // the network checks, when on
  // Scratch reused between batches.
  std::vector<association::LocalTrackReport> batch_;
  std::vector<std::uint64_t> batch_labels_;
  std::vector<std::size_t> index_;
};

}  // namespace radreg::pipeline
