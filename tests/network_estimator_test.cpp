#include "radreg/engine/network_estimator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <limits>

#include <map>
#include <random>

#include "radreg/engine/error.hpp"
#include "radreg/engine/solver.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "radreg/sim/simulator.hpp"
#include "test_util.hpp"

namespace radreg {
namespace {

const auto kModel = std::make_shared<const AdditivePolarBias>();

TEST(NetworkEstimator, TwoRadarExactFusionEqualsThePairwiseEstimator) {
  // For two radars the Schur complement is the pseudo-measurement (eq. 13 = eq. 6), so the
  // network path and the seed's path must give the same estimate on the same data.
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("paper-4.2-L3km.yaml"));
  std::mt19937_64 rng(4);
  const sim::SimulatedRun run = sim::simulateRun(sc, *kModel, rng);
  PairwiseEstimator pair(sc.sites(), {0, 1}, kModel);
  NetworkOptions every_scan;  // the pairwise estimator re-solves after every scan too
  every_scan.relinearize_growth = 0.0;
  NetworkEstimator net(sc.sites(), kModel, std::make_shared<const ExactFusion>(), every_scan);
  for (const Scan& s : run.scans) {
    pair.addScan(s);
    net.addScan(s);
  }
  const BiasEstimate a = pair.estimate(), b = net.estimate();
  for (int i = 0; i < 2 * kBiasDim; ++i) {
    EXPECT_NEAR(a.mean[i], b.mean[i], 1e-6 * a.sigma[i]) << i;
    EXPECT_NEAR(a.sigma[i], b.sigma[i], 1e-6 * a.sigma[i]) << i;
  }
  EXPECT_EQ(net.intake().used, pair.intake().used);
}

TEST(NetworkEstimator, ReferenceRadarIsFixedAndPriorsAreValidated) {
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("network-4-short-reference.yaml"));
  NetworkOptions o;
  o.priors = sc.priors();
  ASSERT_TRUE(o.priors[0].reference);
  NetworkEstimator net(sc.sites(), kModel, std::make_shared<const ExactFusion>(), o);
  std::mt19937_64 rng(4);
  const sim::SimulatedRun run = sim::simulateRun(sc, *kModel, rng);
  for (const Scan& s : run.scans) net.addScan(s);
  const BiasEstimate e = net.estimate();
  EXPECT_EQ(e.status, SolveStatus::kObservable);
  for (int k = 0; k < kPolarDim; ++k) {
    EXPECT_EQ(e.mean[k], 0.0);
    EXPECT_EQ(e.sigma[k], 0.0);
    EXPECT_FALSE(e.applied[k]);
    // With the gauge fixed the others' absolute biases are seen to a small part of sigma.
    for (int r = 1; r < 4; ++r) EXPECT_LT(e.sigma[kBiasDim * r + k], 0.1 * sc.radars[r].sigma[k]);
  }

  NetworkOptions both;
  both.priors.resize(4);
  both.priors[2].reference = true;
  both.priors[2].sigma = test::bias(10, 0.001, 0.001, 1e-3);
  try {
    NetworkEstimator bad(sc.sites(), kModel, std::make_shared<const ExactFusion>(), both);
    FAIL();
  } catch (const InputError& err) {
    EXPECT_EQ(err.field(), "radars[2]");
    EXPECT_NE(std::string(err.what()).find("cannot also have prior_sigma"), std::string::npos);
  }
  NetworkOptions negative;
  negative.priors.resize(4);
  negative.priors[1].sigma = test::bias(10, -0.001, 0.001, 1e-3);
  EXPECT_THROW(
      NetworkEstimator(sc.sites(), kModel, std::make_shared<const ExactFusion>(), negative),
      InputError);
}

// The linearisation point a solve gives: the normalised information with the priors over the
// estimated components, with the 1e-9 ridge, solved densely (docs/model.md sec. 9).
VecX denseLinearizationPoint(const NetworkEstimator& net) {
  const BiasInformation info = net.withPriors(net.information());
  const VecX s = noiseScale(net.sites());
  std::vector<int> free;
  for (int i = 0; i < info.dim(); ++i)
    if (!net.fixed()[i]) free.push_back(i);
  const int m = static_cast<int>(free.size());
  MatX A(m, m);
  VecX rhs(m);
  double dmax = 0.0;
  for (int a = 0; a < m; ++a) {
    rhs[a] = s[free[a]] * info.y[free[a]];
    for (int b = 0; b < m; ++b) A(a, b) = s[free[a]] * info.Y(free[a], free[b]) * s[free[b]];
    dmax = std::max(dmax, A(a, a));
  }
  A.diagonal().array() += 1e-9 * dmax;
  const VecX x = A.ldlt().solve(rhs);
  VecX b = VecX::Zero(info.dim());
  for (int a = 0; a < m; ++a) b[free[a]] = s[free[a]] * x[a];
  return b;
}

TEST(NetworkEstimator, LinearizationSolveMatchesADenseSolveForEveryBlockWidth) {
  // The solve runs over blocks of the components every radar estimates (3: polar; 4: with the
  // range gain) or, when radars differ, over all five with the rest padded; a network prior
  // couples radars' blocks. Each scan re-solves (growth 0), so after the last one the point is
  // the solve of the final information: the block factorisation or the conjugate gradients
  // on it must give the dense solution.
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("network-4-short-reference.yaml"));
  std::mt19937_64 rng(8);
  const sim::SimulatedRun run = sim::simulateRun(sc, *kModel, rng);
  const int dim = kBiasDim * static_cast<int>(sc.radars.size());
  struct Case {
    const char* name;
    std::vector<RadarPrior> priors;
    BiasPrior network;
  };
  std::vector<Case> cases(4, Case{"", sc.priors(), {}});
  cases[0].name = "polar";
  cases[1].name = "all gains";
  for (std::size_t r = 1; r < cases[1].priors.size(); ++r)
    cases[1].priors[r].estimate[kRangeGain] = true;
  cases[2].name = "one gain (padded)";
  cases[2].priors[2].estimate[kRangeGain] = true;
  cases[3].name = "coupling network prior";
  {
    // Rank one over the polar components of radars 1 and 2.
    VecX u = noiseScale(sc.sites()).cwiseInverse().cwiseProduct(VecX::LinSpaced(dim, 1, 2));
    for (int i = 0; i < dim; ++i)
      if (i / kBiasDim == 0 || i / kBiasDim == 3 || i % kBiasDim >= kPolarDim) u[i] = 0.0;
    cases[3].network.mean = VecX::Zero(dim);
    cases[3].network.information = 1e3 * u * u.transpose();  // enough to move the solution
  }
  for (const Case& c : cases) {
    NetworkOptions o;
    o.relinearize_growth = 0.0;
    o.priors = c.priors;
    o.prior = c.network;
    NetworkEstimator net(sc.sites(), kModel, std::make_shared<const ExactFusion>(), o);
    for (const Scan& scan : run.scans) net.addScan(scan);
    const VecX expected = denseLinearizationPoint(net);
    const VecX s = noiseScale(sc.sites());
    const VecX& got = net.linearizationPoint();
    ASSERT_EQ(got.size(), dim) << c.name;
    for (int i = 0; i < dim; ++i) {
      if (net.fixed()[i]) {
        EXPECT_EQ(got[i], 0.0) << c.name << ", component " << i;
        continue;
      }
      // In noise units; the iterations stop at 1e-10 of the solution's energy norm.
      EXPECT_NEAR(got[i] / s[i], expected[i] / s[i], 1e-6 * (1.0 + std::abs(expected[i] / s[i])))
          << c.name << ", component " << i;
    }
    EXPECT_GT(net.solveCounts().factorizations, 0) << c.name;
    EXPECT_GT(net.solveCounts().solves, net.solveCounts().factorizations) << c.name;
  }
}

TEST(NetworkEstimator, GroupingCountsEveryReport) {
  const Vec3 sigma(50, 0.005, 0.005);
  std::vector<RadarSite> sites = {
      {"A", Vec3(0, 0, 0), sigma}, {"B", Vec3(9000, 0, 0), sigma}, {"C", Vec3(0, 9000, 0), sigma}};
  const Vec3 y(60000, 0.4, 0.05);
  Scan scan;
  scan.reports = {{0, 1, y},
                  {1, 1, y},
                  {2, 1, y},  // a clique of three
                  {0, 2, y},  // alone: unpaired
                  {1, 3, y},  // alone but cooperative: used
                  {0, 4, y},
                  {0, 4, y},
                  {2, 4, y},                   // radar A twice: duplicate
                  {5, 1, y},                   // unknown radar
                  {1, 6, Vec3(0, 0.1, 0.1)}};  // zero range: invalid
  const double nan = std::numeric_limits<double>::quiet_NaN();
  scan.references = {{3, Vec3(30000, 50000, 4000), 30.0},
                     {3, Vec3(30010, 50000, 4000), 30.0},  // a second for target 3: duplicate
                     {9, Vec3(1000, 2000, 3000), 30.0},    // no radar saw target 9: unpaired
                     {1, Vec3(nan, 0, 0), 30.0},           // invalid
                     {1, Vec3(0, 0, 0), 0.0}};             // invalid (sigma 0)
  IntakeCounts c;
  GroupingBuffer order;
  const auto ts = groupTargetScans(scan, sites, c, order);
  EXPECT_EQ(c.references_received, 5);
  EXPECT_EQ(c.references_used, 1);
  EXPECT_EQ(c.references_rejected_duplicate, 1);
  EXPECT_EQ(c.references_rejected_unpaired, 1);
  EXPECT_EQ(c.references_rejected_invalid, 2);
  EXPECT_NO_THROW(c.validate("intake"));
  ASSERT_EQ(ts.size(), 2u);
  EXPECT_EQ(ts.reportsOf(0).size(), 3u);
  EXPECT_TRUE(ts.references[1].has_value());
  EXPECT_EQ(c.used, 4);
  EXPECT_EQ(c.rejected_unpaired, 1);
  EXPECT_EQ(c.rejected_duplicate, 3);
  EXPECT_EQ(c.rejected_unknown_radar, 1);
  EXPECT_EQ(c.rejected_invalid, 1);
  EXPECT_EQ(c.used + c.rejected(), c.received);
}

// A large scan (many buckets and blocks) grouped against a plain map-based reference.
Scan largeScan(std::mt19937_64& rng, std::size_t n) {
  Scan scan;
  std::uniform_int_distribution<std::uint64_t> target(0, 4000);
  std::uniform_int_distribution<int> radar(0, 9);
  for (std::size_t i = 0; i < n; ++i) {
    std::uint64_t t = target(rng);
    if (t % 97 == 0) t += 1ULL << 40;                    // a wide, uneven target range
    const double range = i % 501 == 0 ? -1.0 : 50000.0;  // some invalid
    scan.reports.push_back({radar(rng), t, Vec3(range, 0.1, 0.05)});
  }
  scan.references.push_back({5ULL, Vec3(1000, 2000, 3000), 30.0});
  return scan;
}

TEST(NetworkEstimator, GroupingMatchesAPlainReferenceOnALargeScan) {
  std::mt19937_64 rng(11);
  const Scan scan = largeScan(rng, 30000);
  IntakeCounts c;
  GroupingBuffer buf;
  // Noise small enough that every report with a positive range is inside the model's geometry.
  const std::vector<RadarSite> sites(10, RadarSite{"R", Vec3::Zero(), Vec3(1.0, 1e-3, 1e-3)});
  const TargetScans ts = groupTargetScans(scan, sites, c, buf);
  // Reference: reports by target, then radar; a radar twice makes the target a duplicate.
  std::map<std::uint64_t, std::vector<std::pair<RadarIndex, std::size_t>>> by_target;
  std::int64_t invalid = 0;
  for (std::size_t i = 0; i < scan.reports.size(); ++i) {
    if (!(scan.reports[i].polar[kRange] > 0.0)) {
      ++invalid;
      continue;
    }
    by_target[scan.reports[i].target].emplace_back(scan.reports[i].radar, i);
  }
  std::size_t k = 0;
  std::int64_t used = 0, duplicate = 0, unpaired = 0;
  for (auto& [t, reps] : by_target) {
    std::sort(reps.begin(), reps.end());
    bool dup = false;
    for (std::size_t i = 1; i < reps.size(); ++i) dup = dup || reps[i].first == reps[i - 1].first;
    const auto size = static_cast<std::int64_t>(reps.size());
    if (dup) {
      duplicate += size;
      continue;
    }
    if (reps.size() < 2 && t != 5) {
      unpaired += size;
      continue;
    }
    used += size;
    ASSERT_LT(k, ts.size());
    EXPECT_EQ(ts.targets[k], t);
    EXPECT_EQ(ts.references[k].has_value(), t == 5);
    const auto got = ts.reportsOf(k);
    ASSERT_EQ(got.size(), reps.size()) << "target " << t;
    for (std::size_t i = 0; i < reps.size(); ++i) {
      EXPECT_EQ(got[i], &scan.reports[reps[i].second]);
      EXPECT_EQ(ts.radarsOf(k)[i], reps[i].first);
    }
    ++k;
  }
  EXPECT_EQ(k, ts.size());
  EXPECT_EQ(c.used, used);
  EXPECT_EQ(c.rejected_duplicate, duplicate);
  EXPECT_EQ(c.rejected_unpaired, unpaired);
  EXPECT_EQ(c.rejected_invalid, invalid);
  EXPECT_EQ(c.used + c.rejected(), c.received);
}

TEST(NetworkEstimator, LookaheadIsValidated) {
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("network-4.yaml"));
  NetworkOptions o;
  o.lookahead = 0;
  try {
    NetworkEstimator(sc.sites(), kModel, std::make_shared<const ExactFusion>(), o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("lookahead"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("got 0"), std::string::npos) << e.what();
  }
}

TEST(NetworkEstimator, NaiveFusionOverCountsCliques) {
  // Three radars seeing one target: all three pairs as independent carry more information
  // than the exact clique (eq. 13); the excess is what makes the naive path over-confident.
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("network-4.yaml"));
  std::mt19937_64 rng(8);
  const sim::SimulatedRun run = sim::simulateRun(sc, *kModel, rng);
  NetworkEstimator exact(sc.sites(), kModel, std::make_shared<const ExactFusion>());
  NetworkEstimator naive(sc.sites(), kModel, std::make_shared<const NaivePairsFusion>());
  for (const Scan& s : run.scans) {
    exact.addScan(s);
    naive.addScan(s);
  }
  const BiasEstimate e = exact.estimate(), n = naive.estimate();
  for (int i = 0; i < 4 * kBiasDim; ++i) {
    if (isOptionalComponent(i % kBiasDim)) continue;  // not estimated
    EXPECT_LT(n.sigma[i], e.sigma[i]) << i;
  }
}

}  // namespace
}  // namespace radreg
