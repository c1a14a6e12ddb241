#include "radreg/engine/statistics.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>

namespace radreg {
namespace {

TEST(Statistics, NeesOfAKnownError) {
  MatX P = MatX::Zero(2, 2);
  P << 4.0, 0.0, 0.0, 9.0;
  VecX e(2);
  e << 2.0, 3.0;
  EXPECT_NEAR(nees(e, P), 2.0, 1e-12);
}

TEST(Statistics, MeanNeesIntervalMatchesChiSquareTables) {
  // For 1200 degrees of freedom the Wilson-Hilferty cube approximation
  // k (1 - 2/(9k) + z sqrt(2/(9k)))^3 is good to 1e-4 relative.
  const Interval i = meanNeesInterval(6, 200);
  auto wh = [](double k, double z) {
    const double c = 2.0 / (9.0 * k);
    return k * std::pow(1.0 - c + z * std::sqrt(c), 3);
  };
  EXPECT_NEAR(i.lo, wh(1200, -1.959964) / 200, 1e-3);
  EXPECT_NEAR(i.hi, wh(1200, 1.959964) / 200, 1e-3);
  // One run, dof 6: chi2(6) quantiles 1.237 and 14.449.
  const Interval one = meanNeesInterval(6, 1);
  EXPECT_NEAR(one.lo, 1.237, 1e-3);
  EXPECT_NEAR(one.hi, 14.449, 1e-3);
  EXPECT_TRUE(i.contains(6.0));
  EXPECT_FALSE(i.contains(7.0));
}

TEST(Statistics, NeesOfSamplesFromTheirOwnCovarianceIsConsistent) {
  // 400 batches of 200 draws: the batch mean falls in its 95 % interval with probability
  // 0.95, so the count inside is Binomial(400, 0.95): mean 380, sd 4.4. Accept 380 +- 4 sd.
  const std::uint64_t seed = 20261214;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n01;
  MatX A = MatX::Random(6, 6);
  const MatX P = A * A.transpose() + MatX::Identity(6, 6);
  const MatX L = P.llt().matrixL();
  const Interval iv = meanNeesInterval(6, 200);
  int inside = 0;
  for (int b = 0; b < 400; ++b) {
    double sum = 0.0;
    for (int k = 0; k < 200; ++k) {
      VecX z(6);
      for (int i = 0; i < 6; ++i) z[i] = n01(rng);
      sum += nees(L * z, P);
    }
    inside += iv.contains(sum / 200) ? 1 : 0;
  }
  EXPECT_NEAR(inside, 380, 4 * 4.36) << "seed " << seed;
}

}  // namespace
}  // namespace radreg
