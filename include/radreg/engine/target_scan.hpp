// Exact information on the biases from one target-scan seen by any number of radars: the
// Schur complement of the target position (docs/model.md, eq. 13).
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/information.hpp"
#include "radreg/engine/network.hpp"
#include "radreg/engine/pairwise_estimator.hpp"

namespace radreg {

struct TargetScans;  // target_grouping.hpp

/// A cooperative target's own report of its position (ADS-B-like), with its own noise.
struct ReferencePosition {
  Vec3 position = Vec3::Zero();  ///< ENU, m.
  double sigma_m = 1.0;          ///< Per-axis std, m.
};

/// One target at one time: the reports of k radars and, for a cooperative target, its own
/// position. Linearised at the network biases `b_lin` (radar-major, as BiasInformation), with
/// Jacobians at the fused position of the bias-corrected reports (and the reference). Adds to
/// `out` the information of the Schur complement of the position. Requires either k >= 2, or
/// k >= 1 with a reference; for k = 2 without a reference the result equals the
/// pseudo-measurement's H' (R_1 + R_2)^-1 H (eq. 6).
void addTargetScanInformation(const std::vector<RadarSite>& sites, const BiasModel& model,
                              std::span<const Report* const> reports,
                              const std::optional<ReferencePosition>& reference, const VecX& b_lin,
                              JacobianPoint point, LocalInformation& out);

/// addTargetScanInformation for the target-scans idx[0 .. n) of `target_scans`, in that order,
/// all of the radar set `out.radars` (with its atmosphere block, as appendAtmosphere gives):
/// the same sums, with the kernel chosen once (BiasModel::jacobianWidth).
void addTargetScanInformation(const std::vector<RadarSite>& sites, const BiasModel& model,
                              const TargetScans& target_scans, std::span<const std::uint32_t> idx,
                              const VecX& b_lin, JacobianPoint point, LocalInformation& out);

/// A unit's radar list for a target-scan seen by `radars`: them, and the network's atmosphere
/// block (atmosphereIndex) after them when one of them reports flight levels (docs/model.md
/// sec. 22). addTargetScanInformation takes such a list (`out.radars`) with k + 1 entries.
void appendAtmosphere(const std::vector<RadarSite>& sites, std::span<const RadarIndex> radars,
                      std::vector<RadarIndex>& unit);

/// Adds `sign` times `local` into the network-wide `info` (-1 takes it out again).
void mergeLocal(const LocalInformation& local, BiasInformation& info, double sign = 1.0);

}  // namespace radreg
