// Consistency of a network solution with each radar pair's own data: per edge, the pair's
// pseudo-measurement estimate of the relative bias against the network's (a Hausman test) and
// the pair's first-half against its second-half estimate (a stationarity test); around each
// cycle of a cycle basis of the pair-only edges, the closure of the relative biases. The radar
// whose edges fail is named as the suspect (docs/model.md, sec. 10).
#pragma once

#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "radreg/engine/network_estimator.hpp"

namespace radreg::graph {

struct ConsistencyOptions {
  /// False-alarm probability of the whole check on fault-free data: each of the n tests runs
  /// at alpha / n (Bonferroni), so large networks do not alarm more often. Default 0.01.
  double alpha = 0.01;
  /// Data before and after this time form the two halves of the stationarity test; <= 0
  /// disables it. Default 0.
  double split_time_s = 0.0;
  /// Throws InputError naming the bad option.
  void validate() const;
};

struct EdgeTest {
  enum class Kind { kNetwork, kStationarity, kCycle };
  Kind kind = Kind::kNetwork;
  RadarIndex a = 0, b = 0;  ///< The edge; for a cycle, its closing (non-tree) edge.
  std::int64_t pairs = 0;   ///< Pseudo-measurements behind the edge's estimate.
  double chi2 = 0.0;
  int dof = 0;
  double threshold = 0.0;  ///< chi2 quantile at 1 - alpha for dof.
  bool alarm = false;
  std::vector<RadarIndex> cycle;  ///< kCycle: the radars around the cycle, in order.
};
const char* toString(EdgeTest::Kind k);

struct ConsistencyReport {
  std::vector<EdgeTest> tests;
  std::vector<RadarIndex> suspects;  ///< Empty when no alarm, or when no radar stands out.
  bool alarm = false;
  /// One line: tests run, alarms, suspects.
  std::string briefReport(const std::vector<RadarSite>& sites) const;
};

/// Accumulates every radar pair's pseudo-measurements over all target-scans the pair shares
/// (including those of larger cliques: these estimates are for testing, never fused).
class EdgeMonitor {
 public:
  EdgeMonitor(std::vector<RadarSite> sites, std::shared_ptr<const BiasModel> model,
              ConsistencyOptions options = {});
  /// Adds a scan, linearised at the network's current estimate `b_lin`.
  void addScan(const Scan& scan, const VecX& b_lin);
  /// Tests the edges against `net`'s solution. On an alarm the suspect is found by (1) the
  /// radar on at least two failing stationarity tests, else (2) leaving each radar out: the
  /// network solved without the work units that contain it, the radar whose removal leaves
  /// the other edges consistent (and no other radar's does) is the suspect.
  ConsistencyReport check(const NetworkEstimator& net) const;

 private:
  struct Acc {
    PairMat Y = PairMat::Zero();
    PairVec y = PairVec::Zero();
    std::int64_t n = 0;
  };
  std::vector<RadarSite> sites_;
  std::shared_ptr<const BiasModel> model_;
  ConsistencyOptions options_;
  std::map<std::tuple<RadarIndex, RadarIndex, int>, Acc> acc_;  // (a, b, half)
  // Target-scans seen by exactly the two radars of the edge: disjoint between edges, so the
  // edges' estimates from them are independent and their cycle sums have a known covariance.
  std::map<std::pair<RadarIndex, RadarIndex>, Acc> pair_only_;
  IntakeCounts intake_;  // grouping bookkeeping; the estimator counts the reports
  GroupingBuffer order_;
  TargetScans target_scans_;
};

}  // namespace radreg::graph
