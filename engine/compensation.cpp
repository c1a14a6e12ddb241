#include "radreg/engine/compensation.hpp"

#include "radreg/engine/information.hpp"

namespace radreg {

Vec3 compensateReport(const BiasModel& model, const BiasEstimate& estimate, const Report& report) {
  if (report.radar < 0 || biasOffset(report.radar) + kBiasDim > estimate.mean.size())
    return report.polar;
  return model.correct(report.polar, estimate.appliedBias(report.radar));
}

double compensatedTime(const BiasEstimate& estimate, RadarIndex radar, double stamp_s) {
  if (radar < 0 || biasOffset(radar) + kBiasDim > estimate.mean.size()) return stamp_s;
  return stamp_s - estimate.appliedBias(radar)[kTimeOffset];
}

Scan compensateScan(const BiasModel& model, const BiasEstimate& estimate, const Scan& scan) {
  Scan out = scan;
  for (Report& r : out.reports) r.polar = compensateReport(model, estimate, r);
  return out;
}

std::vector<RadarSite> sitesInEstimatedAtmosphere(std::vector<RadarSite> sites,
                                                  const BiasEstimate& estimate) {
  const RadarIndex a = atmosphereIndex(sites);
  if (a < 0 || biasOffset(a) + kBiasDim > estimate.mean.size()) return sites;
  const int o = biasOffset(a);
  if (!estimate.observable[static_cast<std::size_t>(o + kQnhSlot)] ||
      !estimate.observable[static_cast<std::size_t>(o + kTemperatureSlot)])
    return sites;
  const AtmosphereVec d = atmosphereOf(estimate.mean.segment<kBiasDim>(o));
  for (RadarSite& s : sites)
    if (s.flight_level) s.atmosphere = s.atmosphere.shifted(d);
  return sites;
}

}  // namespace radreg
