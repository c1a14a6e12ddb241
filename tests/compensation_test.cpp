#include "radreg/engine/compensation.hpp"

#include <gtest/gtest.h>

#include "test_util.hpp"

namespace radreg {
namespace {

BiasEstimate estimateOf(const PairVec& mean, const std::vector<bool>& applied) {
  BiasEstimate e;
  e.status = SolveStatus::kObservable;
  e.mean = mean;
  e.sigma = VecX::Constant(2 * kBiasDim, 1e-6);
  e.observable.assign(2 * kBiasDim, true);
  e.applied = applied;
  return e;
}

TEST(Compensation, RemovesOnlyAppliedComponents) {
  const AdditivePolarBias model;
  PairVec b;
  b << test::bias(10.0, 0.01, 0.02), test::bias(50.0, -0.005, 0.005);
  // Every component applied except the second radar's azimuth.
  std::vector<bool> applied(2 * kBiasDim, true);
  applied[kBiasDim + kAzimuth] = false;
  const BiasEstimate e = estimateOf(b, applied);
  const Report rep{1, 0, Vec3(70000.0, 1.0, 0.1)};
  const Vec3 c = compensateReport(model, e, rep);
  EXPECT_DOUBLE_EQ(c[kRange], 70000.0 - 50.0);
  EXPECT_DOUBLE_EQ(c[kAzimuth], 1.0);  // not applied: left as measured
  EXPECT_DOUBLE_EQ(c[kElevation], 0.1 - 0.005);
}

TEST(Compensation, BiasedReportBecomesTheTruth) {
  const AdditivePolarBias model;
  PairVec b;
  b << BiasVec::Zero(), test::bias(50.0, -0.3 * kDegToRad, 0.3 * kDegToRad, 2e-4);
  const Vec3 truth(90000.0, -3.1, 0.05);
  Scan scan;
  scan.reports = {{1, 4, model.distort(truth, b.tail<kBiasDim>())}, {5, 4, truth}};
  const Scan out =
      compensateScan(model, estimateOf(b, std::vector<bool>(2 * kBiasDim, true)), scan);
  EXPECT_LT((out.reports[0].polar - truth).norm(), 1e-9);
  EXPECT_EQ(out.reports[1].polar, truth);  // radar outside the estimate: copied
}

TEST(Compensation, ATimeOffsetMovesTheTimeNotTheReport) {
  // Eq. 4c: a report stamped t was measured at t - tau; its polar values stay as measured.
  const AdditivePolarBias model;
  PairVec b;
  b << BiasVec::Zero(), test::bias(0.0, 0.0, 0.0, 0.0, 0.5);
  std::vector<bool> applied(2 * kBiasDim, true);
  const Report rep{1, 0, Vec3(70000.0, 1.0, 0.1)};
  EXPECT_EQ(compensateReport(model, estimateOf(b, applied), rep), rep.polar);
  EXPECT_DOUBLE_EQ(compensatedTime(estimateOf(b, applied), 1, 100.0), 99.5);
  EXPECT_DOUBLE_EQ(compensatedTime(estimateOf(b, applied), 0, 100.0), 100.0);
  applied[kBiasDim + kTimeOffset] = false;  // not applied: the stamp stands
  EXPECT_DOUBLE_EQ(compensatedTime(estimateOf(b, applied), 1, 100.0), 100.0);
  EXPECT_DOUBLE_EQ(compensatedTime(estimateOf(b, applied), 7, 100.0), 100.0);  // outside
}

}  // namespace
}  // namespace radreg
