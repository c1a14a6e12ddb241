// Priors (engine/prior.*): per-radar priors with a mean, a network-wide prior with any mean and a
// full (possibly singular) information, and estimators that honour them as Gaussian data.
#include "radreg/engine/prior.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "radreg/engine/askf_estimator.hpp"
#include "radreg/engine/dynamic_estimator.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/engine/network_estimator.hpp"
#include "test_util.hpp"

namespace radreg {
namespace {

std::vector<RadarSite> sites() {
  const Vec3 s(50, 0.1 * kDegToRad, 0.1 * kDegToRad);
  return {{"R1", Vec3(-2500, 0, 0), s}, {"R2", Vec3(2500, 0, 0), s}, {"R3", Vec3(0, 6000, 20), s}};
}

constexpr int kDim = 3 * kBiasDim;

// The three radars' offsets (range, azimuth, elevation), by index: their range gains are not
// estimated.
std::vector<int> offsets() {
  std::vector<int> out;
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < kPolarDim; ++k) out.push_back(kBiasDim * r + k);
  return out;
}

// A positive definite covariance that couples the radars' offsets, in sensor units; each
// range gain on its own, so that fixing it leaves the others' marginal as it is.
MatX coupledCovariance() {
  const VecX scale = noiseScale(sites());
  std::mt19937_64 rng(4);
  std::normal_distribution<double> g(0.0, 1.0);
  MatX A(9, 9);
  for (int i = 0; i < 81; ++i) A(i) = g(rng);
  const MatX C9 = A * A.transpose() / 9.0 + MatX::Identity(9, 9);
  MatX C = MatX::Identity(kDim, kDim);
  const std::vector<int> o = offsets();
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j) C(o[i], o[j]) = C9(i, j);
  return scale.asDiagonal() * C * scale.asDiagonal();
}

VecX someMean() {
  VecX m(kDim);
  m << test::bias(20, 0.1 * kDegToRad, -0.05 * kDegToRad),
      test::bias(-15, -0.2 * kDegToRad, 0.1 * kDegToRad),
      test::bias(5, 0.05 * kDegToRad, 0.02 * kDegToRad);
  return m;
}

std::vector<Scan> scans(int count, std::uint64_t seed) {
  const auto s = sites();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  const VecX b = someMean();
  std::vector<Scan> out;
  for (int k = 0; k < count; ++k) {
    Scan scan;
    scan.time_s = 4.0 * (k + 1);
    for (int t = 0; t < 5; ++t) {
      const Vec3 p(-30000.0 + 14000.0 * t + 150.0 * scan.time_s, 25000.0 + 9000.0 * t,
                   2500.0 + 1500.0 * t);
      for (RadarIndex r = 0; r < 3; ++r) {
        Vec3 z = polarFromEnu(p - s[r].position) + b.segment<3>(kBiasDim * r);
        for (int c = 0; c < 3; ++c) z[c] += s[r].sigma[c] * g(rng);
        scan.reports.push_back({r, static_cast<std::uint64_t>(t), z});
      }
    }
    out.push_back(scan);
  }
  return out;
}

TEST(Prior, RadarPriorsWithAMeanAreInformationInAbsoluteForm) {
  std::vector<RadarPrior> p(3);
  p[1].sigma = test::bias(10, 0.01, 0.02, std::numeric_limits<double>::infinity());
  p[1].mean = test::bias(5, -0.001, 0.002);
  p[2].reference = true;
  const BiasInformation t = priorTerm(p, BiasPrior{}, kDim);
  const int o = kBiasDim;  // radar 1
  EXPECT_EQ(t.Y(o, o), 0.01);
  EXPECT_DOUBLE_EQ(t.y[o], 0.05);
  EXPECT_DOUBLE_EQ(t.y[o + 2], 0.002 / (0.02 * 0.02));
  EXPECT_EQ(t.Y(o + kRangeGain, o + kRangeGain), 0.0);  // an infinite sigma: no prior
  EXPECT_EQ(t.Y.topLeftCorner(kBiasDim, kBiasDim).norm(), 0.0);
  EXPECT_TRUE(hasGeneralPrior(p, BiasPrior{}));
  p[1].mean.setZero();
  EXPECT_FALSE(hasGeneralPrior(p, BiasPrior{}));
}

TEST(Prior, BadPriorsAreRefusedNamingTheField) {
  auto refused = [](const std::function<void()>& f, const char* part) {
    try {
      f();
      ADD_FAILURE() << "accepted, expected " << part;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  std::vector<RadarPrior> p(3);
  p[0].mean = test::bias(1, 0, 0);
  refused([&] { validatePriors(p, 3); }, "radars[0].prior_mean");
  p[0].sigma = test::bias(1, 1, 1, 1e-3, 1.0);
  p[0].mean = test::bias(0, 4.0, 0);
  refused([&] { validatePriors(p, 3); }, "radars[0].prior_mean.azimuth");
  p[0].mean = test::bias(0, 0, 0, 0.2);
  refused([&] { validatePriors(p, 3); }, "radars[0].prior_mean.range_gain");
  p[0].mean = test::bias(0, 0, 0, 0.0, 12.0);
  refused([&] { validatePriors(p, 3); }, "radars[0].prior_mean.time_offset");
  p[0].mean = test::bias(0, 0, 0);
  p[0].sigma = test::bias(1, 1, 1, 0.0, 1.0);
  refused([&] { validatePriors(p, 3); }, "radars[0].prior_sigma.range_gain");
  p[0].sigma = test::bias(1, 1, 1, 1e-3, 0.0);
  refused([&] { validatePriors(p, 3); }, "radars[0].prior_sigma.time_offset");
  BiasPrior b = BiasPrior::fromCovariance(someMean(), coupledCovariance());
  EXPECT_NO_THROW(b.validate(kDim));
  refused([&] { b.validate(6); }, "prior.mean");
  BiasPrior asym = b;
  asym.information(0, 1) += 1.0;
  refused([&] { asym.validate(kDim); }, "symmetric");
  BiasPrior negative = b;
  negative.information(0, 0) = -1e12;
  refused([&] { negative.validate(kDim); }, "semi-definite");
  BiasPrior nan = b;
  nan.mean[2] = std::numeric_limits<double>::quiet_NaN();
  refused([&] { nan.validate(kDim); }, "prior.mean[0].elevation");
  MatX singular = MatX::Zero(kDim, kDim);
  refused([&] { (void)BiasPrior::fromCovariance(someMean(), singular); }, "positive definite");
  AskfOptions askf;
  askf.priors.resize(3);
  askf.priors[1].sigma = test::bias(1, 1e-3, 1e-3, 1e-3, 1.0);
  askf.priors[1].mean = test::bias(1, 0, 0);
  refused([&] { askf.validate(3); }, "zero-mean");
  askf.priors[1].mean.setZero();
  askf.priors[1].estimate[kTimeOffset] = true;
  refused([&] { askf.validate(3); }, "priors[1].estimate");
}

// With no data the estimate is the prior: its mean and its covariance, for every estimator.
TEST(Prior, WithoutDataTheEstimateIsThePrior) {
  NetworkOptions no;
  no.prior = BiasPrior::fromCovariance(someMean(), coupledCovariance());
  DynamicOptions dyn;
  dyn.prior = no.prior;
  const auto model = std::make_shared<const AdditivePolarBias>();
  NetworkEstimator net(sites(), model, std::make_shared<const ExactFusion>(), no);
  DynamicEstimator dynamic(sites(), model, dyn);
  for (const BiasEstimate& e : {net.estimate(), dynamic.estimate()}) {
    ASSERT_EQ(e.status, SolveStatus::kObservable);
    for (int i : offsets()) {
      EXPECT_NEAR(e.mean[i], someMean()[i], 1e-9 * std::sqrt(coupledCovariance()(i, i))) << i;
      for (int j : offsets())
        EXPECT_NEAR(e.covariance(i, j), coupledCovariance()(i, j),
                    1e-9 * std::sqrt(coupledCovariance()(i, i) * coupledCovariance()(j, j)));
    }
  }
}

// A singular prior says something about a combination only: here that R2's range bias is
// R1's plus 10 m, nothing about their sum.
TEST(Prior, ASingularPriorFixesOnlyTheCombinationItKnows) {
  BiasPrior p;
  p.mean = VecX::Zero(kDim);
  p.mean[kBiasDim] = 10.0;
  p.information = MatX::Zero(kDim, kDim);
  VecX d = VecX::Zero(kDim);
  d[0] = -1.0;
  d[kBiasDim] = 1.0;
  p.information = d * d.transpose() / (0.5 * 0.5);
  NetworkOptions no;
  no.prior = p;
  NetworkEstimator net(sites(), std::make_shared<const AdditivePolarBias>(),
                       std::make_shared<const ExactFusion>(), no);
  const BiasEstimate e = net.estimate();
  for (int i : offsets()) EXPECT_FALSE(e.observable[i]) << i << " " << e.briefReport();
  EXPECT_NEAR(e.mean[kBiasDim] - e.mean[0], 10.0, 1e-9);
  EXPECT_NEAR(d.dot(e.covariance * d), 0.25, 1e-12);
}

// With data, the prior counts as Gaussian data: the estimate is that of the data's information
// plus the prior's (to the linearisation, which the prior moves by little).
TEST(Prior, WithDataThePriorAddsAsInformation) {
  const auto model = std::make_shared<const AdditivePolarBias>();
  std::vector<RadarPrior> ref(3);
  ref[0].reference = true;
  NetworkOptions plain;
  plain.priors = ref;
  NetworkOptions with = plain;
  MatX C = coupledCovariance();
  with.prior = BiasPrior::fromCovariance(someMean() * 0.5, 4.0 * C);
  DynamicOptions dplain, dwith;
  dplain.priors = dwith.priors = ref;
  dwith.prior = with.prior;
  NetworkEstimator a(sites(), model, std::make_shared<const ExactFusion>(), plain);
  NetworkEstimator b(sites(), model, std::make_shared<const ExactFusion>(), with);
  DynamicEstimator da(sites(), model, dplain), db(sites(), model, dwith);
  for (const Scan& s : scans(30, 9)) {
    a.addScan(s);
    b.addScan(s);
    da.addScan(s);
    db.addScan(s);
  }
  auto expected = [&](const BiasInformation& data) {
    BiasInformation info = data;
    info.Y += with.prior.information;
    info.y += with.prior.information * with.prior.mean;
    return solveBias(info, sites(), referenceMask(ref, kDim));
  };
  for (const auto& [got, want] : {std::pair{b.estimate(), expected(a.information())},
                                  std::pair{db.estimate(), expected(da.information())}}) {
    ASSERT_EQ(got.status, want.status);
    for (int i : offsets()) {
      if (i < kBiasDim) continue;  // the reference
      EXPECT_NEAR(got.mean[i], want.mean[i], 0.01 * want.sigma[i]) << i;
      EXPECT_NEAR(got.sigma[i], want.sigma[i], 0.01 * want.sigma[i]) << i;
    }
  }
}

}  // namespace
}  // namespace radreg
