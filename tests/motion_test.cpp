#include "radreg/engine/motion.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <random>

#include "radreg/engine/error.hpp"

namespace radreg {
namespace {

MatX randomSpd(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  MatX L(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) L(i, j) = g(rng);
  return L * L.transpose() + n * MatX::Identity(n, n);
}

// Eq. 15 against the covariance form: the predicted information must be the inverse of
// F P F' + G Q G' for an invertible information, with and without process noise, for the state
// alone and inside a larger joint information (offset).
TEST(Motion, InformationPredictionIsTheInverseOfTheCovariancePrediction) {
  for (double sigma : {0.0, 0.5, 13.0}) {
    for (int offset : {0, 3}) {
      const int n = offset + kStateDim + 4;
      const MatX A = randomSpd(n, 7 + static_cast<std::uint64_t>(offset));
      MatX P = A.inverse();
      predictCovariance(P, offset, 4.0, sigma);
      MatX Y = A;
      predictInformation(Y, offset, 4.0, sigma);
      const MatX expected = P.inverse();
      EXPECT_LT((Y - expected).norm(), 1e-9 * expected.norm())
          << "sigma " << sigma << " offset " << offset;
      EXPECT_LT((Y - Y.transpose()).norm(), 1e-12 * Y.norm());
    }
  }
}

TEST(Motion, ZeroInformationStaysZero) {
  MatX A = MatX::Zero(kStateDim + 3, kStateDim + 3);
  predictInformation(A, 4.0, 2.0);
  EXPECT_EQ(A.norm(), 0.0);
}

TEST(Motion, ProcessNoiseInputIsTheConstantAccelerationKinematics) {
  // A constant acceleration a over dt moves the state by G a exactly.
  const auto G = processNoiseInput(3.0);
  const Eigen::Vector2d a(0.7, -1.1);
  const Vec6 d = G * a;
  EXPECT_DOUBLE_EQ(d[kPos], 0.5 * 0.7 * 9.0);
  EXPECT_DOUBLE_EQ(d[kPos + 1], -0.5 * 1.1 * 9.0);
  EXPECT_DOUBLE_EQ(d[kPos + 2], 0.0);  // vertical motion stays constant-velocity
  EXPECT_DOUBLE_EQ(d[kVel], 0.7 * 3.0);
  EXPECT_DOUBLE_EQ(d[kVel + 2], 0.0);
}

TEST(Motion, ProfileTakesTheLargestOverlappingWindow) {
  ProcessNoiseProfile p;
  p.base_mps2 = 0.5;
  p.windows = {{100.0, 160.0, 13.0}, {150.0, 200.0, 20.0}};
  EXPECT_DOUBLE_EQ(p.over(96.0, 100.0), 0.5);  // ends where the window starts
  EXPECT_DOUBLE_EQ(p.over(100.0, 104.0), 13.0);
  EXPECT_DOUBLE_EQ(p.over(148.0, 152.0), 20.0);
  EXPECT_DOUBLE_EQ(p.over(200.0, 204.0), 0.5);
  EXPECT_FALSE(p.isZero());
  EXPECT_TRUE(ProcessNoiseProfile{}.isZero());
}

TEST(Motion, OptionsNameTheBadField) {
  ProcessNoiseOptions o;
  o.default_mps2 = -1.0;
  try {
    o.validate();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "process_noise");
    EXPECT_NE(std::string(e.what()).find("-1"), std::string::npos) << e.what();
  }
  o.default_mps2 = 0.0;
  o.per_target[4].windows.push_back({10.0, 5.0, 1.0});
  try {
    o.validate();
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "process_noise[target 4].window.to_s");
  }
}

TEST(Motion, AKnownShiftMovesTheMeanAndKeepsTheInformation) {
  // The augmented information of x ~ N(m, P): [[Y, Y m], [m' Y, m' Y m]], Y = P^-1.
  Mat6 L = Mat6::Random();
  const Mat6 P = L * L.transpose() + Mat6::Identity();
  Vec6 m;
  m << 1e3, -2e3, 5e3, 100.0, -50.0, 3.0;
  const Mat6 Y = P.inverse();
  MatX A = MatX::Zero(7, 7);
  A.topLeftCorner<6, 6>() = Y;
  A.block<6, 1>(0, 6) = Y * m;
  A.block<1, 6>(6, 0) = (Y * m).transpose();
  A(6, 6) = m.dot(Y * m);
  const Vec6 g = accelerationShift(Vec3(0.0, 0.0, -0.01), 4.0);
  EXPECT_DOUBLE_EQ(g[kPos + 2], -0.08);
  EXPECT_DOUBLE_EQ(g[kVel + 2], -0.04);
  shiftInformation(A, 0, 6, g);
  EXPECT_LT((A.topLeftCorner<6, 6>() - Y).cwiseAbs().maxCoeff(), 1e-15);
  const Vec6 mean = A.topLeftCorner<6, 6>().ldlt().solve(Vec6(A.block<6, 1>(0, 6)));
  EXPECT_LT((mean - (m + g)).cwiseAbs().maxCoeff(), 1e-9);
  // The cost at the new mean is zero, as at the old one.
  Eigen::Matrix<double, 7, 1> u;
  u << m + g, -1.0;
  EXPECT_NEAR(u.dot(A * u), 0.0, 1e-6);
}

TEST(Motion, LevelFlightCurvesTowardsTheCentre) {
  // 250 m/s horizontally, 6381 km from the centre: 9.8 mm/s^2 down; a climb adds nothing.
  Vec6 x;
  x << 0.0, 0.0, 10e3, 250.0, 0.0, 20.0;
  const Vec3 c(0.0, 0.0, -6371e3);
  const Vec3 a = levelFlightAcceleration(x, c);
  EXPECT_NEAR(a[kUp], -250.0 * 250.0 / 6381e3, 1e-12);
  EXPECT_EQ(a[kEast], 0.0);
  EXPECT_EQ(a[kNorth], 0.0);
}

}  // namespace
}  // namespace radreg
