// The seed's scenarios (sections 4.2 and 4.3, all six baselines, and 4.2 at 5 km with radars
// that report height) at 200 Monte Carlo runs: the fused, re-linearised pseudo-measurement
// estimator must reach the static Cramer-Rao bound.
#include <gtest/gtest.h>

#include "radreg/sim/monte_carlo.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "test_util.hpp"

namespace radreg::sim {
namespace {

class PaperAcceptance : public ::testing::TestWithParam<const char*> {};

TEST_P(PaperAcceptance, FusedReachesTheBoundAndIsConsistent) {
  const Scenario sc = loadScenario(test::scenarioPath(GetParam()));
  MonteCarloOptions o;
  o.runs = 200;
  o.time_series = false;
  const MonteCarloSummary s = runMonteCarlo(sc, o);
  ASSERT_EQ(s.status, MonteCarloStatus::kOk) << s.briefReport();
  // An efficient estimator's RMS over 200 runs scatters about the bound with a relative sd of
  // about 1/sqrt(2 * 200) = 5 %; 1.20 (the criterion) is 4 sd above it.
  for (const RadarStats& r : s.radars) {
    for (int k = 0; k < kBiasDim; ++k) {
      const ComponentStats& c = r.components[k];
      EXPECT_LE(c.rms_over_sigma, 1.20 * c.crlb_over_sigma)
          << r.id << " " << biasComponentName(k) << " seed " << s.seed;
    }
    // The decision rule must not make the reports worse than leaving them uncompensated. A
    // biased radar's reports must get better. An unbiased radar can only lose: its component
    // is applied falsely in 0.27 % of runs (|estimate| >= 3 posterior sigmas), adding at most
    // ~(3 sigma_post)^2 / 370 ~ 1e-4 of a report's squared error on average; allow 1e-3.
    const bool biased = r.components[kRange].truth != 0.0 || r.components[kAzimuth].truth != 0.0 ||
                        r.components[kElevation].truth != 0.0;
    if (biased) {
      EXPECT_LT(r.position_rms_compensated_m, r.position_rms_raw_m) << r.id << " seed " << s.seed;
    } else {
      EXPECT_LE(r.position_rms_compensated_m, r.position_rms_raw_m * (1.0 + 1e-3))
          << r.id << " seed " << s.seed;
    }
  }
  EXPECT_TRUE(s.nees_interval95.contains(s.nees_mean)) << s.briefReport();
  EXPECT_EQ(s.intake.used, s.intake.received);
}

INSTANTIATE_TEST_SUITE_P(Seed, PaperAcceptance,
                         ::testing::Values("paper-4.2-L1km.yaml", "paper-4.2-L2km.yaml",
                                           "paper-4.2-L3km.yaml", "paper-4.2-L5km.yaml",
                                           "paper-4.2-L10km.yaml", "paper-4.2-L15km.yaml",
                                           "paper-4.3-L1km.yaml", "paper-4.3-L2km.yaml",
                                           "paper-4.3-L3km.yaml", "paper-4.3-L5km.yaml",
                                           "paper-4.3-L10km.yaml", "paper-4.3-L15km.yaml",
                                           // both radars reporting height (docs/model.md sec. 17)
                                           "paper-4.2-L5km-height.yaml"),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

}  // namespace
}  // namespace radreg::sim
