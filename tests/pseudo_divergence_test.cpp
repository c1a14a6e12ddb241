// The pseudo-measurement estimators' residual test (docs/model.md eqs. 33b-c), on reports from a
// generator written apart from sim/: two or three radars 20-30 km apart with additive biases,
// scanning at the same instants, labelled reports of targets on straight lines.
//
// What a user must be able to rely on: on data that fit the model, the residual chi-square at
// the estimate follows its chi-square distribution and no run is reported diverged; on data
// that do not (noise larger than the sites file says, a bias that jumps), the estimate is
// reported as SolveStatus::kDiverged with nothing applied, on the network and the pairwise
// estimators, in memory and after a saved state is restored.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "radreg/pipeline/pipeline.hpp"
#include "radreg/pipeline/state_io.hpp"

namespace radreg::pipeline {
namespace {

constexpr int kRuns = 100;
constexpr std::uint64_t kSeed = 20261223;
constexpr double kPiHere = 3.14159265358979323846;
constexpr double kDeg = kPiHere / 180.0;
constexpr double kPeriod = 5.0;
constexpr int kScans = 60;
constexpr int kTargets = 8;

struct Radar {
  Eigen::Vector3d site;
  Eigen::Vector3d sigma;  // m, rad, rad
  Eigen::Vector3d bias;   // m, rad, rad
};

const std::vector<Radar> kRadars = {
    {{0.0, 0.0, 0.0}, {30.0, 0.08 * kDeg, 0.08 * kDeg}, {40.0, 0.25 * kDeg, -0.1 * kDeg}},
    {{22000.0, 6000.0, 40.0}, {40.0, 0.1 * kDeg, 0.1 * kDeg}, {-25.0, -0.15 * kDeg, 0.15 * kDeg}},
    {{-4000.0, 27000.0, -20.0}, {35.0, 0.09 * kDeg, 0.12 * kDeg}, {15.0, 0.1 * kDeg, 0.05 * kDeg}}};

struct Target {
  Eigen::Vector3d p0, v;
};

// Range, azimuth from North clockwise, elevation from the horizontal, written out here.
Eigen::Vector3d polar(const Eigen::Vector3d& d) {
  return {d.norm(), std::atan2(d.x(), d.y()), std::atan2(d.z(), std::hypot(d.x(), d.y()))};
}

double wrap(double a) { return std::remainder(a, 2.0 * kPiHere); }

// What the data do that the model does not: noise `noise_factor` times the sites' sigmas, and
// radar 0's azimuth bias `jump_rad` larger from half time on.
struct Misfit {
  double noise_factor = 1.0;
  double jump_rad = 0.0;
};

std::vector<RadarScan> generate(int radars, const Misfit& misfit, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Target> targets(kTargets);
  for (Target& t : targets) {
    const double r = 25000.0 + 60000.0 * u(rng), a = 2.0 * kPiHere * u(rng);
    t.p0 = {r * std::sin(a), r * std::cos(a), 3000.0 + 8000.0 * u(rng)};
    const double speed = 120.0 + 130.0 * u(rng), course = 2.0 * kPiHere * u(rng);
    t.v = {speed * std::sin(course), speed * std::cos(course), 0.0};
  }
  std::vector<RadarScan> out;
  for (int k = 0; k < kScans; ++k)
    for (int r = 0; r < radars; ++r) {
      const Radar& rad = kRadars[static_cast<std::size_t>(r)];
      RadarScan s;
      s.time_s = kPeriod * (k + 1);
      s.radar = r;
      for (int t = 0; t < kTargets; ++t) {
        const Eigen::Vector3d p = targets[t].p0 + s.time_s * targets[t].v;
        Eigen::Vector3d z = polar(p - rad.site) + rad.bias;
        if (r == 0 && k >= kScans / 2) z[1] += misfit.jump_rad;
        for (int c = 0; c < 3; ++c) z[c] += misfit.noise_factor * rad.sigma[c] * g(rng);
        z[1] = wrap(z[1]);
        Report rep;
        rep.radar = r;
        rep.polar = z;
        s.reports.push_back(rep);
        s.labels.push_back(static_cast<std::uint64_t>(t));
      }
      out.push_back(s);
    }
  return out;
}

Network network(int radars) {
  Network net;
  for (int r = 0; r < radars; ++r)
    net.sites.push_back({std::string(1, static_cast<char>('A' + r)),
                         kRadars[static_cast<std::size_t>(r)].site,
                         kRadars[static_cast<std::size_t>(r)].sigma});
  return net;  // no priors: two radars then register with the pairwise estimator
}

std::unique_ptr<Pipeline> run(int radars, const Misfit& misfit, std::uint64_t seed) {
  PipelineOptions o;
  o.association.mode = association::AssociationMode::kTruth;
  o.direct_labels = true;
  auto p =
      std::make_unique<Pipeline>(network(radars), std::make_shared<const AdditivePolarBias>(), o);
  std::mt19937_64 rng(seed);
  for (const RadarScan& s : generate(radars, misfit, rng)) p->addRadarScan(s);
  p->finish();
  return p;
}

struct Fit {
  double chi2 = 0.0, dof = 0.0;
};

// The data's chi-square at the estimate, unit by unit (eq. 33c), from the public units.
Fit fitOf(const Pipeline& p) {
  const auto* net = dynamic_cast<const NetworkEstimator*>(&p.estimator());
  EXPECT_NE(net, nullptr);
  Fit f;
  if (!net) return f;
  const BiasEstimate e = p.estimate();
  for (const LocalInformation* li : net->graph().ordered()) {
    const ResidualSum r = residualChi2(*li, e.mean);
    f.chi2 += r.chi2;
    f.dof += static_cast<double>(r.dof);
  }
  f.dof -= e.rank;
  return f;
}

TEST(PseudoDivergence, OnDataThatFitTheModelTheChiSquareFollowsItsDistribution) {
  double chi2 = 0.0, dof = 0.0;
  int diverged = 0;
  for (int k = 0; k < kRuns; ++k) {
    const std::uint64_t seed = kSeed + static_cast<std::uint64_t>(k);
    const auto p = run(3, {}, seed);
    const BiasEstimate e = p->estimate();
    if (e.status == SolveStatus::kDiverged) {
      ++diverged;
      std::printf("seed %llu diverged: %s\n", static_cast<unsigned long long>(seed),
                  p->estimator().divergenceReason().c_str());
    }
    const Fit f = fitOf(*p);
    chi2 += f.chi2;
    dof += f.dof;
  }
  // A false alarm has probability 1e-6 per run.
  EXPECT_EQ(diverged, 0) << "seeds from " << kSeed;
  // The sum over the runs is chi-square(sum of dof): its z-score within 4.5 (two-sided 7e-6).
  const double z = (chi2 - dof) / std::sqrt(2.0 * dof);
  std::printf("network, 3 radars, %d runs: chi2 / dof = %.4f (%.0f dof), z = %.2f\n", kRuns,
              chi2 / dof, dof, z);
  EXPECT_LT(std::abs(z), 4.5) << "seeds from " << kSeed;
}

// Every run, not most: the misfits below are far beyond the test's noise.
void expectEveryRunDiverged(int radars, const Misfit& misfit, const char* what) {
  for (int k = 0; k < 20; ++k) {
    const std::uint64_t seed = kSeed + 1000 + static_cast<std::uint64_t>(k);
    const auto p = run(radars, misfit, seed);
    const BiasEstimate e = p->estimate();
    ASSERT_EQ(e.status, SolveStatus::kDiverged) << what << ", seed " << seed;
    for (bool a : e.applied) EXPECT_FALSE(a) << what << ", seed " << seed;
    const std::string why = p->estimator().divergenceReason();
    EXPECT_NE(why.find("residual chi-square"), std::string::npos) << why;
    if (k == 0)
      std::printf("%s, seed %llu: %s\n", what, static_cast<unsigned long long>(seed), why.c_str());
  }
}

TEST(PseudoDivergence, NoiseLargerThanTheSitesSayIsReportedAndNotApplied) {
  expectEveryRunDiverged(3, {1.5, 0.0}, "network, noise 1.5 x the sigmas");
  expectEveryRunDiverged(2, {1.5, 0.0}, "pair, noise 1.5 x the sigmas");
}

TEST(PseudoDivergence, ABiasThatJumpsIsReportedAndNotApplied) {
  expectEveryRunDiverged(3, {1.0, 0.3 * kDeg}, "network, +0.3 deg at half time");
  expectEveryRunDiverged(2, {1.0, 0.3 * kDeg}, "pair, +0.3 deg at half time");
}

TEST(PseudoDivergence, PairwiseOnDataThatFitTheModelIsNeverFlagged) {
  int diverged = 0;
  for (int k = 0; k < kRuns; ++k) {
    const std::uint64_t seed = kSeed + 2000 + static_cast<std::uint64_t>(k);
    if (run(2, {}, seed)->estimate().status == SolveStatus::kDiverged) ++diverged;
  }
  EXPECT_EQ(diverged, 0) << "seeds from " << kSeed + 2000;
}

// The cost travels with a saved state: restored, the test gives the same verdict.
TEST(PseudoDivergence, ARestoredStateKeepsTheTest) {
  for (int radars : {2, 3}) {
    std::mt19937_64 rng(kSeed + 3000);
    const std::vector<RadarScan> scans = generate(radars, {1.0, 0.3 * kDeg}, rng);
    PipelineOptions o;
    o.association.mode = association::AssociationMode::kTruth;
    o.direct_labels = true;
    const auto model = std::make_shared<const AdditivePolarBias>();
    Pipeline whole(network(radars), model, o), first(network(radars), model, o);
    for (const RadarScan& s : scans) whole.addRadarScan(s);
    whole.finish();
    const std::size_t half = scans.size() / 2 + 5;  // past the jump
    for (std::size_t i = 0; i < half; ++i) first.addRadarScan(scans[i]);
    Pipeline second(network(radars), model, o);
    second.restore(stateFromJson(stateToJson(first.state()), "state"));
    for (std::size_t i = half; i < scans.size(); ++i) second.addRadarScan(scans[i]);
    second.finish();
    EXPECT_EQ(whole.estimate().status, SolveStatus::kDiverged) << radars << " radars";
    EXPECT_EQ(second.estimate().status, SolveStatus::kDiverged) << radars << " radars";
  }
}

}  // namespace
}  // namespace radreg::pipeline
