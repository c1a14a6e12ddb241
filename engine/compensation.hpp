// Removing estimated biases from reports.
#pragma once

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/network.hpp"
#include "radreg/engine/solver.hpp"

namespace radreg {

/// The report with the applied components of `estimate` removed (components the decision
/// rule did not apply are left as measured).
Vec3 compensateReport(const BiasModel& model, const BiasEstimate& estimate, const Report& report);

/// Every report of `scan` compensated; reports of radars outside the estimate are copied.
Scan compensateScan(const BiasModel& model, const BiasEstimate& estimate, const Scan& scan);

}  // namespace radreg
