// The production fusion path: one scan's target-scans are split into work units by the set of
// radars that see them (an edge of the radar-pair graph, or a clique where three or more
// radars see the target), evaluated in parallel on oneTBB, and returned in the order of their
// radar-set keys.
#pragma once

#include <memory>

#include "radreg/engine/network_estimator.hpp"
#include "radreg/graph/executor.hpp"

namespace radreg::graph {

class GraphFusion final : public ScanFusion {
 public:
  /// Its work runs on `executor` (graph/executor.hpp); by default the caller's current oneTBB
  /// arena.
  explicit GraphFusion(std::shared_ptr<const Parallel> executor = makeExecutor(0))
      : parallel_(std::move(executor)) {}
  /// On makeExecutor(threads): 0 the current arena, 1 the serial path, N an arena of N.
  explicit GraphFusion(int threads) : GraphFusion(makeExecutor(threads)) {}
  const char* name() const override { return "graph"; }
  /// Pair units use the pseudo-measurement (eqs. 5-7); clique units and cooperative targets
  /// the Schur complement of the position (eq. 13), so that no target-scan is over-counted.
  std::vector<LocalInformation> evaluate(const std::vector<RadarSite>& sites,
                                         const BiasModel& model, const TargetScans& target_scans,
                                         const VecX& b_lin, JacobianPoint point) const override;
  std::vector<LocalInformation> evaluateOn(const std::vector<RadarSite>& sites,
                                           const BiasModel& model, const TargetScans& target_scans,
                                           const VecX& b_lin, JacobianPoint point,
                                           const Parallel& parallel) const override;
  /// oneTBB loops and sorts for the estimator's grouping and merging (serial for 1 thread).
  const Parallel& parallel() const override { return *parallel_; }

 private:
  std::shared_ptr<const Parallel> parallel_;
};

}  // namespace radreg::graph
