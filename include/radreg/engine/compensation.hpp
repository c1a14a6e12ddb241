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

}  // namespace radreg
