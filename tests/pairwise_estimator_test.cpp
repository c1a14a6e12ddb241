#include "radreg/engine/pairwise_estimator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/QR>

#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "radreg/sim/simulator.hpp"
#include "test_util.hpp"

namespace radreg {
namespace {

const auto kModel = std::make_shared<const AdditivePolarBias>();

sim::Scenario paper5km() { return sim::loadScenario(test::scenarioPath("paper-4.2-L5km.yaml")); }

PairVec stackedTruth(const sim::Scenario& sc) { return sc.trueBias(); }

// The pair's additive components (range, azimuth, elevation of each radar), by index into the
// pair's biases: the range gains are not estimated by default.
constexpr int kAdd[6] = {0, 1, 2, kBiasDim, kBiasDim + 1, kBiasDim + 2};
Mat36 additiveColumns(const Mat3P& H) {
  Mat36 out;
  for (int i = 0; i < 6; ++i) out.col(i) = H.col(kAdd[i]);
  return out;
}

TEST(LinearizePair, HIsMinusTheJacobianOfTheResidual) {
  const sim::Scenario sc = paper5km();
  const auto sites = sc.sites();
  const Vec3 p(40000.0, 70000.0, 9000.0);
  PairVec b_lin;
  b_lin << test::bias(30.0, 0.002, -0.003, 1e-4), test::bias(-20.0, 0.004, 0.001, -2e-4);
  const Vec3 ya = polarFromEnu(p - sites[0].position) + Vec3(10.0, 0.001, -0.002);
  const Vec3 yb = polarFromEnu(p - sites[1].position) + Vec3(-25.0, -0.003, 0.004);
  for (JacobianPoint point : {JacobianPoint::kMeasured, JacobianPoint::kFused}) {
    const PairLinearization lin = linearizePair(sites[0], sites[1], *kModel, ya, yb, b_lin, point);
    PairVec step;
    step << test::bias(0.01, 1e-7, 1e-7, 1e-9, 1e-3), test::bias(0.01, 1e-7, 1e-7, 1e-9, 1e-3);
    const Mat3P num = test::numericJacobian<3, 2 * kBiasDim>(
        [&](const PairVec& b) {
          return linearizePair(sites[0], sites[1], *kModel, ya, yb, b, point).residual;
        },
        b_lin, step);
    // At the corrected reports H is the Jacobian of the plain conversion (eq. 2); the residual
    // also carries the unbiased-conversion factor exp(s^2/2) ~ 1 + 1.4e-5 per angle (eq. 2b),
    // hence 1e-4. At the fused point (a few hundred metres away here) J differs by its change
    // over that distance.
    const double tol = point == JacobianPoint::kMeasured ? 1e-4 : 2e-2;
    EXPECT_LT((lin.H + num).norm(), tol * lin.H.norm()) << toString(point) << "\n"
                                                        << lin.H << "\n"
                                                        << -num;
    EXPECT_LT((lin.R - lin.R.transpose()).norm(), 1e-9 * lin.R.norm());
  }
}

template <int Width>
void expectCompactBlocksGiveTheFullWidthBits() {
  // The pair units keep the four components per radar that the model's Jacobian involves
  // (BiasModel::jacobianWidth), the pairwise estimator the three it estimates: each entry
  // must be the full-width product's own sum, to the bit, on top of the information there.
  SCOPED_TRACE(Width);
  const sim::Scenario sc = paper5km();
  const auto sites = sc.sites();
  ASSERT_EQ(kModel->jacobianWidth(), kNarrowBiasWidth);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n;
  PairMat Y_full = PairMat::Zero();
  PairVec y_full = PairVec::Zero();
  PairBlockMat<Width> Y = PairBlockMat<Width>::Zero();
  PairBlockVec<Width> y = PairBlockVec<Width>::Zero();
  double cost_full = 0.0, cost = 0.0;
  for (int m = 0; m < 2000; ++m) {
    const Vec3 p(60000.0 * n(rng), 100000.0 + 30000.0 * n(rng), 6000.0 + 2000.0 * n(rng));
    PairVec b_lin;  // gains too; the time offsets zero, as never estimated here
    b_lin << test::bias(30.0 * n(rng), 0.002 * n(rng), 0.002 * n(rng), 1e-4 * n(rng)),
        test::bias(30.0 * n(rng), 0.002 * n(rng), 0.002 * n(rng), 1e-4 * n(rng));
    const Vec3 ya = polarFromEnu(p - sites[0].position) + Vec3(50.0 * n(rng), 0.005 * n(rng), 0.0);
    const Vec3 yb = polarFromEnu(p - sites[1].position) + Vec3(50.0 * n(rng), 0.0, 0.005 * n(rng));
    const JacobianPoint point = m % 2 ? JacobianPoint::kFused : JacobianPoint::kMeasured;
    const PairLinearization lin = linearizePair(sites[0], sites[1], *kModel, ya, yb, b_lin, point);
    addPseudoMeasurement(lin, b_lin, Y_full, y_full, &cost_full);
    addPseudoMeasurement<Width>(lin, b_lin, Y, y, &cost);
    ASSERT_TRUE(compactPair<Width>(Y_full) == Y) << "after " << m + 1;
    ASSERT_TRUE(compactPair<Width>(y_full) == y) << "after " << m + 1;
    ASSERT_EQ(cost, cost_full);
  }
  // Past the width: zero in the full product (the time offsets' column is zero), or left out.
  if (Width == kNarrowBiasWidth) {
    EXPECT_TRUE(expandPair<Width>(Y) == Y_full);
    EXPECT_TRUE(expandPair<Width>(y) == y_full);
  }
}

TEST(PairwiseEstimator, CompactBlocksGiveTheFullWidthBits) {
  expectCompactBlocksGiveTheFullWidthBits<kPolarDim>();
  expectCompactBlocksGiveTheFullWidthBits<kNarrowBiasWidth>();
}

TEST(PairwiseEstimator, RecursiveEqualsBatchLeastSquares) {
  // The seed's literal recipe is linear in b (Jacobians at the raw reports, linearised at
  // zero), so streaming information, batch least squares on the stacked whitened system and the
  // seed's covariance-form recursion (eqs. 23-25 of the paper) must agree.
  const sim::Scenario sc = paper5km();
  std::mt19937_64 rng(11);
  const sim::SimulatedRun run = sim::simulateRun(sc, *kModel, rng);
  const auto sites = sc.sites();
  PairwiseEstimator est(sites, {0, 1}, kModel, PairwiseOptions::seedLiteral());
  std::vector<Mat36> Hs;
  std::vector<Vec3> zs;
  std::vector<Mat3> Rs;
  for (std::size_t k = 0; k < 30; ++k) {
    const Scan& scan = run.scans[k];
    est.addScan(scan);
    const std::size_t n = sc.targets.size();
    for (std::size_t t = 0; t < n; ++t) {
      const PairLinearization lin =
          linearizePair(sites[0], sites[1], *kModel, scan.reports[t].polar,
                        scan.reports[n + t].polar, PairVec::Zero(), JacobianPoint::kMeasured,
                        /*unbiased_conversion=*/false);
      Hs.push_back(additiveColumns(lin.H));
      zs.push_back(lin.residual);
      Rs.push_back(lin.R);
    }
  }
  const BiasEstimate e = est.estimate();
  ASSERT_EQ(e.status, SolveStatus::kObservable);

  // Batch: whiten each block with the Cholesky factor of its R and solve by QR.
  const int rows = 3 * static_cast<int>(Hs.size());
  MatX A(rows, 6);
  VecX rhs(rows);
  for (std::size_t i = 0; i < Hs.size(); ++i) {
    const Mat3 Linv = Rs[i].llt().matrixL().solve(Mat3::Identity());
    A.middleRows<3>(3 * static_cast<int>(i)) = Linv * Hs[i];
    rhs.segment<3>(3 * static_cast<int>(i)) = Linv * zs[i];
  }
  const VecX b_batch = A.colPivHouseholderQr().solve(rhs);
  const MatX P_batch = (A.transpose() * A).inverse();

  for (int i = 0; i < 6; ++i) {
    const double sd = std::sqrt(P_batch(i, i));
    EXPECT_NEAR(e.mean[kAdd[i]], b_batch[i], 1e-6 * sd) << "component " << i;
    EXPECT_NEAR(e.sigma[kAdd[i]], sd, 1e-6 * sd);
  }
  EXPECT_EQ(e.mean[kRangeGain], 0.0);  // not estimated
  EXPECT_EQ(e.sigma[kBiasDim + kRangeGain], 0.0);

  // The seed's covariance-form recursion needs a prior: P0 = (100 sigma)^2 per component. It
  // must equal batch least squares with that prior as extra rows (Joseph form for stability).
  VecX s(6);
  s << sites[0].sigma, sites[1].sigma;
  const VecX prior_sd = 100.0 * s;
  MatX Ap(rows + 6, 6);
  VecX rhs_p(rows + 6);
  Ap << A, MatX(prior_sd.cwiseInverse().asDiagonal());
  rhs_p << rhs, VecX::Zero(6);
  const VecX b_prior = Ap.colPivHouseholderQr().solve(rhs_p);
  Vec6 b_rls = Vec6::Zero();
  Mat6 P = prior_sd.cwiseAbs2().asDiagonal();
  for (std::size_t i = 0; i < Hs.size(); ++i) {
    const Eigen::Matrix<double, 6, 3> K =
        P * Hs[i].transpose() * (Hs[i] * P * Hs[i].transpose() + Rs[i]).inverse();
    b_rls += K * (zs[i] - Hs[i] * b_rls);
    const Mat6 IKH = Mat6::Identity() - K * Hs[i];
    P = IKH * P * IKH.transpose() + K * Rs[i] * K.transpose();
  }
  for (int i = 0; i < 6; ++i) {
    const double sd = std::sqrt(P_batch(i, i));
    EXPECT_NEAR(b_rls[i], b_prior[i], 1e-6 * sd) << "component " << i;
    // The vague prior moves the estimate by far less than its uncertainty.
    EXPECT_NEAR(b_prior[i], b_batch[i], 0.01 * sd) << "component " << i;
  }
}

TEST(PairwiseEstimator, NearNoiseFreeRecoversTheBiases) {
  // Noise 1e-6 of the nominal sensor: what remains is the linearisation, which the fused,
  // re-linearised estimator removes; the error must be below 1e-3 of the nominal sigma.
  sim::Scenario sc = paper5km();
  const Vec3 nominal = sc.radars[0].sigma;
  sc.radars[0].bias = test::bias(-30.0, 0.2 * kDegToRad, -0.1 * kDegToRad);
  for (auto& r : sc.radars) r.sigma = nominal * 1e-6;
  std::mt19937_64 rng(5);
  const sim::SimulatedRun run = sim::simulateRun(sc, *kModel, rng);
  PairwiseEstimator est(sc.sites(), {0, 1}, kModel);
  for (const Scan& scan : run.scans) est.addScan(scan);
  const BiasEstimate e = est.estimate();
  ASSERT_EQ(e.status, SolveStatus::kObservable);
  const PairVec truth = stackedTruth(sc);
  for (int i : kAdd)
    EXPECT_LT(std::abs(e.mean[i] - truth[i]), 1e-3 * nominal[i % kBiasDim]) << "component " << i;
  for (int i : kAdd) EXPECT_TRUE(e.applied[i]) << i;
}

TEST(PairwiseEstimator, LargeBiasesNeedRelinearisation) {
  // Pitfall 2: 500 m, 1.5 deg, 0.5 deg. Noise-free, so any error is linearisation error.
  sim::Scenario sc = paper5km();
  const Vec3 nominal = sc.radars[0].sigma;
  sc.radars[1].bias = test::bias(500.0, 1.5 * kDegToRad, 0.5 * kDegToRad);
  for (auto& r : sc.radars) r.sigma = nominal * 1e-6;
  std::mt19937_64 rng(5);
  const sim::SimulatedRun run = sim::simulateRun(sc, *kModel, rng);
  PairwiseEstimator relin(sc.sites(), {0, 1}, kModel);
  PairwiseOptions fixed;
  fixed.relinearize = false;
  PairwiseEstimator once(sc.sites(), {0, 1}, kModel, fixed);
  for (const Scan& scan : run.scans) {
    relin.addScan(scan);
    once.addScan(scan);
  }
  const PairVec truth = stackedTruth(sc);
  const VecX err_relin = relin.estimate().mean - truth;
  const VecX err_once = once.estimate().mean - truth;
  for (int i : kAdd) {
    EXPECT_LT(std::abs(err_relin[i]), 1e-3 * nominal[i % kBiasDim]) << "component " << i;
  }
  // Linearised at zero only, the 1.5 deg rotation leaves an error far above that.
  double worst = 0.0;
  for (int i : kAdd) worst = std::max(worst, std::abs(err_once[i]) / nominal[i % kBiasDim]);
  EXPECT_GT(worst, 1e-2);
}

TEST(PairwiseEstimator, CoLocatedRadarsAreUnobservableAndNotApplied) {
  sim::Scenario sc = paper5km();
  sc.radars[0].position = sc.radars[1].position;
  std::mt19937_64 rng(2);
  const sim::SimulatedRun run = sim::simulateRun(sc, *kModel, rng);
  PairwiseEstimator est(sc.sites(), {0, 1}, kModel);
  for (const Scan& scan : run.scans) est.addScan(scan);
  const BiasEstimate e = est.estimate();
  EXPECT_EQ(e.status, SolveStatus::kUnobservable) << e.briefReport();
  EXPECT_TRUE(e.mean.allFinite());
  for (int i : kAdd) {
    EXPECT_FALSE(e.observable[i]);
    EXPECT_FALSE(e.applied[i]);
  }
  // The difference of the biases is still seen, and the two radars' gains and time offsets
  // are fixed (known).
  EXPECT_EQ(e.rank, 3 + 2 * 2);
}

TEST(PairwiseEstimator, EveryReportIsUsedOrRejectedWithAReason) {
  const sim::Scenario sc = paper5km();
  auto sites = sc.sites();
  sites.push_back({"R3", Vec3(0, 10000, 0), sites[0].sigma});
  PairwiseEstimator est(sites, {0, 1}, kModel);
  const Vec3 good(50000.0, 0.5, 0.05);
  Scan scan;
  scan.time_s = 4.0;
  scan.reports = {
      {0, 1, good},
      {1, 1, good},  // a pair: used
      {0, 2, good},  // unpaired
      {0, 3, good},
      {0, 3, good},
      {1, 3, good},                             // radar 0 twice: duplicate
      {1, 4, Vec3(-5.0, 0.1, 0.1)},             // negative range: invalid
      {1, 5, Vec3(5000.0, std::nan(""), 0.1)},  // NaN: invalid
      {7, 1, good},                             // no radar 7
      {2, 1, good},                             // R3 is not in this pair
  };
  est.addScan(scan);
  const IntakeCounts& c = est.intake();
  EXPECT_EQ(c.received, 10);
  EXPECT_EQ(c.used, 2);
  EXPECT_EQ(c.rejected_unpaired, 1);
  EXPECT_EQ(c.rejected_duplicate, 3);
  EXPECT_EQ(c.rejected_invalid, 2);
  EXPECT_EQ(c.rejected_unknown_radar, 1);
  EXPECT_EQ(c.rejected_not_in_unit, 1);
  EXPECT_EQ(c.used + c.rejected(), c.received);
  EXPECT_NE(c.summary().find("3 duplicate"), std::string::npos) << c.summary();
  EXPECT_EQ(est.information().measurements, 1);
}

TEST(PairwiseEstimator, StreamEstimateIsReadableAtAnyTime) {
  const sim::Scenario sc = paper5km();
  std::mt19937_64 rng(3);
  const sim::SimulatedRun run = sim::simulateRun(sc, *kModel, rng);
  PairwiseEstimator est(sc.sites(), {0, 1}, kModel);
  EXPECT_EQ(est.estimate().status, SolveStatus::kNoData);
  double previous_trace = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < 40; ++k) {
    est.addScan(run.scans[k]);
    const BiasEstimate e = est.estimate();
    if (e.status != SolveStatus::kObservable) continue;
    VecX s(2 * kBiasDim);
    s << biasScale(sc.radars[0].sigma), biasScale(sc.radars[1].sigma);
    const double trace =
        (s.cwiseInverse().asDiagonal() * e.covariance * s.cwiseInverse().asDiagonal()).trace();
    EXPECT_LE(trace, previous_trace * (1.0 + 1e-9)) << "scan " << k;  // information only grows
    previous_trace = trace;
  }
  EXPECT_TRUE(std::isfinite(previous_trace));
}

TEST(PairwiseEstimator, BadConstructionThrowsInputError) {
  const auto sites = paper5km().sites();
  EXPECT_THROW(PairwiseEstimator(sites, {0, 0}, kModel), InputError);
  EXPECT_THROW(PairwiseEstimator(sites, {0, 2}, kModel), InputError);
  EXPECT_THROW(PairwiseEstimator(sites, {0, 1}, nullptr), InputError);
  auto bad = sites;
  bad[1].sigma[kAzimuth] = -1.0;
  try {
    PairwiseEstimator(bad, {0, 1}, kModel);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "radars[1].sigma.azimuth");
    EXPECT_NE(std::string(e.what()).find("got -1"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace radreg
