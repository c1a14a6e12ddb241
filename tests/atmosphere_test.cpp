// Barometric heights (docs/model.md sec. 22): eq. 41 against a numerical integration of the
// hydrostatic equation written here, its Jacobians against central differences, and a 2-D
// radar's conversions and target-scan information with the network's atmosphere block.
#include "radreg/engine/atmosphere.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/dynamic_estimator.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/engine/information.hpp"
#include "radreg/engine/network.hpp"
#include "radreg/engine/network_estimator.hpp"
#include "radreg/engine/pairwise_estimator.hpp"
#include "radreg/engine/target_scan.hpp"
#include "test_util.hpp"

namespace radreg {
namespace {

// The ISA's pressure (hPa) at pressure altitude x and the ISA temperature at a pressure, from
// the ICAO tables' formulas (not from atmosphere.cpp).
constexpr double kR = 287.05287, kG = 9.80665, kT0 = 288.15, kP0 = 1013.25, kL = 0.0065;
constexpr double kP11 = 226.32;  // hPa at 11 km (ICAO Doc 7488)
double isaTemperatureAtPressure(double p) {
  const double t = kT0 * std::pow(p / kP0, kR * kL / kG);
  return std::max(t, 216.65);
}
double isaPressureAltitude(double p) {
  if (p > kP11) return kT0 / kL * (1.0 - std::pow(p / kP0, kR * kL / kG));
  return 11000.0 + kR * 216.65 / kG * std::log(kP11 / p);
}

// The height of the pressure level of pressure altitude `x`: dz = -R T / (g p) dp from QNH
// up, with T the ISA's at that pressure plus dT; Simpson's rule in log pressure.
double integratedHeight(double qnh, double dT, double x) {
  // The pressure at x, by bisection on the ISA's pressure altitude.
  double lo = 30.0, hi = 1100.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (isaPressureAltitude(mid) > x ? lo : hi) = mid;
  }
  const double p = 0.5 * (lo + hi);
  const int n = 4000;
  const double a = std::log(qnh), b = std::log(p), h = (b - a) / n;
  auto f = [&](double lp) { return -kR * (isaTemperatureAtPressure(std::exp(lp)) + dT) / kG; };
  double s = f(a) + f(b);
  for (int i = 1; i < n; ++i) s += f(a + i * h) * (i % 2 ? 4.0 : 2.0);
  return s * h / 3.0;
}

TEST(Atmosphere, TheIsaGivesThePressureAltitude) {
  for (double x : {-500.0, 0.0, 3000.0, 10999.0, 11000.0, 15000.0, 19000.0})
    EXPECT_NEAR(heightOfPressureAltitude(Atmosphere{}, x), x, 1e-9) << x;
}

TEST(Atmosphere, Eq41MatchesTheHydrostaticIntegral) {
  for (const Atmosphere atm : {Atmosphere{1030.0, 15.0}, Atmosphere{980.0, -20.0},
                               Atmosphere{1013.25, 10.0}, Atmosphere{1045.0, 0.0}}) {
    for (double x : {0.0, 1500.0, 6000.0, 10668.0, 12500.0, 18000.0}) {
      // The ISA's own 11 km pressure is given to 5 digits; 0.05 m covers it.
      EXPECT_NEAR(heightOfPressureAltitude(atm, x),
                  integratedHeight(atm.qnh_hpa, atm.temperature_offset_k, x), 0.05)
          << atm.qnh_hpa << " hPa, " << atm.temperature_offset_k << " K, " << x << " m";
    }
  }
  // Sizes the model notes quote: about 8.3 m per hPa at sea level, and +15 K lifts FL 350 by
  // 6 %.
  AtmosphereRow J;
  (void)heightOfPressureAltitude(Atmosphere{}, 0.0, nullptr, &J);
  EXPECT_NEAR(J[kQnh], 8.32, 0.01);
  EXPECT_NEAR(heightOfPressureAltitude(Atmosphere{1013.25, 15.0}, 350 * kFlightLevelM) -
                  350 * kFlightLevelM,
              635.0, 5.0);
}

TEST(Atmosphere, JacobiansMatchCentralDifferences) {
  for (double x : {-300.0, 4000.0, 10950.0, 11050.0, 16000.0}) {
    const Atmosphere atm{1021.0, 12.0};
    double J_h_x = 0.0;
    AtmosphereRow J_h_a;
    (void)heightOfPressureAltitude(atm, x, &J_h_x, &J_h_a);
    const double e = 0.01;
    EXPECT_NEAR(
        J_h_x,
        (heightOfPressureAltitude(atm, x + e) - heightOfPressureAltitude(atm, x - e)) / (2 * e),
        1e-7);
    const auto f = [&](const AtmosphereVec& d) {
      return Eigen::Matrix<double, 1, 1>(heightOfPressureAltitude(atm.shifted(d), x));
    };
    const auto Jn =
        test::numericJacobian<1, 2>(f, AtmosphereVec::Zero(), AtmosphereVec(0.01, 0.01));
    EXPECT_NEAR(J_h_a[kQnh], Jn(0, kQnh), 1e-6);
    EXPECT_NEAR(J_h_a[kTemperatureDeviation], Jn(0, kTemperatureDeviation), 1e-6);
    EXPECT_NEAR(pressureAltitudeOfHeight(atm, heightOfPressureAltitude(atm, x)), x, 1e-8);
  }
}

TEST(Atmosphere, ValidateNamesTheField) {
  try {
    Atmosphere{1200.0, 0.0}.validate("atmosphere");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "atmosphere.qnh_hpa: must be in [850, 1100] hPa, got 1200");
  }
  EXPECT_THROW(Atmosphere({1013.0, 90.0}).validate("atmosphere"), InputError);
}

RadarSite flightLevelSite(const char* id, const Vec3& position) {
  RadarSite s{id, position, Vec3(40.0, 0.06 * kDegToRad, 20.0)};
  s.measures = Measures::kRangeAzimuthHeight;
  s.flight_level = true;
  s.atmosphere = {1005.0, 8.0};
  return s;
}

TEST(FlightLevelRadar, ConversionsAndJacobians) {
  const RadarSite site = flightLevelSite("A", Vec3(1000.0, -2000.0, 150.0));
  const Vec3 p(60000.0, 40000.0, 9500.0);
  Mat3 J_polar_p;
  const Vec3 polar = polarFromCommon(site, p, &J_polar_p);
  EXPECT_NEAR(heightOfPressureAltitude(site.atmosphere, polar[kHeight]), p[kUp], 1e-6);
  Mat3 J_p_polar;
  EXPECT_LT((commonFromPolar(site, polar, &J_p_polar) - p).norm(), 1e-6);
  const auto to_p = [&](const Vec3& y) { return commonFromPolar(site, y); };
  const Mat3 Jn = test::numericJacobian<3, 3>(to_p, polar, Vec3(0.1, 1e-6, 0.1));
  EXPECT_LT((J_p_polar - Jn).norm(), 1e-5 * Jn.norm());
  EXPECT_LT((J_p_polar * J_polar_p - Mat3::Identity()).norm(), 1e-9);
  EXPECT_LT((jacobianCommonPolarAt(site, p) - J_p_polar).norm(), 1e-6 * Jn.norm());
  EXPECT_EQ(checkPolar(0, polar, {site}), ReportFault::kNone);
  // A pressure altitude past the model's 20 km is no measurement.
  EXPECT_FALSE(plausiblePolar(site, Vec3(polar[kRange], polar[kAzimuth], 25000.0)));
}

// A target-scan of two 2-D radars and a 3-D one with the atmosphere block: its information
// equals the Schur complement of the position built from central differences of the
// converted reports in the biases and the atmosphere (eq. 13 at the measured point).
TEST(FlightLevelRadar, TargetScanInformationWithTheAtmosphereBlock) {
  std::vector<RadarSite> sites = {
      flightLevelSite("A", Vec3(-30000, 0, 100)),
      flightLevelSite("B", Vec3(40000, 10000, 50)),
      {"C", Vec3(0, -50000, 20), Vec3(60, 0.1 * kDegToRad, 0.1 * kDegToRad)}};
  RadarSite atm{"atmosphere", Vec3::Zero(), Vec3::Ones()};
  atm.measures = Measures::kAtmosphere;
  sites.push_back(atm);
  validateSites(sites);
  const AdditivePolarBias model;
  const Vec3 p(10000, 60000, 8000);
  std::vector<Report> reps;
  for (RadarIndex r = 0; r < 3; ++r)
    reps.push_back({r, 1, polarFromCommon(sites[r], p) + Vec3(20.0, 3e-4, r == 2 ? 2e-4 : 12.0)});
  VecX b_lin = VecX::Zero(4 * kBiasDim);
  b_lin.segment<kBiasDim>(0) = test::bias(30, 1e-3, 0);
  b_lin.segment<kBiasDim>(kBiasDim) = test::bias(-20, -5e-4, 0);
  b_lin[biasOffset(3) + kQnhSlot] = 6.0;
  b_lin[biasOffset(3) + kTemperatureSlot] = -4.0;
  LocalInformation li;
  appendAtmosphere(sites, std::vector<RadarIndex>{0, 1, 2}, li.radars);
  ASSERT_EQ(li.radars, (std::vector<RadarIndex>{0, 1, 2, 3}));
  li.Y = MatX::Zero(20, 20);
  li.y = VecX::Zero(20);
  std::vector<const Report*> ptrs = {&reps[0], &reps[1], &reps[2]};
  addTargetScanInformation(sites, model, ptrs, std::nullopt, b_lin, JacobianPoint::kMeasured, li);

  // z_i(b) for the unit's 20 biases: report i corrected by its radar's block, read in the
  // atmosphere shifted by block 3.
  auto converted = [&](int i, const VecX& b) {
    RadarSite s = sites[i];
    if (s.flight_level) s.atmosphere = s.atmosphere.shifted(atmosphereOf(b.segment<kBiasDim>(15)));
    return unbiasedCommonFromPolar(s, model.correct(reps[i].polar, b.segment<kBiasDim>(5 * i)));
  };
  MatX Y = MatX::Zero(20, 20);
  Mat3 info_p = Mat3::Zero();
  MatX L = MatX::Zero(3, 20);
  for (int i = 0; i < 3; ++i) {
    MatX H(3, 20);
    for (int c = 0; c < 20; ++c) {
      VecX bp = b_lin, bm = b_lin;
      const int k = c % kBiasDim;  // angles and gains take small steps; metres, hPa, K not
      const bool small =
          c < 15 && (k == kAzimuth || k == kRangeGain || (c >= 10 && k == kElevation));
      const double e = small ? 1e-7 : 1e-2;
      bp[c] += e;
      bm[c] -= e;
      H.col(c) = -(converted(i, bp) - converted(i, bm)) / (2 * e);
    }
    Mat3 J;
    RadarSite s = sites[i];
    if (s.flight_level)
      s.atmosphere = s.atmosphere.shifted(atmosphereOf(b_lin.segment<kBiasDim>(15)));
    (void)unbiasedCommonFromPolar(s, model.correct(reps[i].polar, b_lin.segment<kBiasDim>(5 * i)),
                                  &J);
    const Mat3 W = convertedCovariance(J, sites[i].sigma).inverse();
    Y += H.transpose() * W * H;
    L += W * H;
    info_p += W;
  }
  Y -= L.transpose() * info_p.inverse() * L;
  for (int r = 0; r < 20; ++r)
    for (int c = 0; c < 20; ++c)
      EXPECT_NEAR(li.Y(r, c), Y(r, c), 1e-5 * std::sqrt(Y(r, r) * Y(c, c)) + 1e-12)
          << r << ", " << c;
  EXPECT_GT(li.Y(biasOffset(3) + kTemperatureSlot, biasOffset(3) + kTemperatureSlot), 0.0);
}

// Only the network estimator with exact or graph fusion estimates the atmosphere; the others
// refuse the block, naming it.
TEST(FlightLevelRadar, EstimatorsWithoutTheAtmosphereBlockRefuseIt) {
  std::vector<RadarSite> sites = {flightLevelSite("A", Vec3::Zero()),
                                  flightLevelSite("B", Vec3(50000, 0, 0))};
  RadarSite atm{"atmosphere", Vec3::Zero(), Vec3::Ones()};
  atm.measures = Measures::kAtmosphere;
  sites.push_back(atm);
  const auto model = std::make_shared<AdditivePolarBias>();
  try {
    DynamicEstimator d(sites, model);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "radars[2]");
    EXPECT_NE(std::string(e.what()).find("dynamic estimator cannot estimate the atmosphere"),
              std::string::npos);
  }
  EXPECT_THROW(PairwiseEstimator(sites, {0, 1}, model), InputError);
  EXPECT_THROW(NetworkEstimator(sites, model, std::make_shared<NaivePairsFusion>()), InputError);
  EXPECT_NO_THROW(NetworkEstimator(sites, model, std::make_shared<ExactFusion>()));
  // The block comes last.
  std::swap(sites[1], sites[2]);
  EXPECT_THROW(validateSites(sites), InputError);
}

}  // namespace
}  // namespace radreg
