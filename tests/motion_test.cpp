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

}  // namespace
}  // namespace radreg
