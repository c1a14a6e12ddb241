// The edge monitor's accumulation: every radar pair's pseudo-measurements, by half, pair-only
// and time block, its saved state and its radar-pair graph (docs/model.md sec. 10).
#include <cmath>
#include <string>

#include "radreg/engine/error.hpp"
#include "radreg/graph/consistency.hpp"

namespace radreg::graph {

EdgeMonitor::Acc& EdgeMonitor::Acc::operator+=(const Acc& o) {
  Y += o.Y;
  y += o.y;
  cost += o.cost;
  n += o.n;
  return *this;
}

EdgeMonitor::EdgeMonitor(std::vector<RadarSite> sites, std::shared_ptr<const BiasModel> model,
                         ConsistencyOptions options)
    : sites_(std::move(sites)),
      model_(std::move(model)),
      options_(options),
      graph_(sites_.size()),
      block_s_(options.block_s) {
  validateSites(sites_);
  options_.validate();
  if (!model_) throw InputError("model", "a bias model is required");
}

void EdgeMonitor::mergeBlocks() {
  // Neighbours merge: the blocks double in length, and their count halves.
  for (auto& [edge, blocks] : blocks_) {
    std::vector<Acc> merged((blocks.size() + 1) / 2);
    for (std::size_t i = 0; i < blocks.size(); ++i) merged[i / 2] += blocks[i];
    blocks = std::move(merged);
  }
  block_s_ *= 2.0;
}

void EdgeMonitor::addToBlock(const Edge& e, double time_s, const Acc& add) {
  auto index = [&] { return static_cast<std::size_t>(std::floor((time_s - first_s_) / block_s_)); };
  std::size_t k = index();
  while (k >= static_cast<std::size_t>(options_.max_blocks)) {
    mergeBlocks();
    k = index();
  }
  std::vector<Acc>& blocks = blocks_[e];
  if (blocks.size() <= k) blocks.resize(k + 1);
  blocks[k] += add;
}

void EdgeMonitor::addScan(const Scan& scan, const VecX& b_lin) {
  groupTargetScans(scan, sites_, intake_, order_, target_scans_);
  if (std::isnan(first_s_)) first_s_ = scan.time_s;
  last_s_ = scan.time_s;
  const int half = options_.split_time_s > 0.0 && scan.time_s >= options_.split_time_s ? 1 : 0;
  for (std::size_t t = 0; t < target_scans_.size(); ++t) {
    const auto reports = target_scans_.reportsOf(t);
    for (std::size_t i = 0; i < reports.size(); ++i) {
      for (std::size_t j = i + 1; j < reports.size(); ++j) {
        const Report& a = *reports[i];
        const Report& b = *reports[j];
        const PairVec bl = pairBiases(b_lin, a.radar, b.radar);
        const PairLinearization lin = linearizePair(
            sites_[a.radar], sites_[b.radar], *model_, a.polar, b.polar, bl, JacobianPoint::kFused,
            true, a.extra_sigma_m * a.extra_sigma_m, b.extra_sigma_m * b.extra_sigma_m);
        Acc add;
        addPseudoMeasurement(lin, bl, add.Y, add.y, &add.cost);
        add.n = 1;
        acc_[{a.radar, b.radar, half}] += add;
        addPair(graph_, a.radar, b.radar);
        if (reports.size() == 2 && !target_scans_.references[t])
          pair_only_[{a.radar, b.radar}] += add;
        if (block_s_ > 0.0) addToBlock({a.radar, b.radar}, scan.time_s, add);
      }
    }
  }
}

EdgeMonitor::State EdgeMonitor::state(std::size_t max_records) const {
  using Part = State::Part;
  State st;
  st.first_s = first_s_;
  st.last_s = last_s_;
  auto fixed = [&] {
    std::vector<State::Record> out;
    for (const auto& [key, acc] : acc_)
      out.push_back({std::get<2>(key) == 0 ? Part::kFirstHalf : Part::kSecondHalf, std::get<0>(key),
                     std::get<1>(key), 0, acc});
    for (const auto& [ab, acc] : pair_only_)
      out.push_back({Part::kPairOnly, ab.first, ab.second, 0, acc});
    return out;
  };
  EdgeMonitor coarse = *this;  // merged on a copy when the blocks are too many
  for (;;) {
    st.records = fixed();
    for (const auto& [ab, blocks] : coarse.blocks_)
      for (std::size_t k = 0; k < blocks.size(); ++k)
        if (blocks[k].n > 0)
          st.records.push_back({Part::kBlock, ab.first, ab.second, static_cast<int>(k), blocks[k]});
    st.block_s = coarse.block_s_;
    if (st.records.size() <= max_records || coarse.block_s_ <= 0.0) return st;
    std::size_t most = 0;
    for (const auto& [ab, blocks] : coarse.blocks_) most = std::max(most, blocks.size());
    if (most <= 1) return st;  // one block per edge: nothing left to merge
    coarse.mergeBlocks();
  }
}

void EdgeMonitor::restore(const State& st) {
  using Part = State::Part;
  const auto m = static_cast<RadarIndex>(sites_.size());
  if (!st.records.empty() &&
      !(std::isfinite(st.first_s) && std::isfinite(st.last_s) && st.first_s <= st.last_s))
    throw InputError("monitor.first_s", "must be finite and at most last_s when data are held");
  const bool blocks = options_.block_s > 0.0;
  if (blocks && !(st.block_s >= options_.block_s && std::isfinite(st.block_s)))
    throw InputError("monitor.block_s", "must be at least the block length of the options (" +
                                            std::to_string(options_.block_s) + " s), got " +
                                            std::to_string(st.block_s));
  decltype(acc_) acc;
  decltype(pair_only_) pair_only;
  decltype(blocks_) block_map;
  for (std::size_t i = 0; i < st.records.size(); ++i) {
    const State::Record& r = st.records[i];
    const std::string field = "monitor.records[" + std::to_string(i) + "]";
    if (!(r.a >= 0 && r.a < r.b && r.b < m))
      throw InputError(field, "must join radars a < b of the network's " + std::to_string(m) +
                                  ", got " + std::to_string(r.a) + " and " + std::to_string(r.b));
    if (!(r.acc.Y.allFinite() && r.acc.y.allFinite() && std::isfinite(r.acc.cost) && r.acc.n >= 0))
      throw InputError(field, "must hold finite values and a count >= 0");
    switch (r.part) {
      case Part::kFirstHalf:
      case Part::kSecondHalf:
        acc[{r.a, r.b, r.part == Part::kFirstHalf ? 0 : 1}] += r.acc;
        break;
      case Part::kPairOnly:
        pair_only[{r.a, r.b}] += r.acc;
        break;
      case Part::kBlock: {
        if (!blocks || r.block < 0 || r.block >= options_.max_blocks)
          throw InputError(field, "a block must be in [0, " + std::to_string(options_.max_blocks) +
                                      ") with blocks on, got " + std::to_string(r.block));
        std::vector<Acc>& v = block_map[{r.a, r.b}];
        if (v.size() <= static_cast<std::size_t>(r.block))
          v.resize(static_cast<std::size_t>(r.block) + 1);
        v[static_cast<std::size_t>(r.block)] += r.acc;
        break;
      }
    }
  }
  RadarPairAdjacency g(sites_.size());
  for (const State::Record& r : st.records) addPair(g, r.a, r.b);
  graph_ = std::move(g);
  acc_ = std::move(acc);
  pair_only_ = std::move(pair_only);
  blocks_ = std::move(block_map);
  block_s_ = blocks ? st.block_s : options_.block_s;
  first_s_ = st.first_s;
  last_s_ = st.last_s;
}

std::vector<EdgeInfo> EdgeMonitor::edges() const {
  std::map<Edge, Acc> whole;
  for (const auto& [key, acc] : acc_) whole[{std::get<0>(key), std::get<1>(key)}] += acc;
  std::vector<EdgeInfo> out;
  for (const auto& [ab, acc] : whole) {
    // Over the offsets (range, azimuth, elevation) of the pair, whatever else is estimated.
    Mat6 Y;
    Y << acc.Y.block<3, 3>(0, 0), acc.Y.block<3, 3>(0, kBiasDim), acc.Y.block<3, 3>(kBiasDim, 0),
        acc.Y.block<3, 3>(kBiasDim, kBiasDim);
    out.push_back(pairEdge(sites_, ab.first, ab.second, acc.n, Y));
  }
  return out;
}

}  // namespace radreg::graph
