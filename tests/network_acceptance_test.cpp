// Network registration at 200 Monte Carlo runs: the graph-scheduled production path against
// the exact reference, the naive baseline's over-confidence, and the gauge from references.
#include <gtest/gtest.h>

#include "radreg/sim/monte_carlo.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "test_util.hpp"

namespace radreg::sim {
namespace {

MonteCarloSummary study(const std::string& file, Fusion fusion, int runs = 200) {
  MonteCarloOptions o;
  o.runs = runs;
  o.fusion = fusion;
  o.time_series = false;
  return runMonteCarlo(loadScenario(test::scenarioPath(file)), o);
}

TEST(NetworkAcceptance, GraphMatchesExactAndIsConsistentNaiveIsNot) {
  const MonteCarloSummary exact = study("network-4.yaml", Fusion::kExact);
  const MonteCarloSummary graph = study("network-4.yaml", Fusion::kGraph);
  const MonteCarloSummary naive = study("network-4.yaml", Fusion::kNaive);
  for (std::size_t r = 0; r < exact.radars.size(); ++r) {
    for (int k = 0; k < kBiasDim; ++k) {
      const ComponentStats& e = exact.radars[r].components[k];
      const ComponentStats& g = graph.radars[r].components[k];
      EXPECT_NEAR(g.rms_error, e.rms_error, 0.05 * e.rms_error) << r << " " << k;
      // Every target is seen by 3-4 radars: an efficient estimator's RMS over 200 runs is
      // within 4 sd (1.2x) of the bound.
      EXPECT_LE(g.rms_over_sigma, 1.2 * g.crlb_over_sigma) << r << " " << k;
    }
  }
  EXPECT_TRUE(graph.nees_interval95.contains(graph.nees_mean)) << graph.briefReport();
  EXPECT_GT(naive.nees_mean, naive.nees_interval95.hi) << naive.briefReport();
  ASSERT_EQ(graph.components.size(), 1u);
  EXPECT_TRUE(graph.components[0].observable);
}

TEST(NetworkAcceptance, ReferenceOrCooperativeTargetsFixTheGauge) {
  const MonteCarloSummary free = study("network-4-short.yaml", Fusion::kGraph);
  for (const char* file : {"network-4-short-reference.yaml", "network-4-short-cooperative.yaml"}) {
    const MonteCarloSummary fixed = study(file, Fusion::kGraph);
    EXPECT_TRUE(fixed.nees_interval95.contains(fixed.nees_mean)) << fixed.briefReport();
    for (std::size_t r = 1; r < fixed.radars.size(); ++r) {
      const ComponentStats& f = free.radars[r].components[kRange];
      const ComponentStats& g = fixed.radars[r].components[kRange];
      // On a 2 km square the absolute range bias is known to ~0.5 sigma; with the gauge
      // fixed, to a few per cent: by the reported sigma and by the Monte Carlo RMS.
      EXPECT_LT(g.mean_sigma_over_sigma, 0.2 * f.mean_sigma_over_sigma) << file << " " << r;
      EXPECT_LT(g.rms_over_sigma, 0.2 * f.rms_over_sigma) << file << " " << r;
      for (int k = 0; k < kBiasDim; ++k)
        EXPECT_LE(fixed.radars[r].components[k].rms_over_sigma,
                  1.2 * fixed.radars[r].components[k].crlb_over_sigma)
            << file << " " << r << " " << k;
    }
  }
}

}  // namespace
}  // namespace radreg::sim

namespace radreg::sim {
namespace {

TEST(NetworkAcceptance, ConsistencyChecksNameTheFaultyRadar) {
  // 100 runs each. Fault-free: the check's family-wise false-alarm probability is 0.01, so
  // >= 95 % of runs without alarm is 4 sd of a Binomial(100, 0.01) inside the requirement.
  // Faults on R3: named in >= 95 % of runs.
  const MonteCarloSummary clean = study("network-4.yaml", Fusion::kGraph, 100);
  ASSERT_TRUE(clean.consistency.enabled);
  EXPECT_LE(clean.consistency.alarm_rate, 0.05);
  for (const char* file : {"network-4-bias-jump.yaml", "network-4-survey-error.yaml"}) {
    const MonteCarloSummary s = study(file, Fusion::kGraph, 100);
    EXPECT_GE(s.consistency.suspect_rate[2], 0.95) << file;
    for (int r : {0, 1, 3}) EXPECT_LE(s.consistency.suspect_rate[r], 0.05) << file << " " << r;
  }
}

}  // namespace
}  // namespace radreg::sim
