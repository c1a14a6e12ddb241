// One Monte Carlo run's outcome, what MonteCarloStudy reduces, and its byte form for runs made in
// another process (sim/run_record.cpp). Not installed.
#pragma once

#include <array>
#include <atomic>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "radreg/sim/monte_carlo.hpp"

namespace radreg::sim::detail {

struct RunResult {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  /// Its covariance is not kept: the run's NEES is taken from it before, and the summary reads
  /// no other part of it (a run of a large network would carry dim^2 numbers for nothing).
  BiasEstimate final_estimate;
  double nees = kNaN;
  MatX series;              // scans x dim, error / sigma, NaN where unobservable
  VecX raw_sq, comp_sq;     // per radar: sum of squared position errors
  Eigen::VectorXi reports;  // per radar
  IntakeCounts intake;
  graph::ConsistencyReport consistency;
  std::optional<MotionConsistency> motion;  // dynamic estimator only
  std::optional<Bounds> run_bounds;         // on this run's paths (random accelerations)
  std::vector<EdgeReport> edges;            // run 0 only
  std::vector<int> component_of;            // run 0 only
  int components = 0;
  // Association pipeline only.
  std::vector<PairScore> pairs;
  association::FrontEndCounts fe_counts;
  std::vector<association::Divergence> divergences;
  double convergence_scans = kNaN;
  double gospa_before = 0.0, gospa_after = 0.0, dup_before = 0.0, dup_after = 0.0;
  int pictures = 0;
  std::vector<std::array<double, 5>> picture, picture_before;  // run 0 only
};

/// Appends run `index`'s result to `out`: exact (doubles as their bytes), so that a summary
/// reduced from unpacked results is the one reduced from the results themselves.
void appendRun(std::string& out, int index, const RunResult& run);

/// The sizes a run of the study has; what `readRuns` checks the bytes against.
struct RunShape {
  int runs = 0;    // run indices are in [0, runs)
  int radars = 0;  // the network's radars (dim = kBiasDim x radars)
  int scans = 0;   // rows of a time series
};

/// Reads the runs `appendRun` wrote into `bytes`. Throws Error when the bytes end early, or a
/// run's sizes or indices do not fit `shape` (they come from another process of the same
/// program, and are still checked as any input is).
std::vector<std::pair<int, RunResult>> readRuns(std::string_view bytes, const RunShape& shape);

/// Run `seed` of `scenario` (its first run keeps the fused picture), for MonteCarloStudy::run.
RunResult runOnce(const Scenario& scenario, const MonteCarloOptions& options,
                  const std::shared_ptr<const BiasModel>& model, const VecX& truth,
                  const VecX& noise_sigma, std::uint64_t seed, bool first_run);

}  // namespace radreg::sim::detail

namespace radreg::sim {

struct MonteCarloStudy::Impl {
  Scenario scenario;
  MonteCarloOptions options;
  std::shared_ptr<const AdditivePolarBias> model = std::make_shared<const AdditivePolarBias>();
  VecX truth, noise_sigma;
  std::uint64_t seed = 0;
  std::vector<detail::RunResult> results;
  std::vector<std::uint8_t> done;  // not vector<bool>: runs in parallel write their own flags
  // Runs done: each counted once, after its result and flag are written (release), so that a
  // thread that reads it (acquire) sees them.
  std::atomic<int> completed{0};
  bool released = false;
  std::optional<Bounds> bounds;
};

}  // namespace radreg::sim
