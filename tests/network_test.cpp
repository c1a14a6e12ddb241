// engine/network.*: the one definition of a usable report, and every intake applying it.
#include "radreg/engine/network.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <memory>

#include "radreg/association/front_end.hpp"
#include "radreg/engine/askf_estimator.hpp"
#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/dynamic_estimator.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/network_estimator.hpp"
#include "radreg/engine/pairwise_estimator.hpp"
#include "radreg/graph/graph_fusion.hpp"
#include "test_util.hpp"

namespace radreg {
namespace {

const double kSigmaEl = 0.3 * kDegToRad;
const std::vector<RadarSite> kSites = {
    {"R1", Vec3(-2500, 0, 0), Vec3(50.0, 0.3 * kDegToRad, kSigmaEl)},
    {"R2", Vec3(2500, 0, 0), Vec3(50.0, 0.3 * kDegToRad, kSigmaEl)}};

TEST(CheckReport, TheModelsGeometryInUnitsOfTheRadarsNoise) {
  auto fault = [](double range, double az_deg, double el_deg) {
    return checkPolar(0, Vec3(range, az_deg * kDegToRad, el_deg * kDegToRad), kSites);
  };
  EXPECT_EQ(fault(50e3, 30, 10), ReportFault::kNone);
  EXPECT_EQ(fault(50e3, 30, -10), ReportFault::kNone);
  // Range: 20 range sigmas (1 km here) from the site.
  EXPECT_EQ(fault(1001.0, 30, 10), ReportFault::kNone);
  EXPECT_EQ(fault(999.0, 30, 10), ReportFault::kGeometry);
  // Elevation: cos(el) >= 20 elevation sigmas, i.e. |el| <= 83.98 deg at 0.3 deg.
  const double limit_deg = std::acos(kMinCosElevationSigmas * kSigmaEl) * kRadToDeg;
  EXPECT_NEAR(limit_deg, 83.98, 0.01);
  EXPECT_EQ(fault(50e3, 30, limit_deg - 0.01), ReportFault::kNone);
  EXPECT_EQ(fault(50e3, 30, limit_deg + 0.01), ReportFault::kGeometry);
  EXPECT_EQ(fault(50e3, 30, 90.0), ReportFault::kGeometry);   // zenith
  EXPECT_EQ(fault(50e3, 30, 90.3), ReportFault::kGeometry);   // beyond it
  EXPECT_EQ(fault(50e3, 30, -90.0), ReportFault::kGeometry);  // nadir
  // Invalid values and radars.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(fault(0.0, 30, 10), ReportFault::kInvalid);
  EXPECT_EQ(fault(-5.0, 30, 10), ReportFault::kInvalid);
  EXPECT_EQ(fault(inf, 30, 10), ReportFault::kInvalid);
  EXPECT_EQ(fault(50e3, nan, 10), ReportFault::kInvalid);
  EXPECT_EQ(checkPolar(2, Vec3(50e3, 0.1, 0.1), kSites), ReportFault::kUnknownRadar);
  EXPECT_EQ(checkPolar(-1, Vec3(50e3, 0.1, 0.1), kSites), ReportFault::kUnknownRadar);
  Report r{0, 1, Vec3(50e3, 0.1, 0.1), nan};
  EXPECT_EQ(checkReport(r, kSites), ReportFault::kInvalid);
  r.extra_sigma_m = -1.0;
  EXPECT_EQ(checkReport(r, kSites), ReportFault::kInvalid);
  r.extra_sigma_m = 3.0;
  EXPECT_EQ(checkReport(r, kSites), ReportFault::kNone);
}

// One scan: target 1 is good; target 2 has a NaN extra sigma on R1; target 3 is at R1's
// zenith; target 4 has an unknown radar. The good partners of the bad reports are unpaired.
Scan mixedScan() {
  Scan s;
  s.time_s = 4.0;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  s.reports = {{0, 1, Vec3(60e3, 0.5, 0.1)},      {1, 1, Vec3(58e3, 0.55, 0.1)},
               {0, 2, Vec3(40e3, 1.0, 0.1), nan}, {1, 2, Vec3(41e3, 1.1, 0.1)},
               {0, 3, Vec3(10e3, 0.0, kPi / 2)},  {1, 3, Vec3(11.2e3, -0.46, 1.1)},
               {7, 4, Vec3(30e3, 0.2, 0.1)}};
  return s;
}

void expectSameIntake(const IntakeCounts& c, const char* who) {
  EXPECT_EQ(c.received, 7) << who;
  EXPECT_EQ(c.rejected_invalid, 1) << who;   // the NaN extra sigma
  EXPECT_EQ(c.rejected_geometry, 1) << who;  // the zenith report
  EXPECT_EQ(c.rejected_unknown_radar, 1) << who;
  EXPECT_EQ(c.used + c.rejected(), c.received) << who;
}

TEST(CheckReport, EveryEstimatorRejectsTheSameReportsForTheSameReasons) {
  const auto model = std::make_shared<const AdditivePolarBias>();
  const Scan scan = mixedScan();
  PairwiseEstimator pair(kSites, {0, 1}, model);
  pair.addScan(scan);
  expectSameIntake(pair.intake(), "pairwise");
  NetworkEstimator net(kSites, model, std::make_shared<const graph::GraphFusion>());
  net.addScan(scan);
  expectSameIntake(net.intake(), "network");
  // The NaN extra sigma must not reach the information.
  EXPECT_TRUE(net.information().Y.allFinite());
  DynamicEstimator dyn(kSites, model);
  dyn.addScan(scan);
  expectSameIntake(dyn.intake(), "dynamic");
  AskfEstimator askf(kSites, model);
  askf.addScan(scan);
  expectSameIntake(askf.intake(), "askf");
}

TEST(CheckReport, TheFrontEndRejectsTrackReportsOutsideTheGeometry) {
  association::AssociationFrontEnd fe(kSites, std::make_shared<const AdditivePolarBias>());
  association::LocalTrackReport good, zenith, nan_state;
  good.time_s = zenith.time_s = nan_state.time_s = 4.0;
  good.polar = Vec3(60e3, 0.5, 0.1);
  zenith.polar = Vec3(10e3, 0.0, kPi / 2);
  zenith.local_id = 2;
  nan_state.polar = Vec3(60e3, 0.5, 0.1);
  nan_state.state[0] = std::numeric_limits<double>::quiet_NaN();
  nan_state.local_id = 3;
  const std::vector<association::LocalTrackReport> batch = {good, zenith, nan_state};
  fe.process(batch, BiasInformation(2));
  EXPECT_EQ(fe.counts().rejected_geometry, 1);
  EXPECT_EQ(fe.counts().rejected_invalid, 1);
}

// A radar that measures height (docs/model.md sec. 17): flat (heights are the frame's z) and on a
// curved datum with the radii of latitude 50 deg.
RadarSite heightRadar(bool curved) {
  RadarSite s{"H", Vec3(1000, -2000, 120), Vec3(50.0, 0.2 * kDegToRad, 150.0)};
  s.measures = Measures::kRangeAzimuthHeight;
  if (curved) {
    s.datum.site_height_m = 120.0;
    s.datum.meridian_radius_m = 6373293.0;
    s.datum.normal_radius_m = 6390702.0;
  }
  return s;
}

// For each of a few site-relative points: polarFromLocal and localFromPolar invert each other
// (their Jacobians to `inverse_tol`), both Jacobians are central differences (polar steps
// `step`), and the common-frame functions agree with them (`polar_from_common`: also
// polarFromCommon).
void expectConversionsAgree(const RadarSite& s, const Vec3& step, double inverse_tol,
                            bool polar_from_common) {
  for (const Vec3& local : {Vec3(150e3, 80e3, 9e3), Vec3(-20e3, 30e3, 3e3), Vec3(5e3, -240e3, 2e3),
                            Vec3(-60e3, -1e3, -4e3)}) {
    Mat3 J_polar_local, J_local_polar;
    const Vec3 polar = polarFromLocal(s, local, &J_polar_local);
    EXPECT_LT((localFromPolar(s, polar, &J_local_polar) - local).norm(), 1e-6);
    EXPECT_LT((J_polar_local * J_local_polar - Mat3::Identity()).cwiseAbs().maxCoeff(),
              inverse_tol);
    const Mat3 num_pl = test::numericJacobian<3, 3>(
        [&](const Vec3& r) { return polarFromLocal(s, r); }, local, Vec3(1.0, 1.0, 1.0));
    EXPECT_LT((num_pl - J_polar_local).cwiseAbs().maxCoeff(), 1e-8) << num_pl << "\n"
                                                                    << J_polar_local;
    const Mat3 num_lp = test::numericJacobian<3, 3>(
        [&](const Vec3& z) { return localFromPolar(s, z); }, polar, step);
    EXPECT_LT((num_lp - J_local_polar).cwiseAbs().maxCoeff(), 1e-4 * J_local_polar.norm());
    const Vec3 p = commonFromLocal(s, local);
    Mat3 J_common_polar;
    EXPECT_LT((commonFromPolar(s, polar, &J_common_polar) - p).norm(), 1e-6);
    EXPECT_LT((jacobianCommonPolarAt(s, p) - J_common_polar).cwiseAbs().maxCoeff(),
              1e-9 * J_common_polar.norm());
    if (polar_from_common) {
      EXPECT_LT((polarFromCommon(s, p) - polar).cwiseAbs().maxCoeff(), 1e-6);
    }
  }
}

TEST(HeightRadar, ConversionsInvertEachOtherAndTheirJacobiansAreCentralDifferences) {
  for (bool curved : {false, true}) {
    SCOPED_TRACE(curved ? "curved" : "flat");
    expectConversionsAgree(heightRadar(curved), Vec3(1.0, 1e-6, 1.0), 1e-9, true);
  }
}

TEST(HeightRadar, AFlatHeightIsTheFramesZAndACurvedOneDropsWithDistance) {
  const RadarSite flat = heightRadar(false), curved = heightRadar(true);
  const Vec3 local(200e3, 0.0, 5e3);
  EXPECT_DOUBLE_EQ(heightOfLocal(flat, local), 120.0 + 5e3);
  // 200 km east (the prime vertical, radius N): the surface drops by d^2 / 2N = 3130 m below
  // the tangent plane, so the point is that much higher above it.
  EXPECT_NEAR(heightOfLocal(curved, local) - (120.0 + 5e3), 200e3 * 200e3 / (2 * 6390702.0), 5.0);
}

TEST(HeightRadar, UsableReportsInUnitsOfItsNoise) {
  const std::vector<RadarSite> sites = {heightRadar(false)};
  auto fault = [&](double range, double height) {
    return checkPolar(0, Vec3(range, 0.3, height), sites);
  };
  EXPECT_EQ(fault(100e3, 8e3), ReportFault::kNone);
  EXPECT_EQ(fault(100e3, -8e3), ReportFault::kNone);
  EXPECT_EQ(fault(5e3, 120.0 + 6e3), ReportFault::kGeometry);  // higher than the range reaches
  // D cos^2(el) < 20 sigma_h: the implied elevation is set by the noise.
  EXPECT_EQ(fault(3e3, 120.0 + 1e3), ReportFault::kGeometry);
  EXPECT_EQ(fault(100e3, std::nan("")), ReportFault::kInvalid);
}

TEST(HeightRadar, ASiteIsCheckedNamingTheField) {
  std::vector<RadarSite> sites = {heightRadar(true)};
  EXPECT_NO_THROW(validateSites(sites));
  sites[0].datum.normal_radius_m = -1.0;
  EXPECT_THROW(validateSites(sites), InputError);
  sites = {heightRadar(false)};
  sites[0].sigma[kHeight] = 0.0;
  try {
    validateSites(sites);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("radars[0].sigma.height"), std::string::npos) << e.what();
  }
  sites = {heightRadar(false)};
  sites[0].axes = Eigen::AngleAxisd(0.1, Vec3::UnitX()).toRotationMatrix();
  EXPECT_THROW(validateSites(sites), InputError);
}

// A radar on the curved datum of heightRadar(true) whose rays bend as over a 4/3 earth.
RadarSite refractedRadar(Measures m) {
  RadarSite s = heightRadar(true);
  s.measures = m;
  if (m == Measures::kRangeAzimuthElevation) s.sigma[kElevation] = 0.1 * kDegToRad;
  s.refraction_k = 4.0 / 3.0;
  return s;
}

TEST(Refraction, ConversionsInvertEachOtherAndTheirJacobiansAreCentralDifferences) {
  for (Measures m : {Measures::kRangeAzimuthElevation, Measures::kRangeAzimuthHeight}) {
    SCOPED_TRACE(toString(m));
    const Vec3 step(1.0, 1e-6, m == Measures::kRangeAzimuthHeight ? 1.0 : 1e-6);
    expectConversionsAgree(refractedRadar(m), step, 1e-8, false);
  }
}

TEST(Refraction, ABentRaySeesATargetHigherByTheClassicalAmount) {
  // Over ground distance d the 4/3 earth lifts a low target's elevation by about
  // d (1 - 1/k) / (2 R) (the ray's curvature, integrated): 0.22 deg at 200 km.
  RadarSite straight = refractedRadar(Measures::kRangeAzimuthElevation);
  const RadarSite bent = straight;
  straight.refraction_k = 1.0;
  const Vec3 local(0.0, 200e3, 0.0);  // north, on the site's horizontal plane
  const double lift =
      polarFromLocal(bent, local)[kElevation] - polarFromLocal(straight, local)[kElevation];
  const double R = straight.datum.radiusAt(0.0);
  EXPECT_NEAR(lift, 200e3 * (1.0 - 0.75) / (2.0 * R), 0.02 * 200e3 * 0.25 / (2.0 * R));
  // A height report is unchanged by refraction; its implied ray is what bends.
  const RadarSite h = refractedRadar(Measures::kRangeAzimuthHeight);
  EXPECT_DOUBLE_EQ(polarFromLocal(h, local)[kHeight], heightOfLocal(h, local));
}

TEST(Refraction, NeedsACurvedEarthAndASensibleFactor) {
  std::vector<RadarSite> sites = {refractedRadar(Measures::kRangeAzimuthElevation)};
  EXPECT_NO_THROW(validateSites(sites));
  sites[0].refraction_k = 0.0;
  EXPECT_THROW(validateSites(sites), InputError);
  sites = {kSites[0]};
  sites[0].refraction_k = 4.0 / 3.0;
  try {
    validateSites(sites);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("radars[0].refraction_k"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("curved earth"), std::string::npos);
  }
}

}  // namespace
}  // namespace radreg
