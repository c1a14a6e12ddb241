#include "radreg/sim/sweep.hpp"

#include <gtest/gtest.h>

#include "radreg/engine/error.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "test_util.hpp"

namespace radreg::sim {
namespace {

Scenario base() { return loadScenario(test::scenarioPath("paper-4.2-L5km.yaml")); }

TEST(Sweep, AxesAreListsOrRangesWithTheirEndIncluded) {
  EXPECT_EQ(parseSweepAxis("baseline_km=1,2,3.5", "--param").values,
            (std::vector<double>{1, 2, 3.5}));
  const SweepAxis r = parseSweepAxis("baseline_km=1:15:7", "--param");
  EXPECT_EQ(r.parameter, "baseline_km");
  EXPECT_EQ(r.values, (std::vector<double>{1, 8, 15}));
  EXPECT_EQ(parseSweepAxis("x=0:0.3:0.1", "--param").values.size(), 4u);
  for (const char* bad : {"baseline_km", "=1", "baseline_km=", "baseline_km=1,,2",
                          "baseline_km=1:2", "baseline_km=3:1:1", "baseline_km=1:2:0",
                          "baseline_km=abc", "baseline_km=1:1e9:1e-3", "x=nan"}) {
    try {
      parseSweepAxis(bad, "--param");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "--param") << bad;
    }
  }
}

TEST(Sweep, TheBaselineScalesTheNetworkAboutItsCentroid) {
  Scenario sc = base();
  const Vec3 centroid = 0.5 * (sc.radars[0].position + sc.radars[1].position);
  applySweepParameter(sc, "baseline_km", 12.0);
  EXPECT_NEAR((sc.radars[1].position - sc.radars[0].position).norm(), 12000.0, 1e-9);
  EXPECT_NEAR((0.5 * (sc.radars[0].position + sc.radars[1].position) - centroid).norm(), 0.0, 1e-9);
  EXPECT_THROW(applySweepParameter(sc, "baseline_km", 0.0), InputError);
}

TEST(Sweep, ARadarsParameterGoesToEveryRadarOrTheOneNamed) {
  Scenario sc = base();
  applySweepParameter(sc, "sigma_azimuth_deg", 0.1);
  for (const RadarSpec& r : sc.radars) EXPECT_DOUBLE_EQ(r.sigma[kAzimuth], 0.1 * kDegToRad);
  applySweepParameter(sc, "R2.bias_range_m", 75.0);
  EXPECT_EQ(sc.radars[0].bias[kRange], 0.0);
  EXPECT_EQ(sc.radars[1].bias[kRange], 75.0);
  applySweepParameter(sc, "R2.bias_time_offset_s", 0.25);
  EXPECT_EQ(sc.radars[1].bias[kTimeOffset], 0.25);
  applySweepParameter(sc, "seed", 42);
  EXPECT_EQ(sc.seed, 42u);
  try {
    applySweepParameter(sc, "R9.bias_range_m", 1.0);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("R9"), std::string::npos) << e.what();
  }
  EXPECT_THROW(applySweepParameter(sc, "bias_height_m", 1.0), InputError);  // 3-D radars
  EXPECT_THROW(applySweepParameter(sc, "wobble", 1.0), InputError);
  EXPECT_THROW(applySweepParameter(sc, "seed", -1.0), InputError);
}

TEST(Sweep, TheGridIsEveryCombinationTheLastAxisFastest) {
  const auto points =
      sweepScenarios(base(), {parseSweepAxis("baseline_km=1,15", "p"),
                              parseSweepAxis("R2.bias_azimuth_deg=0.1,0.2,0.3", "p")});
  ASSERT_EQ(points.size(), 6u);
  EXPECT_EQ(points[0].name, "paper-4.2-L5km-baseline_km1-R2.bias_azimuth_deg0.1");
  EXPECT_EQ(points[1].name, "paper-4.2-L5km-baseline_km1-R2.bias_azimuth_deg0.2");
  EXPECT_EQ(points[5].name, "paper-4.2-L5km-baseline_km15-R2.bias_azimuth_deg0.3");
  EXPECT_EQ(points[5].scenario.name, points[5].name);
  EXPECT_NEAR(points[5].scenario.radars[1].bias[kAzimuth], 0.3 * kDegToRad, 1e-15);
  EXPECT_NEAR(
      (points[4].scenario.radars[1].position - points[4].scenario.radars[0].position).norm(),
      15000.0, 1e-9);
  // Written and read back: the same scenario.
  const Scenario again = parseScenario(toYaml(points[4].scenario), "sweep");
  EXPECT_EQ(again.name, points[4].name);
  EXPECT_NEAR(again.radars[1].position[0] - again.radars[0].position[0], 15000.0, 1e-6);
  // A value the scenario cannot take is refused, naming the point and the field.
  try {
    sweepScenarios(base(), {parseSweepAxis("sigma_range_m=50,-1", "p")});
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sigma_range_m-1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("range"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace radreg::sim
