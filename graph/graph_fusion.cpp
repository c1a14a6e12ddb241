#include "radreg/graph/graph_fusion.hpp"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/parallel_sort.h>

#include <Eigen/LU>
#include <algorithm>

#include "radreg/engine/information.hpp"

namespace radreg::graph {

void TbbParallel::forRange(std::size_t n, std::size_t grain, const RangeBody& body) const {
  if (n == 0) return;
  if (threads_ == 1 || n <= grain) {
    body(0, n);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, std::max<std::size_t>(grain, 1)),
                    [&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); });
}

void TbbParallel::sort(SortKeys& keys) const {
  if (threads_ == 1)
    std::sort(keys.begin(), keys.end());
  else
    tbb::parallel_sort(keys.begin(), keys.end());
}

std::vector<LocalInformation> GraphFusion::evaluate(const std::vector<RadarSite>& sites,
                                                    const BiasModel& model,
                                                    const TargetScans& target_scans,
                                                    const VecX& b_lin, JacobianPoint point) const {
  // The schedule: target-scans grouped by radar set, units in radar-set order, target-scans
  // within a unit in target-scan order (a sort on a total order: deterministic).
  auto less = [&](std::uint32_t i, std::uint32_t j) {
    const auto a = target_scans.radarsOf(i), b = target_scans.radarsOf(j);
    if (std::lexicographical_compare(a.begin(), a.end(), b.begin(), b.end())) return true;
    if (std::lexicographical_compare(b.begin(), b.end(), a.begin(), a.end())) return false;
    return i < j;
  };
  auto same = [&](std::uint32_t i, std::uint32_t j) {
    const auto a = target_scans.radarsOf(i), b = target_scans.radarsOf(j);
    return std::equal(a.begin(), a.end(), b.begin(), b.end());
  };
  std::vector<std::uint32_t> idx(target_scans.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<std::uint32_t>(i);
  if (threads_ == 1)
    std::sort(idx.begin(), idx.end(), less);
  else
    tbb::parallel_sort(idx.begin(), idx.end(), less);
  // Unit u holds idx[start[u] .. start[u + 1]).
  std::vector<std::uint32_t> start;
  for (std::size_t i = 0; i < idx.size(); ++i)
    if (i == 0 || !same(idx[i - 1], idx[i])) start.push_back(static_cast<std::uint32_t>(i));
  start.push_back(static_cast<std::uint32_t>(idx.size()));
  const std::size_t num_units = start.size() - 1;
  std::vector<LocalInformation> out(num_units);  // pre-sized, written by index

  auto unit = [&](std::size_t u) {
    LocalInformation& li = out[u];
    const auto radars = target_scans.radarsOf(idx[start[u]]);
    li.radars.assign(radars.begin(), radars.end());
    const auto n = static_cast<Eigen::Index>(kBiasDim * li.radars.size());
    li.Y = MatX::Zero(n, n);
    li.y = VecX::Zero(n);
    if (li.radars.size() == 2) {
      Mat6 Y = Mat6::Zero();
      Vec6 y = Vec6::Zero();
      const Vec6 bl = pairBiases(b_lin, li.radars[0], li.radars[1]);
      for (std::uint32_t m = start[u]; m < start[u + 1]; ++m) {
        const std::size_t t = idx[m];
        const auto reports = target_scans.reportsOf(t);
        if (target_scans.references[t]) {  // a cooperative target adds absolute information
          LocalInformation tmp;
          tmp.radars = li.radars;
          tmp.Y = MatX::Zero(n, n);
          tmp.y = VecX::Zero(n);
          addTargetScanInformation(sites, model, reports, target_scans.references[t], b_lin,
                                   point, tmp);
          Y += tmp.Y;
          y += tmp.y;
          ++li.measurements;
          continue;
        }
        const PairLinearization lin =
            linearizePair(sites[li.radars[0]], sites[li.radars[1]], model, reports[0]->polar,
                          reports[1]->polar, bl, point);
        addPseudoMeasurement(lin, bl, Y, y);
        ++li.measurements;
      }
      li.Y = Y;
      li.y = y;
    } else {
      for (std::uint32_t m = start[u]; m < start[u + 1]; ++m)
        addTargetScanInformation(sites, model, target_scans.reportsOf(idx[m]),
                                 target_scans.references[idx[m]], b_lin, point, li);
    }
  };
  parallel_.forRange(num_units, 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t u = begin; u < end; ++u) unit(u);
  });
  return out;
}

}  // namespace radreg::graph
