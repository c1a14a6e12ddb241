// Eq. 41 (docs/model.md sec. 22): the temperature at pressure altitude x is the ISA's T(x)
// plus dT, so the hydrostatic thickness between two pressure levels is the ISA's times
// (T(x) + dT) / T(x). From the sea-level pressure's own pressure altitude x_q up to x_p:
//   h = (x_p - x_q) + dT (F(x_p) - F(x_q)),   F(x) = integral of 1 / T(x).
#include "radreg/engine/atmosphere.hpp"

#include <cmath>
#include <sstream>

#include "radreg/engine/error.hpp"

namespace radreg {
namespace {

double isaTemperature(double x) {
  return x < kIsaTropopauseM ? kIsaTemperatureK - kIsaLapseRateKpm * x : kIsaTropopauseTemperatureK;
}

// F(x) = integral from 0 to x of dx' / T(x'), m/K.
double inverseTemperatureIntegral(double x) {
  auto trop = [](double y) {
    return -std::log(1.0 - kIsaLapseRateKpm * y / kIsaTemperatureK) / kIsaLapseRateKpm;
  };
  if (x < kIsaTropopauseM) return trop(x);
  return trop(kIsaTropopauseM) + (x - kIsaTropopauseM) / kIsaTropopauseTemperatureK;
}

// The pressure altitude of the pressure `p_hpa` (troposphere: QNH is a surface pressure), and
// its derivative.
double pressureAltitudeOfPressure(double p_hpa, double* d_dp) {
  const double r = std::pow(p_hpa / kIsaPressureHpa, kIsaExponent);
  if (d_dp) *d_dp = -kIsaTemperatureK / kIsaLapseRateKpm * kIsaExponent * r / p_hpa;
  return kIsaTemperatureK / kIsaLapseRateKpm * (1.0 - r);
}

}  // namespace

void Atmosphere::validate(const char* field) const {
  auto fail = [&](const char* key, double v, const char* range) {
    std::ostringstream os;
    os << "must be in " << range << ", got " << v;
    throw InputError(std::string(field) + "." + key, os.str());
  };
  if (!(qnh_hpa >= kMinQnhHpa && qnh_hpa <= kMaxQnhHpa))
    fail("qnh_hpa", qnh_hpa, "[850, 1100] hPa");
  if (!(std::abs(temperature_offset_k) <= kMaxTemperatureOffsetK))
    fail("temperature_offset_k", temperature_offset_k, "[-60, 60] K");
}

double heightOfPressureAltitude(const Atmosphere& atm, double pressure_altitude_m,
                                double* J_height_pa, AtmosphereRow* J_height_atm) {
  const double dT = atm.temperature_offset_k;
  double dxq_dqnh = 0.0;
  const double xq = pressureAltitudeOfPressure(atm.qnh_hpa, &dxq_dqnh);
  const double xp = pressure_altitude_m;
  const double dF = inverseTemperatureIntegral(xp) - inverseTemperatureIntegral(xq);
  if (J_height_pa) *J_height_pa = 1.0 + dT / isaTemperature(xp);
  if (J_height_atm) {
    (*J_height_atm)[kQnh] = -(1.0 + dT / isaTemperature(xq)) * dxq_dqnh;
    (*J_height_atm)[kTemperatureDeviation] = dF;
  }
  return (xp - xq) + dT * dF;
}

double pressureAltitudeOfHeight(const Atmosphere& atm, double height_m) {
  // Newton from the ISA's answer: h is smooth and increasing in x (dh/dx = 1 + dT / T(x) > 0
  // for any temperature above 0 K), and within 1 % of linear, so a few steps reach round-off.
  double x = height_m;
  for (int it = 0; it < 8; ++it) {
    double d = 1.0;
    const double h = heightOfPressureAltitude(atm, x, &d);
    const double step = (h - height_m) / d;
    x -= step;
    if (std::abs(step) < 1e-9 * (1.0 + std::abs(x))) break;
  }
  return x;
}

}  // namespace radreg
