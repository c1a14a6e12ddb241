#include "radreg/engine/solver.hpp"
#include "radreg/engine/prior.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <Eigen/LU>

#include "radreg/engine/error.hpp"

namespace radreg {
namespace {

constexpr int kN = 2 * kBiasDim;  // two radars' components, range gains included

std::vector<RadarSite> twoSites() {
  const Vec3 sigma(50.0, 0.3 * kDegToRad, 0.3 * kDegToRad);
  return {{"A", Vec3::Zero(), sigma}, {"B", Vec3(5000, 0, 0), sigma}};
}

// The solver on every component (the default leaves the range gains out).
BiasEstimate solveAll(const BiasInformation& info, const std::vector<RadarSite>& sites,
                      const ObservabilityOptions& options = {}) {
  return solveBias(info, sites, std::vector<bool>(static_cast<std::size_t>(info.dim()), false),
                   options);
}

// A random symmetric positive definite information in noise-normalised units.
BiasInformation randomInformation(const std::vector<RadarSite>& sites, unsigned seed) {
  std::srand(seed);
  BiasInformation info(2);
  const MatX A = MatX::Random(kN, kN);
  const VecX s = noiseScale(sites);
  info.Y = s.cwiseInverse().asDiagonal() * (A * A.transpose() + kN * MatX::Identity(kN, kN)) *
           s.cwiseInverse().asDiagonal();
  info.y = info.Y * (s.cwiseProduct(VecX::Random(kN)) * 10.0);
  return info;
}

TEST(Solver, FullRankIsTheInverse) {
  const auto sites = twoSites();
  const BiasInformation info = randomInformation(sites, 3);
  const BiasEstimate e = solveAll(info, sites);
  ASSERT_EQ(e.status, SolveStatus::kObservable);
  EXPECT_EQ(e.rank, kN);
  const MatX P = info.Y.inverse();
  const VecX b = P * info.y;
  for (int i = 0; i < kN; ++i) {
    EXPECT_NEAR(e.mean[i], b[i], 1e-9 * std::abs(b[i]) + 1e-15);
    EXPECT_NEAR(e.sigma[i], std::sqrt(P(i, i)), 1e-9 * std::sqrt(P(i, i)));
    EXPECT_TRUE(e.observable[i]);
  }
  EXPECT_TRUE(std::isfinite(e.condition));
  EXPECT_GE(e.condition, 1.0);
}

TEST(Solver, TheDefaultFixesTheRangeGainsAndTimeOffsets) {
  // Not asked for, a range gain or time offset is known to be zero (RadarPrior's default): the
  // offsets are the solution with their rows and columns removed.
  const auto sites = twoSites();
  const BiasInformation info = randomInformation(sites, 3);
  const BiasEstimate e = solveBias(info, sites);
  ASSERT_EQ(e.status, SolveStatus::kObservable);
  std::vector<int> free;
  for (int i = 0; i < kN; ++i)
    if (!isOptionalComponent(i % kBiasDim)) free.push_back(i);
  MatX Yf(free.size(), free.size());
  VecX yf(free.size());
  for (std::size_t a = 0; a < free.size(); ++a) {
    yf[a] = info.y[free[a]];
    for (std::size_t c = 0; c < free.size(); ++c) Yf(a, c) = info.Y(free[a], free[c]);
  }
  const VecX b = Yf.inverse() * yf;
  for (std::size_t a = 0; a < free.size(); ++a)
    EXPECT_NEAR(e.mean[free[a]], b[a], 1e-9 * std::abs(b[a]) + 1e-15);
  for (int r = 0; r < 2; ++r)
    for (const int k : {kRangeGain, kTimeOffset}) {
      EXPECT_EQ(e.mean[kBiasDim * r + k], 0.0);
      EXPECT_EQ(e.sigma[kBiasDim * r + k], 0.0);
      EXPECT_FALSE(e.applied[kBiasDim * r + k]);
    }
}

TEST(Solver, NoDataIsAStatusNotAThrow) {
  const auto sites = twoSites();
  const BiasEstimate e = solveBias(BiasInformation(2), sites);
  EXPECT_EQ(e.status, SolveStatus::kNoData);
  for (int i = 0; i < kN; ++i) EXPECT_FALSE(e.applied[i]);
}

TEST(Solver, OnlyTheDifferenceObservedIsUnobservable) {
  // Two co-located radars: H = [J, -J], so Y = [M, -M; -M, M] and only b_A - b_B is seen.
  const auto sites = twoSites();
  BiasInformation info(2);
  MatB M = MatB::Random();
  // In noise-normalised units of order one: some reports' worth (both radars have one sigma).
  const MatB Ni = biasScale(sites[0]).cwiseInverse().asDiagonal();
  M = Ni * (M * M.transpose() + MatB::Identity()) * Ni;
  info.Y << M, -M, -M, M;
  info.y.setRandom();
  info.y.tail<kBiasDim>() = -info.y.head<kBiasDim>();
  const BiasEstimate e = solveAll(info, sites);
  EXPECT_EQ(e.status, SolveStatus::kUnobservable);
  EXPECT_EQ(e.rank, kBiasDim);
  EXPECT_FALSE(std::isfinite(e.condition));
  for (int i = 0; i < kN; ++i) {
    EXPECT_FALSE(e.observable[i]);
    EXPECT_FALSE(e.applied[i]);
    EXPECT_TRUE(std::isinf(e.sigma[i]));
    EXPECT_TRUE(std::isfinite(e.mean[i]));
  }
  EXPECT_NE(e.briefReport().find("unobservable"), std::string::npos);
}

TEST(Solver, RoundOffIsNoInformationAndAzimuthsAreWrapped) {
  const auto sites = twoSites();
  const VecX scale = noiseScale(sites);
  // Full rank, but along one direction only 1e-6 of a report's worth: that direction is
  // unobservable however small the others are (the relative cut-off alone would keep it).
  BiasInformation info = randomInformation(sites, 5);
  Eigen::SelfAdjointEigenSolver<MatX> eig(scale.asDiagonal() * info.Y * scale.asDiagonal());
  VecX lambda = eig.eigenvalues();
  lambda[0] = 1e-6;
  ASSERT_GT(lambda[0], ObservabilityOptions{}.rank_tolerance * lambda[kN - 1]);
  const MatX Yn = eig.eigenvectors() * lambda.asDiagonal() * eig.eigenvectors().transpose();
  info.Y = scale.cwiseInverse().asDiagonal() * Yn * scale.cwiseInverse().asDiagonal();
  const BiasEstimate e = solveAll(info, sites);
  EXPECT_EQ(e.rank, kN - 1);
  EXPECT_NE(e.status, SolveStatus::kObservable);
  // All of it round-off: no data.
  BiasInformation tiny(2);
  tiny.Y = 1e-12 * scale.cwiseInverse().cwiseAbs2().asDiagonal();
  tiny.y.setConstant(1e-12);
  EXPECT_EQ(solveAll(tiny, sites).status, SolveStatus::kNoData);
  // An azimuth bias 2 pi away from 0.05 rad is 0.05 rad.
  BiasInformation az(2);
  az.Y = 1e4 * scale.cwiseInverse().cwiseAbs2().asDiagonal();
  VecX b = VecX::Zero(kN);
  b[kAzimuth] = 2.0 * kPi + 0.05;
  b[kBiasDim + kAzimuth] = -2.0 * kPi - 0.05;
  az.y = az.Y * b;
  const BiasEstimate w = solveAll(az, sites);
  EXPECT_NEAR(w.mean[kAzimuth], 0.05, 1e-12);
  EXPECT_NEAR(w.mean[kBiasDim + kAzimuth], -0.05, 1e-12);
  EXPECT_NEAR(solveBias(az, sites).mean[kAzimuth], 0.05, 1e-12);
}

TEST(Solver, OneRadarWithoutInformationIsPartiallyObservable) {
  const auto sites = twoSites();
  BiasInformation info(2);
  const BiasVec s0 = biasScale(sites[0]);
  info.Y.topLeftCorner<kBiasDim, kBiasDim>() = s0.cwiseInverse().cwiseAbs2().asDiagonal();
  info.y.head<kBiasDim>() = info.Y.topLeftCorner<kBiasDim, kBiasDim>() * s0 * 5.0;  // 5 sigma
  const BiasEstimate e = solveAll(info, sites);
  EXPECT_EQ(e.status, SolveStatus::kPartiallyObservable);
  for (int i = 0; i < kBiasDim; ++i) {
    EXPECT_TRUE(e.observable[i]);
    EXPECT_TRUE(e.applied[i]);
    EXPECT_NEAR(e.mean[i], 5.0 * s0[i], 1e-9 * s0[i]);
  }
  for (int i = kBiasDim; i < kN; ++i) EXPECT_FALSE(e.observable[i]);
}

TEST(Solver, DecisionRuleNeedsPrecisionAndSignificance) {
  const auto sites = twoSites();
  const Vec3 s = sites[0].sigma;
  auto single = [&](double sigma_over_noise, double estimate_over_sigma) {
    BiasInformation info(2);
    VecX var(kN);
    var << (biasScale(s) * sigma_over_noise).cwiseAbs2(), biasScale(s).cwiseAbs2();
    info.Y = var.cwiseInverse().asDiagonal();
    VecX mean = VecX::Zero(kN);
    mean.head<3>() = s * sigma_over_noise * estimate_over_sigma;
    info.y = info.Y * mean;
    return solveBias(info, sites);
  };
  EXPECT_TRUE(single(0.2, 3.1).applied[kRange]);    // precise and significant
  EXPECT_FALSE(single(0.2, 2.9).applied[kRange]);   // not distinguishable from zero
  EXPECT_FALSE(single(1.5, 10.0).applied[kRange]);  // less certain than one report
  ObservabilityOptions lenient;
  lenient.min_significance = 2.0;
  lenient.max_sigma_over_noise = 2.0;
  BiasInformation info(2);
  VecX var(kN);
  var << (biasScale(s) * 1.5).cwiseAbs2(), biasScale(s).cwiseAbs2();
  info.Y = var.cwiseInverse().asDiagonal();
  VecX mean = VecX::Zero(kN);
  mean.head<3>() = s * 1.5 * 2.5;
  info.y = info.Y * mean;
  EXPECT_TRUE(solveBias(info, sites, lenient).applied[kRange]);
}

// Runs the ranges of a loop last first: a schedule unlike the serial one.
class ReversedParallel : public Parallel {
 public:
  void forRange(std::size_t n, std::size_t, const RangeBody& body) const override {
    for (std::size_t i = n; i-- > 0;) body(i, i + 1);
  }
  int concurrency() const override { return 2; }
};

// Two pairs of radars that share nothing: each pair's information is a random SPD block (in
// noise units).
BiasInformation twoPairs(const std::vector<RadarSite>& sites) {
  BiasInformation info(4);
  const VecX s = noiseScale(sites);
  for (int p = 0; p < 2; ++p) {
    std::srand(11 + p);
    const MatX A = MatX::Random(kN, kN);
    const MatX Yn = A * A.transpose() + kN * MatX::Identity(kN, kN);
    const VecX sp = s.segment(p * kN, kN);
    info.Y.block(p * kN, p * kN, kN, kN) =
        sp.cwiseInverse().asDiagonal() * Yn * sp.cwiseInverse().asDiagonal();
  }
  info.y = info.Y * (s.cwiseProduct(VecX::Random(2 * kN)) * 10.0);
  return info;
}

std::vector<RadarSite> fourSites() {
  std::vector<RadarSite> sites = twoSites();
  const Vec3 sigma(50.0, 0.3 * kDegToRad, 0.3 * kDegToRad);
  sites.push_back({"C", Vec3(90000, 0, 0), sigma});
  sites.push_back({"D", Vec3(95000, 0, 0), sigma});
  return sites;
}

TEST(Solver, OneGroupIsTheWholeSolve) {
  const auto sites = fourSites();
  const BiasInformation info = twoPairs(sites);
  const std::vector<bool> fixed(static_cast<std::size_t>(info.dim()), false);
  const BiasEstimate whole = solveBias(info, sites, fixed);
  const BiasEstimate grouped =
      solveBias(info, sites, fixed, {0, 0, 0, 0}, ObservabilityOptions{}, ReversedParallel());
  EXPECT_EQ(grouped.mean, whole.mean);  // bit for bit
  EXPECT_EQ(grouped.covariance, whole.covariance);
  EXPECT_EQ(grouped.rank, whole.rank);
  EXPECT_EQ(grouped.condition, whole.condition);
}

TEST(Solver, ComponentsAreSolvedApartAndJudgedByTheirOwnInformation) {
  // The first pair's information scaled by 1e12: the second's eigenvalues are then below the
  // rank tolerance of a joint solve (1e-9 of its largest eigenvalue), and well above the
  // absolute floor on their own.
  const auto sites = fourSites();
  BiasInformation lopsided = twoPairs(sites);
  lopsided.Y.topLeftCorner(kN, kN) *= 1e12;
  lopsided.y.head(kN) *= 1e12;
  const std::vector<bool> fixed(static_cast<std::size_t>(lopsided.dim()), false);
  const std::vector<int> groups = coupledGroups(lopsided, {0, 0, 1, 1});
  EXPECT_EQ(groups, (std::vector<int>{0, 0, 1, 1}));
  const BiasEstimate joint = solveBias(lopsided, sites, fixed);
  const BiasEstimate apart =
      solveBias(lopsided, sites, fixed, groups, ObservabilityOptions{}, ReversedParallel());
  EXPECT_FALSE(joint.observable[kN]);  // the weak pair lost in the joint solve
  ASSERT_EQ(apart.status, SolveStatus::kObservable);
  EXPECT_EQ(apart.rank, 2 * kN);
  // Each pair's solution is its own block's inverse.
  for (int p = 0; p < 2; ++p) {
    const MatX Y = lopsided.Y.block(p * kN, p * kN, kN, kN);
    const VecX b = Y.inverse() * lopsided.y.segment(p * kN, kN);
    for (int i = 0; i < kN; ++i) {
      const int k = p * kN + i;
      if (k % kBiasDim == kAzimuth) continue;  // wrapped
      EXPECT_NEAR(apart.mean[k], b[i], 1e-8 * std::abs(b[i]) + 1e-12) << k;
    }
  }
  EXPECT_EQ(apart.covariance.block(0, kN, kN, kN).cwiseAbs().maxCoeff(), 0.0);
  // The same on the serial schedule.
  const BiasEstimate serial =
      solveBias(lopsided, sites, fixed, groups, ObservabilityOptions{}, serialParallel());
  EXPECT_EQ(serial.mean, apart.mean);
  EXPECT_EQ(serial.covariance, apart.covariance);
}

TEST(Solver, AGroupCoupledByAPriorIsJoined) {
  const auto sites = fourSites();
  BiasInformation info = twoPairs(sites);
  // Groups that split a pair are joined by the pair's information; renumbered from radar 0.
  EXPECT_EQ(coupledGroups(info, {0, 0, 1, 1}), (std::vector<int>{0, 0, 1, 1}));
  EXPECT_EQ(coupledGroups(info, {2, 3, 1, 0}), (std::vector<int>{0, 0, 1, 1}));
  info.Y(kBiasDim, kN) = info.Y(kN, kBiasDim) = 1e-6;  // radar B with radar C
  EXPECT_EQ(coupledGroups(info, {0, 0, 1, 1}), (std::vector<int>{0, 0, 0, 0}));
  EXPECT_EQ(coupledGroups(info, {3, 3, 1, 1}), (std::vector<int>{0, 0, 0, 0}));
  const std::vector<bool> fixed(static_cast<std::size_t>(info.dim()), false);
  EXPECT_THROW(solveBias(info, sites, fixed, {0, 0, 1}, ObservabilityOptions{}, serialParallel()),
               InputError);
  EXPECT_THROW(
      solveBias(info, sites, fixed, {0, 0, -1, 1}, ObservabilityOptions{}, serialParallel()),
      InputError);
}

TEST(Solver, OptionsValidationNamesTheField) {
  ObservabilityOptions o;
  o.rank_tolerance = 0.0;
  try {
    o.validate();
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "observability.rank_tolerance");
    EXPECT_NE(std::string(e.what()).find("got 0"), std::string::npos) << e.what();
  }
  o = {};
  o.min_significance = -1.0;
  EXPECT_THROW(o.validate(), InputError);
  o = {};
  o.max_sigma_over_noise = 0.0;
  EXPECT_THROW(o.validate(), InputError);
  EXPECT_NO_THROW(ObservabilityOptions{}.validate());
}

}  // namespace
}  // namespace radreg
