// Fixed-size Eigen aliases and named component indices used across radreg.
#pragma once

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>

namespace radreg {

using Vec3 = Eigen::Matrix<double, 3, 1>;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix<double, 3, 3>;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Mat36 = Eigen::Matrix<double, 3, 6>;
using Mat63 = Eigen::Matrix<double, 6, 3>;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;

/// Components of a polar report (range, azimuth, elevation) and of the additive bias.
inline constexpr int kRange = 0;
inline constexpr int kAzimuth = 1;
inline constexpr int kElevation = 2;
inline constexpr int kPolarDim = 3;
/// The third component of a radar that measures height instead of elevation (m).
inline constexpr int kHeight = 2;

/// Components of a position in the common East-North-Up frame.
inline constexpr int kEast = 0;
inline constexpr int kNorth = 1;
inline constexpr int kUp = 2;

/// The fourth bias term: the range gain g, reported range = (1 + g) true range + range bias
/// (dimensionless; a clock-frequency or propagation error, 2e-4 is 20 m at 100 km).
inline constexpr int kRangeGain = 3;

/// The fifth: the time offset tau (s), a report stamped t was measured at t - tau. It is not a
/// polar distortion but a shift of the target along its motion, so only the estimators that
/// carry the targets' velocity see it (docs/model.md eq. 4c).
inline constexpr int kTimeOffset = 4;

/// Number of bias terms per radar: range, azimuth, elevation (or height), range gain and time
/// offset. Components that a radar does not estimate (the range gain and the time offset by
/// default) are known to be zero and removed from every solve (RadarPrior::estimate,
/// referenceMask).
inline constexpr int kBiasDim = 5;
/// The narrow block: the leading components of a radar's block that a report's Jacobian can
/// involve (BiasModel::jacobianWidth), all but the time offset, which moves the target rather
/// than the report. The kernels that see no velocity compute the information over these only:
/// its time-offset rows are zero (docs/model.md sec. 9, "block widths"). Four, also for a
/// radar without a range gain: a kernel over an even number of rows runs on whole SSE2 packets,
/// so the fourth row costs little, and it adds every entry in the order of the full-width
/// products, so the information is the same to the bit (three rows would take the last one's
/// sums in another order).
inline constexpr int kNarrowBiasWidth = 4;
using BiasVec = Eigen::Matrix<double, kBiasDim, 1>;
using Mat3B = Eigen::Matrix<double, 3, kBiasDim>;
using MatB = Eigen::Matrix<double, kBiasDim, kBiasDim>;
using MatBP = Eigen::Matrix<double, kBiasDim, 2 * kBiasDim>;
/// The bias components of a pair of radars (a pairwise estimator's state).
using PairVec = Eigen::Matrix<double, 2 * kBiasDim, 1>;
using PairMat = Eigen::Matrix<double, 2 * kBiasDim, 2 * kBiasDim>;
using Mat3P = Eigen::Matrix<double, 3, 2 * kBiasDim>;
using MatP3 = Eigen::Matrix<double, 2 * kBiasDim, 3>;

/// Index of a radar in the network (position in the radar list).
using RadarIndex = std::int32_t;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

}  // namespace radreg
