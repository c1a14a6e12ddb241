#include "radreg/graph/graph_fusion.hpp"

#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/parallel_sort.h>

#include <Eigen/LU>
#include <algorithm>

#include "radreg/engine/information.hpp"

namespace radreg::graph {

std::vector<LocalInformation> GraphFusion::evaluate(const std::vector<RadarSite>& sites,
                                                    const BiasModel& model,
                                                    const std::vector<TargetScan>& target_scans,
                                                    const VecX& b_lin, JacobianPoint point) const {
  // The schedule: target-scans grouped by radar set, units in radar-set order, target-scans
  // within a unit in target order (a parallel sort on a total order: deterministic).
  auto less = [&](std::size_t i, std::size_t j) {
    const auto& a = target_scans[i].reports;
    const auto& b = target_scans[j].reports;
    const std::size_t n = std::min(a.size(), b.size());
    for (std::size_t k = 0; k < n; ++k)
      if (a[k]->radar != b[k]->radar) return a[k]->radar < b[k]->radar;
    return a.size() != b.size() ? a.size() < b.size() : i < j;
  };
  auto same = [&](std::size_t i, std::size_t j) {
    const auto& a = target_scans[i].reports;
    const auto& b = target_scans[j].reports;
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
      if (a[k]->radar != b[k]->radar) return false;
    return true;
  };
  std::vector<std::size_t> idx(target_scans.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  if (threads_ == 1)
    std::sort(idx.begin(), idx.end(), less);
  else
    tbb::parallel_sort(idx.begin(), idx.end(), less);
  std::vector<std::vector<RadarIndex>> key_store;
  std::vector<std::vector<const TargetScan*>> member_store;
  for (std::size_t i = 0; i < idx.size(); ++i) {
    if (i == 0 || !same(idx[i - 1], idx[i])) {
      std::vector<RadarIndex> radars;
      radars.reserve(target_scans[idx[i]].reports.size());
      for (const Report* r : target_scans[idx[i]].reports) radars.push_back(r->radar);
      key_store.push_back(std::move(radars));
      member_store.emplace_back();
    }
    member_store.back().push_back(&target_scans[idx[i]]);
  }
  std::vector<const std::vector<RadarIndex>*> keys;
  std::vector<const std::vector<const TargetScan*>*> members;
  for (std::size_t u = 0; u < key_store.size(); ++u) {
    keys.push_back(&key_store[u]);
    members.push_back(&member_store[u]);
  }
  std::vector<LocalInformation> out(keys.size());  // pre-sized, written by index

  auto unit = [&](std::size_t u) {
    LocalInformation& li = out[u];
    li.radars = *keys[u];
    const auto n = static_cast<Eigen::Index>(kBiasDim * li.radars.size());
    li.Y = MatX::Zero(n, n);
    li.y = VecX::Zero(n);
    if (li.radars.size() == 2) {
      Mat6 Y = Mat6::Zero();
      Vec6 y = Vec6::Zero();
      const Vec6 bl = pairBiases(b_lin, li.radars[0], li.radars[1]);
      for (const TargetScan* ts : *members[u]) {
        if (ts->reference) {  // a cooperative target adds absolute information
          LocalInformation tmp;
          tmp.radars = li.radars;
          tmp.Y = MatX::Zero(n, n);
          tmp.y = VecX::Zero(n);
          addTargetScanInformation(sites, model, ts->reports, ts->reference, b_lin, point, tmp);
          Y += tmp.Y;
          y += tmp.y;
          ++li.measurements;
          continue;
        }
        const PairLinearization lin =
            linearizePair(sites[li.radars[0]], sites[li.radars[1]], model, ts->reports[0]->polar,
                          ts->reports[1]->polar, bl, point);
        addPseudoMeasurement(lin, bl, Y, y);
        ++li.measurements;
      }
      li.Y = Y;
      li.y = y;
    } else {
      for (const TargetScan* ts : *members[u])
        addTargetScanInformation(sites, model, ts->reports, ts->reference, b_lin, point, li);
    }
  };
  if (threads_ == 1 || keys.size() < 2) {
    for (std::size_t u = 0; u < keys.size(); ++u) unit(u);
  } else {
    tbb::parallel_for(std::size_t{0}, keys.size(), unit);
  }
  return out;
}

std::vector<TargetScan> GraphFusion::group(const Scan& scan, std::size_t num_radars,
                                           IntakeCounts& intake, GroupingBuffer& order) const {
  if (threads_ == 1) return groupTargetScans(scan, num_radars, intake, order);
  return groupTargetScans(scan, num_radars, intake, order,
                          [](GroupingBuffer& o) { tbb::parallel_sort(o.begin(), o.end()); });
}

void GraphFusion::merge(const std::vector<LocalInformation>& units, double sign,
                        BiasInformation& info) const {
  if (threads_ == 1) {
    ScanFusion::merge(units, sign, info);
    return;
  }
  // rows[r]: (unit, position of r in it), in unit order.
  std::vector<std::vector<std::pair<std::int32_t, std::int32_t>>> rows(
      static_cast<std::size_t>(info.numRadars()));
  for (std::size_t u = 0; u < units.size(); ++u)
    for (std::size_t i = 0; i < units[u].radars.size(); ++i)
      rows[static_cast<std::size_t>(units[u].radars[i])].emplace_back(static_cast<std::int32_t>(u),
                                                                      static_cast<std::int32_t>(i));
  tbb::parallel_for(std::size_t{0}, rows.size(), [&](std::size_t r) {
    const int oi = biasOffset(static_cast<RadarIndex>(r));
    for (const auto& [u, i] : rows[r]) {
      const LocalInformation& li = units[static_cast<std::size_t>(u)];
      info.y.segment<kBiasDim>(oi) += sign * li.y.segment<kBiasDim>(kBiasDim * i);
      for (std::size_t j = 0; j < li.radars.size(); ++j)
        info.Y.block<kBiasDim, kBiasDim>(oi, biasOffset(li.radars[j])) +=
            sign * li.Y.block<kBiasDim, kBiasDim>(kBiasDim * i, kBiasDim * static_cast<int>(j));
    }
  });
  for (const LocalInformation& li : units)
    info.measurements += sign > 0 ? li.measurements : -li.measurements;
}

}  // namespace radreg::graph
