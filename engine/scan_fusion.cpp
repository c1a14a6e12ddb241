#include "radreg/engine/scan_fusion.hpp"

#include <map>
#include <vector>

namespace radreg {

namespace {

LocalInformation& unitFor(std::map<std::vector<RadarIndex>, LocalInformation>& units,
                          std::vector<RadarIndex> radars) {
  auto it = units.find(radars);
  if (it == units.end()) {
    LocalInformation li;
    const auto n = static_cast<Eigen::Index>(kBiasDim * radars.size());
    li.Y = MatX::Zero(n, n);
    li.y = VecX::Zero(n);
    li.radars = radars;
    it = units.emplace(std::move(radars), std::move(li)).first;
  }
  return it->second;
}

std::vector<LocalInformation> values(std::map<std::vector<RadarIndex>, LocalInformation>& units) {
  std::vector<LocalInformation> out;
  out.reserve(units.size());
  for (auto& [key, li] : units) out.push_back(std::move(li));
  return out;
}

}  // namespace

std::vector<LocalInformation> ExactFusion::evaluate(const std::vector<RadarSite>& sites,
                                                    const BiasModel& model,
                                                    const TargetScans& target_scans,
                                                    const VecX& b_lin, JacobianPoint point) const {
  std::map<std::vector<RadarIndex>, LocalInformation> units;
  std::vector<RadarIndex> unit;
  for (std::size_t t = 0; t < target_scans.size(); ++t) {
    appendAtmosphere(sites, target_scans.radarsOf(t), unit);
    addTargetScanInformation(sites, model, target_scans.reportsOf(t), target_scans.references[t],
                             b_lin, point, unitFor(units, unit));
  }
  return values(units);
}

std::vector<LocalInformation> NaivePairsFusion::evaluate(const std::vector<RadarSite>& sites,
                                                         const BiasModel& model,
                                                         const TargetScans& target_scans,
                                                         const VecX& b_lin,
                                                         JacobianPoint point) const {
  std::map<std::vector<RadarIndex>, LocalInformation> units;
  for (std::size_t t = 0; t < target_scans.size(); ++t) {
    const auto reports = target_scans.reportsOf(t);
    for (std::size_t i = 0; i < reports.size(); ++i) {
      for (std::size_t j = i + 1; j < reports.size(); ++j) {
        const Report& a = *reports[i];
        const Report& b = *reports[j];
        const PairVec bl = pairBiases(b_lin, a.radar, b.radar);
        const PairLinearization lin =
            linearizePair(sites[a.radar], sites[b.radar], model, a.polar, b.polar, bl, point, true,
                          a.extra_sigma_m * a.extra_sigma_m, b.extra_sigma_m * b.extra_sigma_m);
        LocalInformation& u = unitFor(units, {a.radar, b.radar});
        addPseudoMeasurement(lin, bl, u.Y, u.y, &u.cost);
        u.residual_dof += 3;
        ++u.measurements;
      }
    }
  }
  return values(units);
}

}  // namespace radreg
