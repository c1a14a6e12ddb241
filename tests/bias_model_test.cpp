#include "radreg/engine/bias_model.hpp"

#include <gtest/gtest.h>

#include "radreg/engine/geometry.hpp"
#include "test_util.hpp"

namespace radreg {
namespace {

TEST(AdditivePolarBias, CorrectUndoesDistortAcrossAzimuthWrap) {
  const AdditivePolarBias model;
  const BiasVec b(50.0, 0.4 * kDegToRad, -0.3 * kDegToRad);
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
  const BiasVec b(20.0, 0.01, -0.004);
  Mat3B J_c, J_d;
  model.correct(y, b, &J_c);
  model.distort(y, b, &J_d);
  const BiasVec step(1e-2, 1e-7, 1e-7);
  const Mat3B num_c = test::numericJacobian<3, kBiasDim>(
      [&](const BiasVec& x) { return model.correct(y, x); }, b, step);
  const Mat3B num_d = test::numericJacobian<3, kBiasDim>(
      [&](const BiasVec& x) { return model.distort(y, x); }, b, step);
  EXPECT_LT((J_c - num_c).norm(), 1e-7);
  EXPECT_LT((J_d - num_d).norm(), 1e-7);
}

TEST(AdditivePolarBias, ComponentNames) {
  EXPECT_EQ(biasComponentName(kRange), "range");
  EXPECT_EQ(biasComponentName(kAzimuth), "azimuth");
  EXPECT_EQ(biasComponentName(kElevation), "elevation");
}

}  // namespace
}  // namespace radreg
