// The production fusion path: one scan's target-scans are split into work units by the set of
// radars that see them (an edge of the radar-pair graph, or a clique where three or more
// radars see the target), evaluated in parallel on oneTBB, and returned in radar-set order.
#pragma once

#include "radreg/engine/network_estimator.hpp"

namespace radreg::graph {

class GraphFusion final : public ScanFusion {
 public:
  /// `threads`: 0 uses the current task arena, 1 the serial path.
  explicit GraphFusion(int threads = 0) : threads_(threads) {}
  const char* name() const override { return "graph"; }
  /// Pair units use the pseudo-measurement (eqs. 5-7); clique units and cooperative targets
  /// the Schur complement of the position (eq. 13), so that no target-scan is over-counted.
  std::vector<LocalInformation> evaluate(const std::vector<RadarSite>& sites,
                                         const BiasModel& model,
                                         const std::vector<TargetScan>& target_scans,
                                         const VecX& b_lin, JacobianPoint point) const override;
  /// Parallel over the radars' rows of the network information: each row block is summed by
  /// one task in unit order, so the bits equal the serial merge's.
  void merge(const std::vector<LocalInformation>& units, double sign,
             BiasInformation& info) const override;
  /// groupTargetScans with a parallel sort (the keys are unique: deterministic).
  std::vector<TargetScan> group(const Scan& scan, std::size_t num_radars, IntakeCounts& intake,
                                GroupingBuffer& order) const override;

 private:
  int threads_;
};

}  // namespace radreg::graph
