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

/// Number of bias terms per radar: range, azimuth, elevation (kRange, kAzimuth, kElevation).
/// Not a free parameter: the association front end, the consistency checks and the 3x3 block
/// information assume these three; a model with more terms (range gain, time offset) needs
/// them reworked, not just this number changed.
inline constexpr int kBiasDim = 3;
using BiasVec = Eigen::Matrix<double, kBiasDim, 1>;
using Mat3B = Eigen::Matrix<double, 3, kBiasDim>;

/// Index of a radar in the network (position in the radar list).
using RadarIndex = std::int32_t;

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;
inline constexpr double kRadToDeg = 180.0 / kPi;

}  // namespace radreg
