// Barometric heights: the aircraft's pressure altitude (its Mode C / Mode S flight level) and
// the geometric height it is at, in the ICAO standard atmosphere with a sea-level pressure and
// a temperature deviation (docs/model.md sec. 22).
#pragma once

#include <Eigen/Core>

namespace radreg {

/// The ICAO standard atmosphere's constants (ICAO Doc 7488): sea-level pressure (hPa) and
/// temperature (K), the troposphere's lapse rate (K/m), the tropopause's pressure altitude (m)
/// and temperature (K), and R L / g0 (the exponent of the pressure-height relation).
inline constexpr double kIsaPressureHpa = 1013.25;
inline constexpr double kIsaTemperatureK = 288.15;
inline constexpr double kIsaLapseRateKpm = 0.0065;
inline constexpr double kIsaTropopauseM = 11000.0;
inline constexpr double kIsaTropopauseTemperatureK = 216.65;
inline constexpr double kIsaExponent = 287.05287 * 0.0065 / 9.80665;
/// One flight level: 100 ft of pressure altitude (m).
inline constexpr double kFlightLevelM = 30.48;

/// The pressure altitudes the model holds for (m): from below sea level to FL 660, the top of
/// ICAO's table of the lower stratosphere (20 km).
inline constexpr double kMinPressureAltitudeM = -1000.0, kMaxPressureAltitudeM = 20000.0;

/// The extremes of the earth's weather that an Atmosphere may hold (Atmosphere::validate): QNH
/// in hPa, and the temperature deviation in K either way.
inline constexpr double kMinQnhHpa = 850.0, kMaxQnhHpa = 1100.0;
inline constexpr double kMaxTemperatureOffsetK = 60.0;

/// Named components of an atmosphere's deviation from the ISA.
inline constexpr int kQnh = 0;                   ///< Sea-level pressure, hPa.
inline constexpr int kTemperatureDeviation = 1;  ///< K, at every pressure level.
inline constexpr int kAtmosphereDim = 2;
using AtmosphereVec = Eigen::Matrix<double, kAtmosphereDim, 1>;
using AtmosphereRow = Eigen::Matrix<double, 1, kAtmosphereDim>;

/// The atmosphere over a network: its sea-level pressure (QNH) and a temperature deviation from
/// the ISA, the same at every pressure level (eq. 41). Default: the ISA.
struct Atmosphere {
  double qnh_hpa = kIsaPressureHpa;
  double temperature_offset_k = 0.0;

  /// This atmosphere moved by `d` (kQnh hPa, kTemperatureDeviation K).
  Atmosphere shifted(const AtmosphereVec& d) const {
    return {qnh_hpa + d[kQnh], temperature_offset_k + d[kTemperatureDeviation]};
  }
  /// Throws InputError naming `field` unless QNH is in [850, 1100] hPa and the temperature
  /// deviation in [-60, 60] K: the extremes of the earth's weather.
  void validate(const char* field) const;
};

/// The height above mean sea level (m) of the pressure altitude `pressure_altitude_m` in
/// `atm` (eq. 41), with d(height)/d(pressure altitude) and d(height)/d(qnh, temperature).
double heightOfPressureAltitude(const Atmosphere& atm, double pressure_altitude_m,
                                double* J_height_pa = nullptr,
                                AtmosphereRow* J_height_atm = nullptr);
/// The inverse: the pressure altitude at `height_m` above mean sea level in `atm`.
double pressureAltitudeOfHeight(const Atmosphere& atm, double height_m);

}  // namespace radreg
