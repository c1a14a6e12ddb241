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

}  // namespace radreg
