#include "radreg/engine/bias_model.hpp"

#include "radreg/engine/geometry.hpp"

namespace radreg {

Vec3 AdditivePolarBias::distort(const Vec3& polar_true, const BiasVec& b,
                                Mat3B* J_measured_bias) const {
  if (J_measured_bias) J_measured_bias->setIdentity();
  Vec3 y = polar_true + b;
  y[kAzimuth] = wrapAngle(y[kAzimuth]);
  return y;
}

Vec3 AdditivePolarBias::correct(const Vec3& polar_measured, const BiasVec& b,
                                Mat3B* J_corrected_bias) const {
  if (J_corrected_bias) *J_corrected_bias = -Mat3B::Identity();
  Vec3 c = polar_measured - b;
  c[kAzimuth] = wrapAngle(c[kAzimuth]);
  return c;
}

ComponentUnits componentUnits(Measures m, int k) {
  if (k == kRange) return {"range_m", "m", 1.0, 1.0};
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
    default:
      return "unknown";
  }
}

std::string_view biasComponentName(Measures m, int k) {
  if (k == kElevation && m == Measures::kRangeAzimuthHeight) return "height";
  return biasComponentName(k);
}

}  // namespace radreg
