// The joint association-registration front end on dense scenarios it was not tuned on:
// precision and recall of the track-to-track links on every radar pair, in the steady state.
#include <gtest/gtest.h>

#include "radreg/sim/monte_carlo.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "test_util.hpp"

namespace radreg::sim {
namespace {

class DenseAssociation : public ::testing::TestWithParam<const char*> {};

TEST_P(DenseAssociation, EveryPairAtLeast99PercentPrecisionAndRecall) {
  // The 99 % is the requirement, not a fit: measured 99.92-100 % (4 runs, seed of the file).
  // Each pair scores 16,000-43,000 links per run, so the sampling sd of a 0.1 % miss rate
  // over 4 runs is about 0.01 %; a front end at 99 % would fail by tens of sd.
  const Scenario sc = loadScenario(test::scenarioPath(GetParam()));
  MonteCarloOptions o;
  o.runs = 4;
  o.time_series = false;
  o.association.mode = association::AssociationMode::kEstimated;
  const MonteCarloSummary s = runMonteCarlo(sc, o);
  ASSERT_TRUE(s.association.enabled);
  ASSERT_EQ(s.association.pairs.size(), 6u);
  for (const sim::PairScore& p : s.association.pairs) {
    const std::string pair = sc.radars[p.a].id + "-" + sc.radars[p.b].id;
    EXPECT_GT(p.true_links, 10000) << pair;
    EXPECT_GE(p.precision(), 0.99) << GetParam() << " " << pair << " seed " << sc.seed;
    EXPECT_GE(p.recall(), 0.99) << GetParam() << " " << pair << " seed " << sc.seed;
  }
  // Registration made the picture better, not worse.
  EXPECT_LT(s.association.gospa_after, s.association.gospa_before);
  EXPECT_LT(s.association.duplicates_after, s.association.duplicates_before);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, DenseAssociation,
                         ::testing::Values("association-dense.yaml",
                                           "association-dense-clutter.yaml",
                                           "association-dense-line.yaml",
                                           "association-dense-triangle.yaml"));

}  // namespace
}  // namespace radreg::sim
