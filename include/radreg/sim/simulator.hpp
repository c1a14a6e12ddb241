// Synthetic reports of a scenario: what a real network would produce, with the truth kept
// beside the data for scoring only.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/network.hpp"
#include "radreg/pipeline/pipeline.hpp"
#include "radreg/sim/scenario.hpp"

namespace radreg::sim {

/// Seed of Monte Carlo run `run` of a study seeded with `seed`: a SplitMix64 mix, so that run
/// k's data depend on (seed, k) only, never on the thread that runs it.
std::uint64_t runSeed(std::uint64_t seed, std::uint64_t run);

/// The truth beside one scan: the true ENU position for each report, in report order.
struct ScanTruth {
  std::vector<Vec3> positions;
};

/// One simulated run: the scans, and their truth.
struct SimulatedRun {
  std::vector<Scan> scans;
  std::vector<ScanTruth> truth;
  std::vector<TargetPath> paths;  ///< Each target's true path in this run.
};

/// Simulates every scan of `scenario` with reports y = distort(h(p), b) + w, w ~ N(0, sigma^2)
/// per component, drawn from `rng` in a fixed order (scan, radar, target, component).
/// Report labels are target indices (truth association).
SimulatedRun simulateRun(const Scenario& scenario, const BiasModel& model, std::mt19937_64& rng);

/// One scan of one radar at its own time: detections (Pd) and Poisson clutter uniform in its
/// coverage, as the pipeline takes them. Its `labels[i]` are the truth: report i's target
/// index, or association::kNoLabel for clutter. Beside it, for scoring only, `positions[i]`
/// is each report's true position (NaN for clutter).
struct SimulatedScan : pipeline::RadarScan {
  std::vector<Vec3> positions;
};

/// Every radar's scans at its own period and phase (outages skipped), sorted by time, then
/// radar. Each radar draws from its own stream seeded by (seed, radar), so that one radar's
/// data do not depend on another's settings. Report labels are meaningless (0): association
/// must find which reports are the same aircraft.
/// The targets' true paths behind simulateRadarScans(scenario, model, seed).
std::vector<TargetPath> radarScanPaths(const Scenario& scenario, std::uint64_t seed);
std::vector<SimulatedScan> simulateRadarScans(const Scenario& scenario, const BiasModel& model,
                                              std::uint64_t seed);

}  // namespace radreg::sim
