// Registration of a network of any number of radars: scans are grouped into target-scans,
// turned into information by a fusion strategy, merged, and solved with the gauge fixed by
// priors, reference radars or cooperative targets (docs/model.md, sec. 9).
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <thread>
#include <unordered_map>
#include <vector>

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/divergence.hpp"
#include "radreg/engine/estimator.hpp"
#include "radreg/engine/information.hpp"
#include "radreg/engine/pairwise_estimator.hpp"
#include "radreg/engine/parallel.hpp"
#include "radreg/engine/prior.hpp"
#include "radreg/engine/radar_pair_graph.hpp"
#include "radreg/engine/scan_fusion.hpp"
#include "radreg/engine/target_grouping.hpp"
#include "radreg/engine/target_scan.hpp"

namespace radreg {

struct NetworkOptions {
  JacobianPoint jacobian = JacobianPoint::kFused;  ///< Default: fused position (eq. 7).
  bool relinearize = true;      ///< Default: each scan linearised at the current estimate.
  int max_iterations = 5;       ///< Iterated update, as in PairwiseOptions. Default 5.
  double iteration_step = 0.1;  ///< In sensor sigmas. Default 0.1.
  /// The linearisation point is re-solved once the information (normalised trace) has grown
  /// by this fraction since the last solve: a scan that adds little moves the estimate by
  /// little, and the linearisation error is second order in that move. 0 re-solves after
  /// every scan. Default 0.1.
  double relinearize_growth = 0.1;
  /// addScans: at most this many scans grouped and evaluated ahead of their update (1: one
  /// at a time, as addScan). Default 4.
  int lookahead = 4;
  ObservabilityOptions observability;
  /// The residual test (eqs. 33b-d): an estimate that fails it is kDiverged, nothing applied.
  /// Default: the chi-square test at 1e-6.
  ResidualTestOptions residuals;
  /// Per radar, empty for none. Throws InputError if a radar is both a reference and given a
  /// prior, or if a prior sigma is not positive.
  std::vector<RadarPrior> priors;
  /// A prior over all radars at once (any mean, full information), added to `priors`.
  /// Default: none.
  BiasPrior prior;
  void validate(std::size_t num_radars) const;
};

/// Network registration over all radars of `sites`, with `fusion` deciding how target-scans
/// become information. Also keeps each work unit's accumulated information (by radar set),
/// which the consistency checks use.
class NetworkEstimator final : public RegistrationEstimator {
 public:
  NetworkEstimator(std::vector<RadarSite> sites, std::shared_ptr<const BiasModel> model,
                   std::shared_ptr<const ScanFusion> fusion, NetworkOptions options = {});

  void addScan(const Scan& scan) override;
  /// The same state, bit for bit, as addScan on each scan in turn. With two threads or more,
  /// the scans up to and including the next one expected to re-solve the linearisation point
  /// are a run: each is grouped and evaluated at the run's point in a serial task of its own
  /// (its data stays on one core), up to options().lookahead ahead, while the updates are
  /// applied in scan order as the evaluations come in (a pipeline). A run's last scan is
  /// evaluated on all threads, and while it re-solves, another thread groups the next run's
  /// first scan. A scan after one that re-solved unexpectedly is evaluated again
  /// (docs/model.md, sec. 9).
  void addScans(std::span<const Scan> scans) override;
  /// What addScans did: scans that went through its pipeline; of those, scans evaluated again
  /// because an earlier one of their run re-solved after all, and scans grouped during the
  /// re-solve before them.
  struct BatchCounts {
    std::int64_t pipelined = 0;
    std::int64_t re_evaluated = 0;
    std::int64_t grouped_ahead = 0;
  };
  const BatchCounts& batchCounts() const { return batch_; }
  /// The linearisation solves so far, the serial part of an update: how many, how many of
  /// them factorised the system (the others were conjugate gradients on the last factor), the
  /// iterations of those, their wall time and that of the factorisations in it. Diagnostics,
  /// not state (restore() keeps them).
  struct SolveCounts {
    std::int64_t solves = 0;
    std::int64_t factorizations = 0;
    std::int64_t iterations = 0;
    double seconds = 0.0;
    double factorization_seconds = 0.0;  ///< Assembly, analysis and numeric factorisation.
  };
  const SolveCounts& solveCounts() const { return solve_counts_; }
  /// Data information only (without priors), mergeable with other estimators'.
  BiasInformation information() const override;
  /// Solution with the priors added and the reference radars fixed.
  BiasEstimate estimate() const override;
  const IntakeCounts& intake() const override { return intake_; }
  std::string divergenceReason() const override;
  ResidualFit residualFit() const override;

  /// The radar-pair graph with each work unit's accumulated information attached (one unit per
  /// radar set seen so far).
  const RadarPairGraph& graph() const { return graph_; }
  const std::vector<RadarSite>& sites() const { return sites_; }
  const NetworkOptions& options() const { return options_; }
  /// `info` with the priors added, and the reference mask.
  BiasInformation withPriors(const BiasInformation& info) const;
  const std::vector<bool>& fixed() const { return fixed_; }
  /// The biases at which the next scan is linearised.
  const VecX& linearizationPoint() const { return b_lin_; }
  VecX biasLinearization() const override { return b_lin_; }

  /// Everything the estimator has learnt, as plain data: restore() on a new estimator over the
  /// same sites and options continues as this one would, to round-off (the solver's caches
  /// are rebuilt, not saved).
  struct State {
    std::vector<LocalInformation> units;  ///< Per radar set, in radar-set order.
    VecX linearization_point;
    double trace = 0.0;           ///< Normalised information trace of all units.
    double last_trace = 0.0;      ///< ... of the last scan's units.
    double trace_at_solve = 0.0;  ///< ... at the last linearisation solve.
    IntakeCounts intake;
    BatchCounts batch;
  };
  State state() const;
  /// Replaces what this estimator has learnt by `state`. Throws InputError naming the field
  /// when it does not fit the network (sizes, radar indices, non-finite values).
  void restore(const State& state);
  const char* stateKind() const override { return "network"; }
  StateNode saveState() const override;
  void restoreState(const StateReader& state) override;

  NetworkEstimator(NetworkEstimator&&) noexcept;
  NetworkEstimator& operator=(NetworkEstimator&&) noexcept;
  ~NetworkEstimator() override;

 private:
  struct SolveCache;
  /// The estimate and, when the residual test fails, why; `fit` gets the goodness of fit.
  BiasEstimate solveChecked(std::string* reason, ResidualFit* fit = nullptr) const;
  /// A fast solve for the linearisation point: the noise-normalised information with the
  /// priors, the reference radars removed and a tiny ridge (1e-9 of its largest diagonal, so
  /// that gauge directions stay near zero). It is factored as a sparse Cholesky over its
  /// non-zero blocks (one per radar), or solved by conjugate gradients preconditioned with the
  /// last factorisation; the symbolic analysis is kept while the block pattern stays. The full
  /// observability analysis is left to estimate(). Returns false without information.
  bool linearizationSolve(VecX& b);
  /// linearizationSolve over blocks of F components (SolveCache::width).
  template <int F>
  bool blockSolve(VecX& b);
  /// Adds a scan's units into the per-radar-set totals.
  void accumulateUnits(std::vector<LocalInformation>& units);
  /// The update from a scan's target-scans: `evaluated`, if given, is their information at
  /// the current linearisation point, and holds the spent units on return.
  void update(const TargetScans& target_scans, std::vector<LocalInformation>* evaluated);
  /// Whether the scan `ahead` scans from now (1: the next) will likely re-solve, each scan's
  /// information trace taken as the last one's.
  bool solveExpected(int ahead = 1) const;
  /// Makes info_ the sum of the graph's units, if it is not (the block sums a re-solve starts
  /// from).
  void ensureBlockInformation();

  std::vector<RadarSite> sites_;
  std::shared_ptr<const BiasModel> model_;
  std::shared_ptr<const ScanFusion> fusion_;
  NetworkOptions options_;
  std::vector<bool> fixed_;
  // The per-radar-set totals (the units on graph_) are the state; info_, their sum as 3x3
  // blocks, is what the linearisation solve reads. A scan that needs no solve only adds to the
  // units (and to trace_), and info_ is brought up to date from them at the next solve.
  BlockInformation info_;
  bool info_current_ = true;  // info_ == the sum of the units
  double trace_ = 0.0;        // normalised trace of the sum of the units
  double last_trace_ = 0.0;   // normalised trace of the last scan's units
  BatchCounts batch_;
  SolveCounts solve_counts_;
  VecX b_lin_;
  double trace_at_solve_ = 0.0;  // normalised information trace at the last solve
  IntakeCounts intake_;
  RadarPairGraph graph_;
  GroupingBuffer order_;
  TargetScans scan_targets_;
  struct BatchSlot {  // one scan in flight in addScans
    IntakeCounts counts;
    GroupingBuffer order;
    TargetScans target_scans;
    std::vector<LocalInformation> units;
    std::thread::id owner;  // the thread that evaluated `units`
  };
  std::vector<BatchSlot> slots_;
  BatchSlot next_;  // the next run's first scan, grouped during a re-solve
  /// Groups `scan` (or takes next_, where it was grouped ahead) into `s` and evaluates its
  /// target-scans at `b_spec`.
  void evaluateScan(BatchSlot& s, const Scan& scan, bool grouped_ahead, const VecX& b_spec,
                    const Parallel& inner);
  std::unique_ptr<SolveCache> solve_;
};

}  // namespace radreg
