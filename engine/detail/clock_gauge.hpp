// The common clock offset of radars that all estimate their clocks: a gauge freedom taken out
// of the dynamic estimator's information (docs/model.md eq. 4d). Not installed.
#pragma once

#include <vector>

#include "radreg/engine/information.hpp"

namespace radreg::detail {

// Eq. 4d: where every radar of a connected group estimates its clock and nothing else tells
// time (no reference clock, no cooperative target's own report), moving all of their clocks by
// one delta and every target's path by delta in time changes no report: that direction u is
// a gauge freedom. Linearising each report at slightly different states leaves round-off and
// second-order terms along u that the solver would take for information, and the estimate then
// wanders along u (tens of seconds) dragging the other components with it. The data's
// information is projected orthogonally to u in the normalised coordinates of eq. 8:
// Y <- Q' Y Q, y <- Q' y with Q = I - u a', a = S^-2 u / (u' S^-2 u), S the sensor scales.
// Returns, per component, whether it lies in such a group (its clock is relative only), and
// in `anchors` the clock of each group's first radar.
std::vector<bool> removeClockGauge(BiasInformation& info, const std::vector<bool>& fixed,
                                   const VecX& scale, std::vector<bool>& anchors);

}  // namespace radreg::detail
