// Cramer-Rao lower bounds on the biases: static (target position free at every scan) and
// dynamic (each target on a constant-velocity line) (docs/model.md, eqs. 10-11).
#pragma once

#include <vector>

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/information.hpp"
#include "radreg/engine/motion.hpp"
#include "radreg/engine/network.hpp"

namespace radreg {

/// Radar index of a sample that is a cooperative target's own position report.
inline constexpr RadarIndex kReferenceSample = -1;

/// One true observation: radar `radar` sees the target that is at ENU `position` at `time_s`,
/// with probability `weight` (the expected information is weighted by it). A sample with radar
/// kReferenceSample is the target's own position report with per-axis noise `sigma_m`.
/// `velocity` is the target's then, and `time_offset_s` the radar's: it measured the target
/// at position - time_offset_s velocity (eq. 4c), and the bound is evaluated there. A zero
/// velocity leaves the time offset unseen.
struct TruthSample {
  RadarIndex radar = 0;
  double time_s = 0.0;
  Vec3 position = Vec3::Zero();
  double weight = 1.0;
  double sigma_m = 0.0;
  Vec3 velocity = Vec3::Zero();
  double time_offset_s = 0.0;
};

/// Every true observation of one target. Samples sharing a time form one target-scan.
struct TruthTrack {
  std::vector<TruthSample> samples;
  /// How the target really manoeuvres, as white horizontal acceleration: zero for a straight
  /// line at constant speed.
  ProcessNoiseProfile process_noise;
};

/// Fisher information on all radars' biases when each target-scan's position is a free
/// parameter: per target-scan, the Schur complement of the position block (eq. 10). For two
/// radars this equals the pseudo-measurement information, which PairwiseEstimator can reach.
/// A time offset is not seen here: the static estimators carry no velocity (eq. 4c).
BiasInformation staticCrlbInformation(const std::vector<RadarSite>& sites,
                                      const std::vector<TruthTrack>& tracks,
                                      const BiasModel& model);

/// Fisher information on the biases when each target flies a straight line at constant
/// velocity with unknown initial position and velocity: per target, the Schur complement of
/// its 6 motion parameters (eq. 11). A time offset is seen through the motion (eq. 4c). A track
/// with process noise gives the posterior (Bayesian) bound instead: the information filter of eqs.
/// 17-20 run at the true positions, which is the posterior CRLB recursion for linear-Gaussian
/// motion, evaluated on the nominal path.
BiasInformation dynamicCrlbInformation(const std::vector<RadarSite>& sites,
                                       const std::vector<TruthTrack>& tracks,
                                       const BiasModel& model);

}  // namespace radreg
