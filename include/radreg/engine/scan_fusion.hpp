// How a scan's target-scans become information on the biases: the interface of the network
// estimator's fusion strategies, and the exact and naive ones (docs/model.md, sec. 9).
#pragma once

#include <vector>

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/information.hpp"
#include "radreg/engine/network.hpp"
#include "radreg/engine/pairwise_estimator.hpp"
#include "radreg/engine/parallel.hpp"
#include "radreg/engine/target_grouping.hpp"

namespace radreg {

/// Turns one scan's target-scans into information at the linearisation point. It returns one
/// LocalInformation per work unit (radar set), in an order that depends on the data only, so
/// that results do not depend on how the work was scheduled.
class ScanFusion {
 public:
  virtual ~ScanFusion() = default;
  virtual const char* name() const = 0;
  virtual std::vector<LocalInformation> evaluate(const std::vector<RadarSite>& sites,
                                                 const BiasModel& model,
                                                 const TargetScans& target_scans, const VecX& b_lin,
                                                 JacobianPoint point) const = 0;
  /// The same with the fusion's own loops on `parallel`: serialParallel() for a task that
  /// already has a thread to itself. Default: evaluate(), whose loops are the fusion's own.
  virtual std::vector<LocalInformation> evaluateOn(const std::vector<RadarSite>& sites,
                                                   const BiasModel& model,
                                                   const TargetScans& target_scans,
                                                   const VecX& b_lin, JacobianPoint point,
                                                   const Parallel& parallel) const {
    (void)parallel;
    return evaluate(sites, model, target_scans, b_lin, point);
  }
  /// The schedule of the estimator's other per-scan loops (grouping, merging); serial here.
  virtual const Parallel& parallel() const { return serialParallel(); }
};

/// The exact reference: every target-scan's Schur complement of its position (eq. 13), in
/// target-scan order; one unit per radar set, summed serially.
class ExactFusion final : public ScanFusion {
 public:
  const char* name() const override { return "exact"; }
  std::vector<LocalInformation> evaluate(const std::vector<RadarSite>& sites,
                                         const BiasModel& model, const TargetScans& target_scans,
                                         const VecX& b_lin, JacobianPoint point) const override;
};

/// The naive baseline: every pair of radars of a target-scan as an independent
/// pseudo-measurement. It over-counts by about k/2 for k radars (docs/model.md, sec. 9).
/// Cooperative references are ignored.
class NaivePairsFusion final : public ScanFusion {
 public:
  const char* name() const override { return "naive"; }
  std::vector<LocalInformation> evaluate(const std::vector<RadarSite>& sites,
                                         const BiasModel& model, const TargetScans& target_scans,
                                         const VecX& b_lin, JacobianPoint point) const override;
};

}  // namespace radreg
