// Systematic-error models of a radar (docs/model.md, eq. 4).
#pragma once

#include <string>
#include <string_view>

#include "radreg/engine/network.hpp"
#include "radreg/engine/types.hpp"

namespace radreg {

/// How a radar's constant bias terms enter its polar reports. The estimators only use this
/// interface, so a model with other terms plugs in without changing them.
class BiasModel {
 public:
  virtual ~BiasModel() = default;
  virtual std::string_view name() const = 0;

  /// The report a biased radar produces from the true polar point, before noise (eq. 4).
  /// `J_measured_bias` receives d(measured)/d(b), `J_measured_true` d(measured)/d(polar_true).
  virtual Vec3 distort(const Vec3& polar_true, const BiasVec& b, Mat3B* J_measured_bias = nullptr,
                       Mat3* J_measured_true = nullptr) const = 0;

  /// The report with the bias `b` removed; `J_corrected_bias` receives d(corrected)/d(b).
  /// The noise of the corrected report is taken as the noise of the measured one.
  virtual Vec3 correct(const Vec3& polar_measured, const BiasVec& b,
                       Mat3B* J_corrected_bias = nullptr) const = 0;

  /// How many leading columns of J_measured_bias and J_corrected_bias can be non-zero:
  /// kNarrowBiasWidth when the time offset's column is always zero (then the information
  /// kernels compute the narrow blocks), else kBiasDim.
  virtual int jacobianWidth() const { return kBiasDim; }
};

/// Constant offsets in range (m), azimuth (rad) and elevation (rad or height m), and a range
/// gain g: y = polar + b + w with y_range = (1 + g) range + b_range + w_range (eq. 4, 4b). The
/// time offset has a zero column here: it moves the target (measuredPosition, eq. 4c).
class AdditivePolarBias final : public BiasModel {
 public:
  std::string_view name() const override { return "additive-polar"; }
  Vec3 distort(const Vec3& polar_true, const BiasVec& b, Mat3B* J_measured_bias = nullptr,
               Mat3* J_measured_true = nullptr) const override;
  Vec3 correct(const Vec3& polar_measured, const BiasVec& b,
               Mat3B* J_corrected_bias = nullptr) const override;
  int jacobianWidth() const override { return kNarrowBiasWidth; }
};

/// Eq. 4c: where a target that is at `position`, moving at `velocity`, at a report's stamp was
/// when a radar with time offset `time_offset_s` measured it. d/d(tau) = -velocity,
/// d/d(velocity) = -tau I.
inline Vec3 measuredPosition(const Vec3& position, const Vec3& velocity, double time_offset_s) {
  return position - time_offset_s * velocity;
}

/// How component k (of a report, a sigma or a bias) of a radar that measures `m` is written in
/// files and reports: its key ("range_m", "azimuth_deg", "elevation_deg", "height_m" or, for a
/// bias, "range_gain"), its unit ("m", "deg" or "" for the gain), and the factors between the
/// engine's units (m, rad) and it.
struct ComponentUnits {
  std::string key;
  const char* unit = "m";    ///< "" for a dimensionless component
  double from_engine = 1.0;  ///< file value = engine value * from_engine
  double to_engine = 1.0;    ///< engine value = file value * to_engine
};
ComponentUnits componentUnits(Measures m, int k);

/// Human-readable name of bias component k of the additive model ("range", ...).
std::string_view biasComponentName(int k);
/// ... of a radar that measures `m`: "height" for the third of one that measures height.
std::string_view biasComponentName(Measures m, int k);
/// ... of `site`'s.
inline std::string_view biasComponentName(const RadarSite& site, int k) {
  return biasComponentName(site.measures, k);
}

}  // namespace radreg
