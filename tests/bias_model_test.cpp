#include "radreg/engine/bias_model.hpp"

#include <gtest/gtest.h>

#include "radreg/engine/geometry.hpp"
#include "test_util.hpp"

namespace radreg {
namespace {

TEST(AdditivePolarBias, CorrectUndoesDistortAcrossAzimuthWrap) {
  const AdditivePolarBias model;
  const BiasVec b = test::bias(50.0, 0.4 * kDegToRad, -0.3 * kDegToRad, 2e-4);
  const Vec3 truth(80000.0, 179.8 * kDegToRad, 0.1);  // distorting crosses +-180 deg
  const Vec3 y = model.distort(truth, b);
  EXPECT_LT(y[kAzimuth], 0.0);  // wrapped into (-pi, pi]
  const Vec3 back = model.correct(y, b);
  EXPECT_NEAR(back[kRange], truth[kRange], 1e-9);
  EXPECT_NEAR(wrapAngle(back[kAzimuth] - truth[kAzimuth]), 0.0, 1e-12);
  EXPECT_NEAR(back[kElevation], truth[kElevation], 1e-12);
}

TEST(AdditivePolarBias, JacobiansMatchCentralDifferences) {
  const AdditivePolarBias model;
  const Vec3 y(60000.0, 0.7, 0.05);
  const BiasVec b = test::bias(20.0, 0.01, -0.004, -3e-4, 0.4);
  Mat3B J_c, J_d;
  model.correct(y, b, &J_c);
  model.distort(y, b, &J_d);
  const BiasVec step = test::bias(1e-2, 1e-7, 1e-7, 1e-6, 1e-3);
  const Mat3B num_c = test::numericJacobian<3, kBiasDim>(
      [&](const BiasVec& x) { return model.correct(y, x); }, b, step);
  const Mat3B num_d = test::numericJacobian<3, kBiasDim>(
      [&](const BiasVec& x) { return model.distort(y, x); }, b, step);
  // Column by column, relative to the column: the range gain's is the range (6e4 m); the time
  // offset's is zero (it moves the target, eq. 4c).
  for (int k = 0; k < kBiasDim; ++k) {
    EXPECT_LT((J_c - num_c).col(k).norm(), 1e-7 * (1.0 + J_c.col(k).norm())) << k;
    EXPECT_LT((J_d - num_d).col(k).norm(), 1e-7 * (1.0 + J_d.col(k).norm())) << k;
  }
  // d(measured)/d(true polar): the gain scales the range.
  Mat3 J_t;
  model.distort(y, b, nullptr, &J_t);
  const Mat3 num_t = test::numericJacobian<3, 3>([&](const Vec3& x) { return model.distort(x, b); },
                                                 y, Vec3(1.0, 1e-6, 1e-6));
  EXPECT_LT((J_t - num_t).norm(), 1e-9);
  EXPECT_DOUBLE_EQ(J_t(kRange, kRange), 1.0 - 3e-4);
}

TEST(AdditivePolarBias, RangeGainScalesTheTrueRange) {
  // Eq. 4b by hand: 2e-4 of 100 km is 20 m, on top of the 50 m offset; angles untouched.
  const AdditivePolarBias model;
  const Vec3 truth(100000.0, 0.5, 0.02);
  const Vec3 y = model.distort(truth, test::bias(50.0, 0.0, 0.0, 2e-4));
  EXPECT_NEAR(y[kRange], 100070.0, 1e-9);
  EXPECT_EQ(y[kAzimuth], truth[kAzimuth]);
  EXPECT_EQ(y[kElevation], truth[kElevation]);
  EXPECT_NEAR(model.correct(y, test::bias(50.0, 0.0, 0.0, 2e-4))[kRange], 100000.0, 1e-9);
}

TEST(AdditivePolarBias, ComponentNames) {
  EXPECT_EQ(biasComponentName(kRange), "range");
  EXPECT_EQ(biasComponentName(kAzimuth), "azimuth");
  EXPECT_EQ(biasComponentName(kElevation), "elevation");
  EXPECT_EQ(biasComponentName(kRangeGain), "range_gain");
  EXPECT_EQ(componentUnits(Measures::kRangeAzimuthElevation, kRangeGain).key, "range_gain");
}

}  // namespace
}  // namespace radreg
