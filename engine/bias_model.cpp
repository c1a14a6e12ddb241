#include "radreg/engine/bias_model.hpp"

#include "radreg/engine/geometry.hpp"

namespace radreg {

Vec3 AdditivePolarBias::distort(const Vec3& polar_true, const BiasVec& b, Mat3B* J_measured_bias,
                                Mat3* J_measured_true) const {
  // Eq. 4b: the gain scales the true range; its column of the Jacobian is that range. The time
  // offset's column is zero: it moves the target, not the report (eq. 4c, timeShift).
  if (J_measured_bias) {
    J_measured_bias->setZero();
    J_measured_bias->leftCols<kPolarDim>().setIdentity();
    (*J_measured_bias)(kRange, kRangeGain) = polar_true[kRange];
  }
  if (J_measured_true) {
    J_measured_true->setIdentity();
    (*J_measured_true)(kRange, kRange) = 1.0 + b[kRangeGain];
  }
  Vec3 y = polar_true + b.head<kPolarDim>();
  y[kRange] += b[kRangeGain] * polar_true[kRange];
  y[kAzimuth] = wrapAngle(y[kAzimuth]);
  return y;
}

Vec3 AdditivePolarBias::correct(const Vec3& polar_measured, const BiasVec& b,
                                Mat3B* J_corrected_bias) const {
  // Eq. 4b inverted: range = (y_range - b_range) / (1 + g).
  const double scale = 1.0 / (1.0 + b[kRangeGain]);
  Vec3 c = polar_measured - b.head<kPolarDim>();
  c[kRange] *= scale;
  c[kAzimuth] = wrapAngle(c[kAzimuth]);
  if (J_corrected_bias) {
    J_corrected_bias->setZero();
    J_corrected_bias->leftCols<kPolarDim>() = -Mat3::Identity();
    (*J_corrected_bias)(kRange, kRange) = -scale;
    (*J_corrected_bias)(kRange, kRangeGain) = -c[kRange] * scale;
  }
  return c;
}

ComponentUnits componentUnits(Measures m, int k) {
  if (m == Measures::kAtmosphere) {
    if (k == kQnhSlot) return {"qnh_hpa", "hPa", 1.0, 1.0};
    if (k == kTemperatureSlot) return {"temperature_offset_k", "K", 1.0, 1.0};
    return {"unused_" + std::to_string(k), "", 1.0, 1.0};
  }
  if (k == kRange) return {"range_m", "m", 1.0, 1.0};
  if (k == kRangeGain) return {"range_gain", "", 1.0, 1.0};
  if (k == kTimeOffset) return {"time_offset_s", "s", 1.0, 1.0};
  if (k == kElevation && m == Measures::kRangeAzimuthHeight) return {"height_m", "m", 1.0, 1.0};
  return {k == kAzimuth ? "azimuth_deg" : "elevation_deg", "deg", kRadToDeg, kDegToRad};
}

std::string_view biasComponentName(int k) {
  switch (k) {
    case kRange:
      return "range";
    case kAzimuth:
      return "azimuth";
    case kElevation:
      return "elevation";
    case kRangeGain:
      return "range_gain";
    case kTimeOffset:
      return "time_offset";
    default:
      return "unknown";
  }
}

std::string_view biasComponentName(Measures m, int k) {
  if (m == Measures::kAtmosphere)
    return k == kQnhSlot ? "qnh" : k == kTemperatureSlot ? "temperature_offset" : "unused";
  if (k == kElevation && m == Measures::kRangeAzimuthHeight) return "height";
  return biasComponentName(k);
}

}  // namespace radreg
