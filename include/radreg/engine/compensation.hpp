// Removing estimated biases from reports.
#pragma once

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/network.hpp"
#include "radreg/engine/solver.hpp"

namespace radreg {

/// The report with the applied components of `estimate` removed (components the decision
/// rule did not apply are left as measured). A time offset is not in the polar report: the
/// compensated report is the target at compensatedTime (eq. 4c).
Vec3 compensateReport(const BiasModel& model, const BiasEstimate& estimate, const Report& report);

/// When radar `radar` measured what it stamped `stamp_s`: the stamp less its applied time offset.
double compensatedTime(const BiasEstimate& estimate, RadarIndex radar, double stamp_s);

/// Every report of `scan` compensated; reports of radars outside the estimate are copied.
Scan compensateScan(const BiasModel& model, const BiasEstimate& estimate, const Scan& scan);

/// `sites` with the 2-D radars' flight levels read in the atmosphere `estimate` gives: its
/// atmosphere block's mean (docs/model.md sec. 22) added to their atmosphere when both of the
/// block's components are observable. A compensated report keeps its flight level (what the
/// aircraft reports); these sites give it the height the registration found. Sites as given
/// when there is no block or it is not observable.
std::vector<RadarSite> sitesInEstimatedAtmosphere(std::vector<RadarSite> sites,
                                                  const BiasEstimate& estimate);

}  // namespace radreg
