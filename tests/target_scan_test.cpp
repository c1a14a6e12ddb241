#include "radreg/engine/target_scan.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "radreg/engine/geometry.hpp"
#include "radreg/engine/information.hpp"
#include "radreg/engine/solver.hpp"
#include "test_util.hpp"

namespace radreg {
namespace {

const AdditivePolarBias kModel;

std::vector<RadarSite> threeSites() {
  const Vec3 sigma(50.0, 0.3 * kDegToRad, 0.3 * kDegToRad);
  return {{"A", Vec3(-20000, 0, 0), sigma},
          {"B", Vec3(20000, 0, 0), sigma * 1.5},
          {"C", Vec3(0, 30000, 100), sigma}};
}

std::vector<Report> reportsOf(const std::vector<RadarSite>& sites, const Vec3& p, const VecX& b) {
  std::vector<Report> out;
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const auto r = static_cast<RadarIndex>(i);
    Vec3 y =
        kModel.distort(polarFromEnu(p - sites[i].position), b.segment<kBiasDim>(biasOffset(r)));
    y += Vec3(13.0, 0.0007, -0.0004) * (i % 2 ? 1.0 : -1.0);  // some "noise"
    out.push_back({r, 7, y});
  }
  return out;
}

LocalInformation emptyLocal(std::vector<RadarIndex> radars) {
  LocalInformation li;
  li.radars = radars;
  li.Y = MatX::Zero(kBiasDim * static_cast<int>(radars.size()),
                    kBiasDim * static_cast<int>(radars.size()));
  li.y = VecX::Zero(li.Y.rows());
  return li;
}

TEST(TargetScan, TwoRadarsEqualThePseudoMeasurement) {
  const auto sites = threeSites();
  VecX b = VecX::Zero(3 * kBiasDim);
  b << test::bias(10, 0.001, -0.002, 1e-4), test::bias(-30, 0.003, 0.001, -2e-4), BiasVec::Zero();
  const auto reps = reportsOf(sites, Vec3(30000, 80000, 8000), b);
  const VecX b_lin = 0.5 * b;
  for (JacobianPoint point : {JacobianPoint::kFused, JacobianPoint::kMeasured}) {
    LocalInformation li = emptyLocal({0, 1});
    addTargetScanInformation(sites, kModel, std::vector<const Report*>{&reps[0], &reps[1]},
                             std::nullopt, b_lin, point, li);
    PairVec bl;
    bl << b_lin.head<kBiasDim>(), b_lin.segment<kBiasDim>(kBiasDim);
    const PairLinearization lin =
        linearizePair(sites[0], sites[1], kModel, reps[0].polar, reps[1].polar, bl, point);
    const PairMat Y = lin.H.transpose() * lin.R.inverse() * lin.H;
    const PairVec y = lin.H.transpose() * lin.R.inverse() * (lin.residual + lin.H * bl);
    EXPECT_LT((li.Y - MatX(Y)).norm(), 1e-9 * Y.norm()) << toString(point);
    EXPECT_LT((li.y - VecX(y)).norm(), 1e-9 * y.norm()) << toString(point);
  }
}

TEST(TargetScan, ThreeRadarsEqualTheJointSolutionWithPositionEliminated) {
  // Eq. 13 against brute force: the information on [p; b] from three reports, inverted, must
  // give the same bias covariance as the inverse of the Schur complement (with a prior on b to
  // make the brute-force system invertible).
  const auto sites = threeSites();
  constexpr int nb = 3 * kBiasDim, n = 3 + nb;
  const VecX b = VecX::Zero(nb);
  const auto reps = reportsOf(sites, Vec3(10000, 60000, 5000), b);
  LocalInformation li = emptyLocal({0, 1, 2});
  addTargetScanInformation(sites, kModel, std::vector<const Report*>{&reps[0], &reps[1], &reps[2]},
                           std::nullopt, b, JacobianPoint::kMeasured, li);
  // In noise-normalised units (eq. 8): in metres and radians the gains' columns (of order the
  // range) leave the brute-force inverse too ill-conditioned to compare.
  const VecX s = noiseScale(sites);
  MatX F = MatX::Zero(n, n);
  for (int i = 0; i < 3; ++i) {
    Mat3 J;
    const Vec3 c = reps[i].polar;
    enuFromPolar(c, &J);
    const Mat3 W = convertedCovariance(J, sites[i].sigma).inverse();
    // d report / d bias at zero bias: the offsets, and the range gain times the range (eq. 4b).
    Mat3B D = Mat3B::Zero();
    D.leftCols<3>() = Mat3::Identity();
    D(kRange, kRangeGain) = c[kRange];
    MatX G = MatX::Zero(3, n);
    G.leftCols<3>() = Mat3::Identity();
    G.block<3, kBiasDim>(0, 3 + kBiasDim * i) =
        J * D * s.segment<kBiasDim>(kBiasDim * i).asDiagonal();
    F += G.transpose() * W * G;
  }
  MatX prior = MatX::Zero(n, n);
  prior.bottomRightCorner(nb, nb) = 1e-6 * MatX::Identity(nb, nb);
  const MatX P = (F + prior).inverse().bottomRightCorner(nb, nb);
  const MatX P_schur =
      (s.asDiagonal() * li.Y * s.asDiagonal() + 1e-6 * MatX::Identity(nb, nb)).inverse();
  EXPECT_LT((P - P_schur).norm(), 1e-6 * P.norm());
  // Rank: three reports (9 numbers) minus the position (3) leave 6 directions of 12.
  Eigen::SelfAdjointEigenSolver<MatX> eig(li.Y);
  EXPECT_LT(eig.eigenvalues()[nb - 7], 1e-9 * eig.eigenvalues()[nb - 1]);
  EXPECT_GT(eig.eigenvalues()[nb - 6], 1e-9 * eig.eigenvalues()[nb - 1]);
}

TEST(TargetScan, CooperativeReferenceMakesOneRadarObservable) {
  const auto sites = threeSites();
  const VecX b = VecX::Zero(3 * kBiasDim);
  const Vec3 p(10000, 60000, 5000);
  const auto reps = reportsOf(sites, p, b);
  LocalInformation li = emptyLocal({0});
  addTargetScanInformation(sites, kModel, std::vector<const Report*>{&reps[0]},
                           ReferencePosition{p, 30.0}, b, JacobianPoint::kFused, li);
  // All three offsets of radar A seen (its range gain only with targets at other ranges).
  Eigen::SelfAdjointEigenSolver<Mat3> eig(li.Y.topLeftCorner<3, 3>());
  EXPECT_GT(eig.eigenvalues()[0], 0.0);
  // With its range gain estimated as well, one report cannot tell the gain from the offset:
  // both are unobservable, the angles still seen.
  BiasInformation info(3);
  mergeLocal(li, info);
  std::vector<bool> fixed(3 * kBiasDim, true);
  for (int k = 0; k < kBiasDim; ++k) fixed[static_cast<std::size_t>(k)] = false;
  const BiasEstimate e = solveBias(info, sites, fixed);
  EXPECT_EQ(e.status, SolveStatus::kPartiallyObservable);
  EXPECT_FALSE(e.observable[kRange]);
  EXPECT_FALSE(e.observable[kRangeGain]);
  EXPECT_TRUE(e.observable[kAzimuth]);
  EXPECT_TRUE(e.observable[kElevation]);
}

TEST(TargetScan, MergeLocalAddsBlocksAtTheRadarsOffsets) {
  LocalInformation li = emptyLocal({0, 2});
  li.Y.setConstant(1.0);
  li.y.setConstant(2.0);
  li.measurements = 3;
  BiasInformation info(3);
  mergeLocal(li, info);
  constexpr int d = kBiasDim;
  EXPECT_EQ((info.Y.block<d, d>(0, 2 * d).sum()), d * d);
  EXPECT_EQ((info.Y.block<d, d>(d, d).sum()), 0.0);
  EXPECT_EQ(info.y.segment<d>(2 * d).sum(), 2.0 * d);
  EXPECT_EQ(info.measurements, 3);
}

}  // namespace
}  // namespace radreg
