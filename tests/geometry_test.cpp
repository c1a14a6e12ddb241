#include "radreg/engine/geometry.hpp"

#include <gtest/gtest.h>

#include <random>

#include "test_util.hpp"

namespace radreg {
namespace {

// Relative tolerance of a central difference with step h on these smooth functions: the
// truncation error is O(h^2) of the third derivative, the rounding error O(eps / h).
constexpr double kJacTol = 1e-6;

TEST(Geometry, WrapAngle) {
  EXPECT_NEAR(wrapAngle(0.0), 0.0, 1e-15);
  EXPECT_NEAR(wrapAngle(2.0 * kPi), 0.0, 1e-15);
  EXPECT_DOUBLE_EQ(wrapAngle(kPi), kPi);   // (-pi, pi]: +pi stays
  EXPECT_DOUBLE_EQ(wrapAngle(-kPi), kPi);  // -pi maps to +pi
  EXPECT_NEAR(wrapAngle(359.9 * kDegToRad), -0.1 * kDegToRad, 1e-12);
  EXPECT_NEAR(wrapAngle(-359.9 * kDegToRad), 0.1 * kDegToRad, 1e-12);
  EXPECT_NEAR(wrapAngle(7.0 * kPi + 0.25), -kPi + 0.25, 1e-12);
}

TEST(Geometry, AzimuthFromNorthClockwise) {
  EXPECT_NEAR(polarFromEnu(Vec3(0, 1000, 0))[kAzimuth], 0.0, 1e-15);        // North
  EXPECT_NEAR(polarFromEnu(Vec3(1000, 0, 0))[kAzimuth], kPi / 2, 1e-15);    // East
  EXPECT_NEAR(polarFromEnu(Vec3(-1000, 0, 0))[kAzimuth], -kPi / 2, 1e-15);  // West
  EXPECT_NEAR(polarFromEnu(Vec3(0, 0, 1000))[kElevation], kPi / 2, 1e-15);  // zenith
  const Vec3 p = polarFromEnu(Vec3(3000, 4000, 12000));
  EXPECT_NEAR(p[kRange], 13000.0, 1e-9);
  EXPECT_NEAR(p[kElevation], std::atan2(12000.0, 5000.0), 1e-15);
}

// Whole sphere, including azimuths across 0/360 deg and elevations within 0.01 deg of +-90.
class SphereTest : public ::testing::TestWithParam<std::tuple<double, double>> {};

TEST_P(SphereTest, RoundTripAndJacobians) {
  const auto [az_deg, el_deg] = GetParam();
  const Vec3 polar(75000.0, wrapAngle(az_deg * kDegToRad), el_deg * kDegToRad);
  Mat3 J_enu_polar;
  const Vec3 r = enuFromPolar(polar, &J_enu_polar);
  const Vec3 back = polarFromEnu(r);
  EXPECT_NEAR(back[kRange], polar[kRange], 1e-8);
  EXPECT_NEAR(back[kElevation], polar[kElevation], 1e-12);
  if (std::abs(el_deg) < 89.999) {
    EXPECT_NEAR(wrapAngle(back[kAzimuth] - polar[kAzimuth]), 0.0, 1e-9);
  }

  const Mat3 num = test::numericJacobian<3, 3>([](const Vec3& p) { return enuFromPolar(p); }, polar,
                                               Vec3(1.0, 1e-6, 1e-6));
  EXPECT_LT((J_enu_polar - num).norm(), kJacTol * J_enu_polar.norm()) << J_enu_polar << "\n" << num;
  // The trig-free form at the same point is the same matrix.
  EXPECT_LT((jacobianEnuPolarAt(r) - J_enu_polar).norm(), 1e-9 * J_enu_polar.norm());

  if (std::abs(el_deg) < 89.999) {  // azimuth is undefined at the zenith itself
    Mat3 J_polar_enu;
    polarFromEnu(r, &J_polar_enu);
    const double h = 0.01;  // m
    const Mat3 num_inv = test::numericJacobian<3, 3>(
        [&](const Vec3& x) {
          Vec3 p = polarFromEnu(x);
          p[kAzimuth] = wrapAngle(p[kAzimuth] - polar[kAzimuth]);  // no jump across 0/360
          return p;
        },
        r, Vec3::Constant(h));
    EXPECT_LT((J_polar_enu - num_inv).norm(), 1e-5 * J_polar_enu.norm());
    EXPECT_LT((J_polar_enu * J_enu_polar - Mat3::Identity()).norm(), 1e-8);
  }
}

INSTANTIATE_TEST_SUITE_P(
    WholeSphere, SphereTest,
    ::testing::Combine(::testing::Values(0.0, 0.001, 45.0, 90.0, 179.999, 180.0, 225.0, 270.0,
                                         359.999, 360.0, -0.001),
                       ::testing::Values(-89.99, -45.0, -1.0, 0.0, 0.5, 30.0, 60.0, 89.9, 89.99)));

TEST(Geometry, ConvertedCovarianceMatchesMonteCarloFreeIdentity) {
  // R = J diag(s^2) J': along the line of sight the variance is the range variance, across it
  // (D s_A cos B)^2 in the horizontal plane.
  const Vec3 polar(100000.0, 0.3, 0.1);
  Mat3 J;
  const Vec3 r = enuFromPolar(polar, &J);
  const Vec3 sigma(50.0, 0.3 * kDegToRad, 0.3 * kDegToRad);
  const Mat3 R = convertedCovariance(J, sigma);
  const Vec3 los = r.normalized();
  EXPECT_NEAR(los.dot(R * los), 2500.0, 1e-6);
  const Vec3 east_of_los = Vec3(std::cos(polar[kAzimuth]), -std::sin(polar[kAzimuth]), 0.0);
  const double cross = polar[kRange] * std::cos(polar[kElevation]) * sigma[kAzimuth];
  EXPECT_NEAR(east_of_los.dot(R * east_of_los), cross * cross, 1e-6 * cross * cross);
  EXPECT_LT((R - R.transpose()).norm(), 1e-9 * R.norm());
}

TEST(Geometry, ZenithIsFinite) {
  Mat3 J;
  const Vec3 p = polarFromEnu(Vec3(0, 0, 5000), &J);
  EXPECT_TRUE(p.allFinite());
  EXPECT_TRUE(J.allFinite());
  EXPECT_TRUE(jacobianEnuPolarAt(Vec3(0, 0, 5000)).allFinite());
}

}  // namespace
}  // namespace radreg

namespace radreg {
namespace {

TEST(Geometry, UnbiasedConversionRemovesTheMeanPullTowardsTheRadar) {
  // E[c(y)] for y = polar + w is pulled towards the radar by the angle noise; the unbiased
  // conversion's sample mean over many draws must match the true point within its sampling
  // error (4 sd), while the plain conversion's is off by ~D (sA^2 + sB^2) / 2 = 2.7 m.
  const Vec3 polar(100000.0, 0.7, 0.05);
  const Vec3 sigma(1e-9, 0.3 * kDegToRad, 0.3 * kDegToRad);
  const Vec3 truth = enuFromPolar(polar);
  std::mt19937_64 rng(99);
  std::normal_distribution<double> n01;
  const int n = 400000;
  Vec3 mean_plain = Vec3::Zero(), mean_unbiased = Vec3::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec3 y = polar + Vec3(0.0, sigma[kAzimuth] * n01(rng), sigma[kElevation] * n01(rng));
    mean_plain += enuFromPolar(y) / n;
    mean_unbiased += unbiasedEnuFromPolar(y, sigma) / n;
  }
  const double sd = 100000.0 * 0.3 * kDegToRad / std::sqrt(static_cast<double>(n));  // 0.83 m
  const Vec3 los = truth.normalized();
  EXPECT_NEAR(los.dot(mean_unbiased - truth), 0.0, 4 * sd) << "seed 99";
  EXPECT_LT(los.dot(mean_plain - truth), -2.0);  // pulled by ~2.7 m
  // The series for exp is exact to rounding at these sigmas.
  const Vec3 u = unbiasedEnuFromPolar(polar, sigma);
  const double f = std::exp(0.5 * sigma[kAzimuth] * sigma[kAzimuth]) *
                   std::exp(0.5 * sigma[kElevation] * sigma[kElevation]);
  EXPECT_NEAR(u[kEast], truth[kEast] * f, 1e-9);
}

}  // namespace
}  // namespace radreg
