// Consistency of a network solution with each radar pair's own data: per edge, the pair's
// pseudo-measurement estimate of the relative bias against the network's (a Hausman test) and
// the pair's first-half against its second-half estimate (a stationarity test); around each
// cycle of a cycle basis of the pair-only edges, the closure of the relative biases. The radar
// whose edges fail is named as the suspect (docs/model.md, sec. 10).
#pragma once

#include <limits>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "radreg/engine/divergence.hpp"
#include "radreg/engine/network_estimator.hpp"
#include "radreg/graph/radar_graph.hpp"

namespace radreg::graph {

struct ConsistencyOptions {
  /// False-alarm probability of the whole check on fault-free data: each of the n tests runs
  /// at alpha / n (Bonferroni), so large networks do not alarm more often. Default 0.01.
  double alpha = 0.01;
  /// Data before and after this time form the two halves of the stationarity test; <= 0
  /// disables it. Default 0.
  double split_time_s = 0.0;
  /// Without a split time: the data are kept in blocks of `block_s` seconds of report time, and
  /// each edge's change test compares the data before and after every boundary between blocks
  /// (the bias-change alarm, which gives the time of the change; docs/model.md sec. 10a, eq. 34). 0
  /// (default): no blocks, no change test.
  double block_s = 0.0;
  /// At most this many blocks: past it, neighbouring blocks merge and the block length doubles,
  /// so memory stays bounded over any run. Default 64.
  int max_blocks = 64;
  /// The goodness of fit of each edge's pseudo-measurements at the network estimate (docs/model.md
  /// eq. 35), over the last `fit_window_s` seconds of blocks (0: all the data). Needs blocks.
  /// Default off (alpha 0 and no variance-factor bound).
  ResidualTestOptions fit{0.0, std::numeric_limits<double>::infinity()};
  double fit_window_s = 0.0;
  /// The square of the factor by which the reports' sigmas understate their errors' spread
  /// (the time-aligned reports of local tracks, correlated in time): every covariance the tests
  /// use is multiplied by it. Default 1.
  double variance_factor = 1.0;
  /// Throws InputError naming the bad option.
  void validate() const;
};

struct EdgeTest {
  enum class Kind { kNetwork, kStationarity, kCycle, kChange, kFit };
  Kind kind = Kind::kNetwork;
  RadarIndex a = 0, b = 0;  ///< The edge; for a cycle, its closing (non-tree) edge.
  std::int64_t pairs = 0;   ///< Pseudo-measurements behind the edge's estimate.
  double chi2 = 0.0;
  int dof = 0;
  double threshold = 0.0;  ///< chi2 quantile at 1 - alpha for dof (kFit: see fitTests).
  bool alarm = false;
  std::vector<RadarIndex> cycle;  ///< kCycle: the radars around the cycle, in order.
  /// kChange: the time of the most likely change (a block boundary); kFit: the start of the
  /// window tested. NaN for the other kinds.
  double time_s = std::numeric_limits<double>::quiet_NaN();
};
const char* toString(EdgeTest::Kind k);

struct ConsistencyReport {
  std::vector<EdgeTest> tests;
  std::vector<RadarIndex> suspects;  ///< Empty when no alarm, or when no radar stands out.
  bool alarm = false;
  /// One line: tests run, alarms, suspects.
  std::string briefReport(const std::vector<RadarSite>& sites) const;
  /// One line per failing test, naming its radars and, for a change, its time; then the
  /// suspect.
  std::vector<std::string> alarmLines(const std::vector<RadarSite>& sites) const;
};

/// Accumulates every radar pair's pseudo-measurements over all target-scans the pair shares
/// (including those of larger cliques: these estimates are for testing, never fused).
class EdgeMonitor {
 public:
  EdgeMonitor(std::vector<RadarSite> sites, std::shared_ptr<const BiasModel> model,
              ConsistencyOptions options = {});
  /// Adds a scan, linearised at the network's current estimate `b_lin` (kBiasDim per radar).
  /// Scans come in time order.
  void addScan(const Scan& scan, const VecX& b_lin);
  /// Tests the edges against `net`'s solution. On an alarm the suspect is found by (1) the
  /// radar on at least two failing stationarity, change or fit tests, more than any other,
  /// else (2) leaving each radar out: the network solved without the work units that contain
  /// it, the radar whose removal leaves the other edges consistent (and no other radar's
  /// does) is the suspect.
  ConsistencyReport check(const NetworkEstimator& net) const;
  /// The same against any estimator's `estimate` (all radars); `unestimated` flags the
  /// components that are not estimated (kBiasDim per radar). Without `net`, only rule (1)
  /// names a suspect.
  ConsistencyReport check(const BiasEstimate& estimate, const std::vector<bool>& unestimated,
                          const NetworkEstimator* net = nullptr) const;
  /// The radar-pair graph of the pairs seen so far (its edges carry no units: the monitor's
  /// data are its own accumulators), kept up to date as scans are added.
  const RadarPairAdjacency& graph() const { return graph_; }
  /// The report of every edge of graph(), ordered by (a, b): its shared target-scans and the
  /// eigenvalues of the noise-normalised information of the pair's offsets.
  std::vector<EdgeInfo> edges() const;
  /// Report times of the first and the last scan added (NaN before the first).
  double firstTime() const { return first_s_; }
  double lastTime() const { return last_s_; }

  /// One edge's pseudo-measurements over a stretch of the data.
  struct Acc {
    PairMat Y = PairMat::Zero();
    PairVec y = PairVec::Zero();
    double cost = 0.0;  ///< At zero bias in the absolute form, as LocalInformation::cost.
    std::int64_t n = 0;
    Acc& operator+=(const Acc& o);
  };
  /// Everything the monitor has accumulated, as plain data (pipeline/state_io.hpp writes it).
  struct State {
    enum class Part { kFirstHalf, kSecondHalf, kPairOnly, kBlock };
    struct Record {
      Part part = Part::kFirstHalf;
      RadarIndex a = 0, b = 0;  ///< a < b
      int block = 0;            ///< kBlock: its index from first_s in blocks of block_s
      Acc acc;
    };
    double block_s = 0.0;
    double first_s = std::numeric_limits<double>::quiet_NaN();
    double last_s = std::numeric_limits<double>::quiet_NaN();
    std::vector<Record> records;
  };
  /// The state, its blocks merged (block_s doubled) until it has at most `max_records`
  /// records, so that a saved state stays bounded in size for any network.
  State state(std::size_t max_records = 100'000) const;
  /// Replaces what the monitor holds by `state`. Throws InputError naming the field for a radar
  /// outside the network, a pair out of order, a block beyond max_blocks, non-finite values or
  /// a negative count.
  void restore(const State& state);

 private:
  using Edge = std::pair<RadarIndex, RadarIndex>;
  void mergeBlocks();
  void addToBlock(const Edge& e, double time_s, const Acc& add);
  void changeTests(const std::vector<bool>& unestimated, double alpha_test,
                   ConsistencyReport& rep) const;
  void fitTests(const BiasEstimate& est, double alpha_test, ConsistencyReport& rep) const;
  std::size_t changeTestCount() const;

  std::vector<RadarSite> sites_;
  std::shared_ptr<const BiasModel> model_;
  ConsistencyOptions options_;
  RadarPairAdjacency graph_;                                    // an edge per pair in acc_
  std::map<std::tuple<RadarIndex, RadarIndex, int>, Acc> acc_;  // (a, b, half)
  // Target-scans seen by exactly the two radars of the edge: disjoint between edges, so the
  // edges' estimates from them are independent and their cycle sums have a known covariance.
  std::map<Edge, Acc> pair_only_;
  // Per edge, its data in blocks of block_s_ seconds from first_s_ (options.block_s > 0).
  std::map<Edge, std::vector<Acc>> blocks_;
  double block_s_ = 0.0;
  double first_s_ = std::numeric_limits<double>::quiet_NaN();
  double last_s_ = std::numeric_limits<double>::quiet_NaN();
  IntakeCounts intake_;  // grouping bookkeeping; the estimator counts the reports
  GroupingBuffer order_;
  TargetScans target_scans_;
};

}  // namespace radreg::graph
