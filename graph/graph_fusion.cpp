#include "radreg/graph/graph_fusion.hpp"

#include <Eigen/LU>
#include <algorithm>

#include "radreg/engine/information.hpp"

namespace radreg::graph {

namespace {

// A unit's target-scans are evaluated in chunks of at most this many, so that one busy radar
// set does not hold up the schedule; the chunks depend on the data only, not on the threads.
constexpr std::size_t kChunk = 128;

// A pair unit's target-scans: the pseudo-measurement (eq. 6) on fixed-size blocks of `Width`
// components per radar (BiasModel::jacobianWidth), summed in idx order.
template <int Width>
void addPairs(const std::vector<RadarSite>& sites, const BiasModel& model, const TargetScans& ts,
              const std::uint32_t* idx, std::size_t count, const VecX& b_lin, JacobianPoint point,
              LocalInformation& li) {
  const auto n = static_cast<Eigen::Index>(kBiasDim * li.radars.size());
  PairBlockMat<Width> Y = PairBlockMat<Width>::Zero();
  PairBlockVec<Width> y = PairBlockVec<Width>::Zero();
  const PairVec bl = pairBiases(b_lin, li.radars[0], li.radars[1]);
  for (std::size_t m = 0; m < count; ++m) {
    const std::size_t t = idx[m];
    const auto reports = ts.reportsOf(t);
    if (ts.references[t]) {  // a cooperative target adds absolute information
      LocalInformation tmp;
      tmp.radars = li.radars;
      tmp.Y = MatX::Zero(n, n);
      tmp.y = VecX::Zero(n);
      addTargetScanInformation(sites, model, reports, ts.references[t], b_lin, point, tmp);
      Y += compactPair<Width>(tmp.Y);
      y += compactPair<Width>(tmp.y);
      li.cost += tmp.cost;
      li.residual_dof += tmp.residual_dof;
      ++li.measurements;
      continue;
    }
    const PairLinearization lin = linearizePair(
        sites[li.radars[0]], sites[li.radars[1]], model, reports[0]->polar, reports[1]->polar, bl,
        point, true, reports[0]->extra_sigma_m * reports[0]->extra_sigma_m,
        reports[1]->extra_sigma_m * reports[1]->extra_sigma_m);
    addPseudoMeasurement<Width>(lin, bl, Y, y, &li.cost);
    li.residual_dof += 3;
    ++li.measurements;
  }
  li.Y = expandPair<Width>(Y);
  li.y = expandPair<Width>(y);
}

LocalInformation evaluateChunk(const std::vector<RadarSite>& sites, const BiasModel& model,
                               const TargetScans& ts, const std::uint32_t* idx, std::size_t count,
                               const VecX& b_lin, JacobianPoint point) {
  LocalInformation li;
  appendAtmosphere(sites, ts.radarsOf(idx[0]), li.radars);
  if (li.radars.size() != 2) {
    const auto n = static_cast<Eigen::Index>(kBiasDim * li.radars.size());
    li.Y = MatX::Zero(n, n);
    li.y = VecX::Zero(n);
    addTargetScanInformation(sites, model, ts, {idx, count}, b_lin, point, li);
    return li;
  }
  if (model.jacobianWidth() == kNarrowBiasWidth)
    addPairs<kNarrowBiasWidth>(sites, model, ts, idx, count, b_lin, point, li);
  else
    addPairs<kBiasDim>(sites, model, ts, idx, count, b_lin, point, li);
  return li;
}

}  // namespace

std::vector<LocalInformation> GraphFusion::evaluate(const std::vector<RadarSite>& sites,
                                                    const BiasModel& model,
                                                    const TargetScans& target_scans,
                                                    const VecX& b_lin, JacobianPoint point) const {
  return evaluateOn(sites, model, target_scans, b_lin, point, *parallel_);
}

namespace {

// The schedule of one evaluation: target-scans grouped by radar set, units in the order of
// their sets, target-scans within a unit in target-scan order (a sort on a total order that
// depends on the data only: deterministic). Unit u holds idx[start[u] .. start[u + 1]), in
// chunks of at most kChunk, chunk c from chunk_begin[c] and of unit chunk_unit[c].
struct Schedule {
  std::vector<std::uint32_t> idx, start, chunk_begin, chunk_unit;
};

// One integer key per radar set. Sets of up to four radars, each below 65535, pack exactly
// (radar + 1 per 16 bits, 0 past the end: the key order is the sets' lexicographic order);
// larger sets are hashed (FNV-1a over the radar indices, then a final mix).
std::uint64_t radarSetKey(std::span<const RadarIndex> radars, bool packable) {
  std::uint64_t key = 0;
  if (packable) {
    int shift = 48;
    for (RadarIndex r : radars) {
      key |= static_cast<std::uint64_t>(r + 1) << shift;
      shift -= 16;
    }
    return key;
  }
  key = 0xcbf29ce484222325ULL;
  for (RadarIndex r : radars) key = (key ^ static_cast<std::uint32_t>(r)) * 0x100000001b3ULL;
  key ^= key >> 33;
  key *= 0xff51afd7ed558ccdULL;
  key ^= key >> 33;
  return key;
}

Schedule scheduleByRadarSet(const TargetScans& target_scans, const Parallel& parallel,
                            std::size_t chunk) {
  const std::size_t g = target_scans.size();
  bool packable = true;
  for (std::size_t i = 0; i < g && packable; ++i) {
    const auto r = target_scans.radarsOf(i);
    packable = r.size() <= 4 && r.back() < 65535;
  }
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(g);
  parallel.forRange(g, 1024, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      keyed[i] = {radarSetKey(target_scans.radarsOf(i), packable), static_cast<std::uint32_t>(i)};
  });
  parallel.sortKeys(keyed);
  Schedule sch;
  std::vector<std::uint32_t>& idx = sch.idx;
  idx.resize(g);
  for (std::size_t i = 0; i < g; ++i) idx[i] = keyed[i].second;
  auto same_set = [&](std::size_t i, std::size_t j) {
    return std::ranges::equal(target_scans.radarsOf(i), target_scans.radarsOf(j));
  };
  // Packed keys are exact: equal keys are equal sets, so only hashed keys need the check
  // (a collision of two sets falls back to comparing the sets themselves), and unit
  // boundaries are key changes.
  bool collision = false;
  for (std::size_t i = 1; i < g && !collision && !packable; ++i)
    collision = keyed[i].first == keyed[i - 1].first && !same_set(idx[i - 1], idx[i]);
  if (collision) {
    auto less = [&](std::uint32_t i, std::uint32_t j) {
      const auto a = target_scans.radarsOf(i), b = target_scans.radarsOf(j);
      if (std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end())) return true;
      if (std::lexicographical_compare(b.begin(), b.end(), a.begin(), a.end())) return false;
      return i < j;
    };
    std::sort(idx.begin(), idx.end(), less);
  }
  for (std::size_t i = 0; i < g; ++i) {
    const bool new_unit =
        i == 0 || (packable ? keyed[i].first != keyed[i - 1].first : !same_set(idx[i - 1], idx[i]));
    if (new_unit) sch.start.push_back(static_cast<std::uint32_t>(i));
    if (new_unit || i - sch.chunk_begin.back() == chunk) {
      sch.chunk_begin.push_back(static_cast<std::uint32_t>(i));
      sch.chunk_unit.push_back(static_cast<std::uint32_t>(sch.start.size() - 1));
    }
  }
  sch.start.push_back(static_cast<std::uint32_t>(g));
  sch.chunk_begin.push_back(static_cast<std::uint32_t>(g));
  return sch;
}

}  // namespace

std::vector<LocalInformation> GraphFusion::evaluateOn(const std::vector<RadarSite>& sites,
                                                      const BiasModel& model,
                                                      const TargetScans& target_scans,
                                                      const VecX& b_lin, JacobianPoint point,
                                                      const Parallel& parallel) const {
  const Schedule sch = scheduleByRadarSet(target_scans, parallel, kChunk);
  const std::size_t num_units = sch.start.size() - 1, num_chunks = sch.chunk_unit.size();
  std::vector<LocalInformation> chunks(num_chunks);  // pre-sized, written by index
  parallel.forRange(num_chunks, 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t c = begin; c < end; ++c)
      chunks[c] = evaluateChunk(sites, model, target_scans, sch.idx.data() + sch.chunk_begin[c],
                                sch.chunk_begin[c + 1] - sch.chunk_begin[c], b_lin, point);
  });
  // Each unit sums its chunks in order. first_chunk[u]: the unit's first chunk.
  std::vector<std::uint32_t> first_chunk(num_units + 1, static_cast<std::uint32_t>(num_chunks));
  for (std::size_t c = num_chunks; c-- > 0;)
    first_chunk[sch.chunk_unit[c]] = static_cast<std::uint32_t>(c);
  std::vector<LocalInformation> out(num_units);
  parallel.forRange(num_units, 16, [&](std::size_t begin, std::size_t end) {
    for (std::size_t u = begin; u < end; ++u) {
      out[u] = std::move(chunks[first_chunk[u]]);
      for (std::size_t c = first_chunk[u] + 1; c < first_chunk[u + 1]; ++c) {
        out[u].Y += chunks[c].Y;
        out[u].y += chunks[c].y;
        out[u].measurements += chunks[c].measurements;
        out[u].cost += chunks[c].cost;
        out[u].residual_dof += chunks[c].residual_dof;
      }
    }
  });
  return out;
}

}  // namespace radreg::graph
