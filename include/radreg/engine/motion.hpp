// Target motion for the dynamics-aware estimators: constant velocity with white horizontal
// acceleration, and the information-form prediction of a joint [position; velocity; biases]
// information (docs/model.md, sec. 12, eqs. 16-18).
#pragma once

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "radreg/engine/types.hpp"

namespace radreg {

/// Components of a target's constant-velocity state: position then velocity, ENU.
inline constexpr int kStateDim = 6;
inline constexpr int kPos = 0;
inline constexpr int kVel = 3;

/// A stretch of time with a larger process noise (a known manoeuvre).
struct NoiseWindow {
  double from_s = 0.0;
  double to_s = 0.0;
  double sigma_mps2 = 0.0;
};

/// Horizontal white acceleration std of one target, m/s^2 per axis (East, North), constant over
/// each interval between two reports (discrete white-noise acceleration, eq. 16). Vertical
/// motion stays constant-velocity.
struct ProcessNoiseProfile {
  double base_mps2 = 0.0;
  std::vector<NoiseWindow> windows;
  /// The std over (t0, t1]: the largest of `base_mps2` and of the windows overlapping it.
  double over(double t0_s, double t1_s) const;
  bool isZero() const;
};

/// The process noise the dynamics-aware estimators assume for each target (by report label).
struct ProcessNoiseOptions {
  /// Horizontal white acceleration std, m/s^2, of every target without an entry in
  /// `per_target`. Default 0: straight lines at constant speed.
  double default_mps2 = 0.0;
  /// Per-target profiles, e.g. with known manoeuvre windows. Default empty.
  std::unordered_map<std::uint64_t, ProcessNoiseProfile> per_target;
  /// Target `label`'s profile.
  ProcessNoiseProfile of(std::uint64_t label) const;
  /// Throws InputError naming the bad field ("process_noise", ...).
  void validate() const;
};

/// Predicts, in place, an information matrix over [p; v; rest] (the leading 6 components are
/// the state, any further ones static parameters, such as biases or the augmented residual
/// column of eq. 19) forward by `dt_s` under constant velocity with horizontal white
/// acceleration of std `sigma_mps2` (eqs. 17-18). `A` may be singular (zero information on the
/// state at the start is exact): the form used never inverts it.
void predictInformation(MatX& A, double dt_s, double sigma_mps2);
/// As above for the 6 state components at `offset` of a larger joint information (the
/// augmented-state filter): only their rows and columns change.
void predictInformation(MatX& A, int offset, double dt_s, double sigma_mps2);

/// A known move of the state, x' = x + shift (a known acceleration's effect over the
/// interval, eq. 16b), in an augmented information over [.., x at `offset`, .., residual at
/// `res`]: A <- S' A S with S the identity but for S(state, res) = shift. O(n), exact.
void shiftInformation(MatX& A, int offset, int res, const Vec6& shift);

/// The acceleration of level flight over a sphere centred at `centre` (the common frame's
/// earth, docs/model.md sec. 15): towards the centre, |v_horizontal|^2 / distance.
Vec3 levelFlightAcceleration(const Vec6& state, const Vec3& centre);
/// The state change over `dt_s` of a constant acceleration `a`: [a dt^2 / 2; a dt].
Vec6 accelerationShift(const Vec3& a, double dt_s);

/// The covariance-form counterpart, for the augmented-state Kalman filter and the tests:
/// P <- F P F' + G sigma^2 G' on the 6 state components at `offset` of a larger covariance.
void predictCovariance(MatX& P, int offset, double dt_s, double sigma_mps2);

/// The noise input of eq. 16: d(state)/d(horizontal acceleration), 6x2.
Eigen::Matrix<double, kStateDim, 2> processNoiseInput(double dt_s);

}  // namespace radreg
