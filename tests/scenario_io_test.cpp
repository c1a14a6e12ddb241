#include "radreg/sim/scenario_io.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "radreg/engine/error.hpp"
#include "test_util.hpp"

namespace radreg::sim {
namespace {

const char* kGood = R"(name: t
period_s: 4.0
duration_s: 40
seed: 3
radars:
  - id: R1
    position_m: [-2500, 0, 0]
    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}
  - id: R2
    position_m: [2500, 0, 0]
    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}
    bias:  {range_m: 50, azimuth_deg: -0.3, elevation_deg: 0.3}
targets:
  - id: T1
    position_m: [80000, 40000, 11000]
    speed_kmh: 936
    course_deg: 281
  - id: T2
    position_m: [10000, 30000, 500]
    velocity_mps: [0, -41.7, 0]
)";

std::string replaced(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

// Parses `text` expecting an InputError; returns its message.
std::string errorOf(const std::string& text) {
  try {
    parseScenario(text, "case.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

void expectMessage(const std::string& msg, std::initializer_list<const char*> parts) {
  for (const char* p : parts)
    EXPECT_NE(msg.find(p), std::string::npos) << "'" << p << "' not in: " << msg;
}

TEST(ScenarioIo, ParsesTheSchema) {
  const Scenario sc = parseScenario(kGood, "good.yaml");
  EXPECT_EQ(sc.name, "t");
  EXPECT_EQ(sc.numScans(), 10);
  EXPECT_DOUBLE_EQ(sc.scanTime(0), 4.0);
  EXPECT_EQ(sc.seed, 3u);
  ASSERT_EQ(sc.radars.size(), 2u);
  EXPECT_NEAR(sc.radars[1].bias[kAzimuth], -0.3 * kDegToRad, 1e-15);
  EXPECT_NEAR(sc.radars[0].sigma[kElevation], 0.3 * kDegToRad, 1e-15);
  EXPECT_EQ(sc.radars[0].bias, BiasVec::Zero());  // bias is optional
  // 936 km/h on course 281 deg: the schema's example velocity.
  EXPECT_NEAR(sc.targets[0].velocity[kEast], -255.2, 0.05);
  EXPECT_NEAR(sc.targets[0].velocity[kNorth], 49.6, 0.05);
  EXPECT_DOUBLE_EQ(sc.targets[1].velocity[kNorth], -41.7);
}

TEST(ScenarioIo, AcceptsJson) {
  const char* json = R"({"name": "j", "period_s": 4, "duration_s": 8,
    "radars": [{"id": "A", "position_m": [0, 0, 0],
                "sigma": {"range_m": 10, "azimuth_deg": 0.1, "elevation_deg": 0.1}},
               {"id": "B", "position_m": [1000, 0, 0],
                "sigma": {"range_m": 10, "azimuth_deg": 0.1, "elevation_deg": 0.1},
                "bias": {"range_m": 5, "azimuth_deg": 0, "elevation_deg": 0}}],
    "targets": [{"id": "T", "position_m": [0, 50000, 3000], "velocity_mps": [100, 0, 0]}]})";
  const Scenario sc = parseScenario(json, "j.json");
  EXPECT_EQ(sc.radars[1].bias[kRange], 5.0);
  EXPECT_EQ(sc.numScans(), 2);
}

TEST(ScenarioIo, RoundTripsThroughYaml) {
  const Scenario a = parseScenario(kGood, "good.yaml");
  const Scenario b = parseScenario(toYaml(a), "again.yaml");
  EXPECT_EQ(b.name, a.name);
  for (std::size_t i = 0; i < a.radars.size(); ++i) {
    EXPECT_LT((a.radars[i].bias - b.radars[i].bias).norm(), 1e-15);
    EXPECT_LT((a.radars[i].sigma - b.radars[i].sigma).norm(), 1e-15);
  }
  EXPECT_LT((a.targets[0].velocity - b.targets[0].velocity).norm(), 1e-12);
}

TEST(ScenarioIo, RejectsUnknownKey) {
  expectMessage(errorOf(replaced("seed: 3", "seed: 3\nsead: 4")),
                {"case.yaml:", "sead", "unknown key"});
  expectMessage(
      errorOf(replaced("range_m: 50, azimuth_deg: -0.3", "range_m: 50, azimth_deg: -0.3")),
      {"radars[1].bias.azimth_deg", "unknown key", "allowed: range_m"});
}

TEST(ScenarioIo, ARadarThatMeasuresHeightAndItsEstimateList) {
  const std::string h = replaced(
      "    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}\n"
      "    bias:  {range_m: 50, azimuth_deg: -0.3, elevation_deg: 0.3}",
      "    measures: [range, azimuth, height]\n"
      "    sigma: {range_m: 50, azimuth_deg: 0.3, height_m: 150}\n"
      "    bias:  {range_m: 50, azimuth_deg: -0.3, height_m: 20}");
  const Scenario sc = parseScenario(h, "h.yaml");
  EXPECT_EQ(sc.radars[1].measures, Measures::kRangeAzimuthHeight);
  EXPECT_EQ(sc.radars[1].sigma[kHeight], 150.0);
  EXPECT_EQ(sc.radars[1].bias[kHeight], 20.0);
  // A height bias is not estimated unless listed.
  EXPECT_EQ(sc.radars[1].estimate, (std::array<bool, kBiasDim>{true, true, false}));
  EXPECT_EQ(sc.radars[0].estimate, (std::array<bool, kBiasDim>{true, true, true}));
  EXPECT_FALSE(sc.priors()[1].estimate[kHeight]);
  const Scenario back = parseScenario(toYaml(sc), "again.yaml");
  EXPECT_EQ(back.radars[1].measures, Measures::kRangeAzimuthHeight);
  EXPECT_EQ(back.radars[1].estimate, sc.radars[1].estimate);
  EXPECT_EQ(back.radars[1].bias, sc.radars[1].bias);
  const std::string with_list =
      replaced("    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}\n  - id: R2",
               "    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}\n"
               "    estimate: [azimuth_deg]\n  - id: R2");
  const Scenario e = parseScenario(with_list, "e.yaml");
  EXPECT_EQ(e.radars[0].estimate, (std::array<bool, kBiasDim>{false, true, false}));
  EXPECT_EQ(parseScenario(toYaml(e), "again.yaml").radars[0].estimate, e.radars[0].estimate);
  // Bad entries name the field and the value.
  auto estimate = [&](const char* list) {
    return errorOf(
        replaced("    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}\n  - id: R2",
                 std::string("    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}\n"
                             "    estimate: ") +
                     list + "\n  - id: R2"));
  };
  expectMessage(estimate("[range_m, clock_s]"),
                {"radars[0].estimate[1]", "range_gain, time_offset_s", "'clock_s'"});
  EXPECT_EQ(
      parseScenario(replaced("    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}\n"
                             "  - id: R2",
                             "    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}\n"
                             "    estimate: [range_m, range_gain]\n  - id: R2"),
                    "g.yaml")
          .radars[0]
          .estimate,
      (std::array<bool, kBiasDim>{true, false, false, true}));
  // A time offset: in the list, under bias (checked against kMaxTimeOffsetS), back again.
  const Scenario clock = parseScenario(
      replaced("    bias:  {range_m: 50, azimuth_deg: -0.3, elevation_deg: 0.3}",
               "    bias:  {range_m: 50, azimuth_deg: -0.3, elevation_deg: 0.3, "
               "time_offset_s: 0.5}\n    estimate: [range_m, azimuth_deg, time_offset_s]"),
      "c.yaml");
  EXPECT_EQ(clock.radars[1].estimate, (std::array<bool, kBiasDim>{true, true, false, false, true}));
  EXPECT_EQ(clock.radars[1].bias[kTimeOffset], 0.5);
  const Scenario clock_back = parseScenario(toYaml(clock), "again.yaml");
  EXPECT_EQ(clock_back.radars[1].bias, clock.radars[1].bias);
  EXPECT_EQ(clock_back.radars[1].estimate, clock.radars[1].estimate);
  expectMessage(errorOf(replaced("    bias:  {range_m: 50, azimuth_deg: -0.3, elevation_deg: 0.3}",
                                 "    bias:  {range_m: 50, azimuth_deg: -0.3, elevation_deg: 0.3, "
                                 "time_offset_s: 12}")),
                {"radars[1].bias.time_offset_s", "inside (-10, 10) s", "12"});
  expectMessage(estimate("[height_m]"),
                {"radars[0].estimate[0]", "range_m, azimuth_deg, elevation_deg"});
  expectMessage(estimate("[range_m, range_m]"), {"radars[0].estimate[1]", "twice"});
  expectMessage(errorOf(replaced("    position_m: [2500, 0, 0]",
                                 "    position_m: [2500, 0, 0]\n    measures: [range, height]")),
                {"radars[1].measures", "[range, azimuth, height]"});
  // Found by fuzz_scenario: a bias change that is not a mapping.
  expectMessage(errorOf(replaced("    position_m: [2500, 0, 0]",
                                 "    position_m: [2500, 0, 0]\n    bias_change: 200000")),
                {"radars[1].bias_change", "must be a mapping, got '200000'"});
  // An elevation key for a radar that measures height.
  expectMessage(
      errorOf(replaced("    position_m: [2500, 0, 0]",
                       "    position_m: [2500, 0, 0]\n    measures: [range, azimuth, height]")),
      {"radars[1].sigma.elevation_deg", "allowed: range_m, azimuth_deg, height_m"});
}

TEST(ScenarioIo, RefractionNeedsACurvedEarth) {
  expectMessage(errorOf(replaced("    position_m: [2500, 0, 0]",
                                 "    position_m: [2500, 0, 0]\n    refraction_k: 1.333")),
                {"radars[1].refraction_k", "needs a curved earth"});
  const Scenario sc = loadScenario(test::scenarioPath("network-wgs84-refraction.yaml"));
  for (const RadarSpec& r : sc.radars) EXPECT_NEAR(r.refraction_k, 4.0 / 3.0, 1e-15);
  EXPECT_EQ(sc.sites()[1].refraction_k, sc.radars[1].refraction_k);
  EXPECT_EQ(parseScenario(toYaml(sc), "again.yaml").radars[2].refraction_k,
            sc.radars[2].refraction_k);
  // A bent ray sees a point higher than a straight one would.
  const Vec3 p = sc.radars[0].position + Vec3(0.0, 200e3, 0.0);
  RadarSpec straight = sc.radars[0];
  straight.refraction_k = 1.0;
  EXPECT_GT(sc.radars[0].truePolar(p)[kElevation], straight.truePolar(p)[kElevation]);
}

TEST(ScenarioIo, RejectsMissingOrBadSigma) {
  expectMessage(
      errorOf(replaced("    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}\n  - id: R2",
                       "  - id: R2")),
      {"case.yaml", "radars[0].sigma", "is required"});
  expectMessage(
      errorOf(replaced("{range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}\n  - id: R2",
                       "{range_m: -50, azimuth_deg: 0.3, elevation_deg: 0.3}\n  - id: R2")),
      {"case.yaml:8", "radars[0].sigma.range_m", "must be > 0", "'-50'"});
  expectMessage(errorOf(replaced("{range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}\n  - id: R2",
                                 "{range_m: 50, elevation_deg: 0.3}\n  - id: R2")),
                {"radars[0].sigma.azimuth_deg", "is required"});
  expectMessage(errorOf(replaced("{range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}\n  - id: R2",
                                 "{range_m: 0, azimuth_deg: 0.3, elevation_deg: 0.3}\n  - id: R2")),
                {"radars[0].sigma.range_m", "must be > 0", "'0'"});
}

TEST(ScenarioIo, RejectsDuplicateIds) {
  expectMessage(errorOf(replaced("id: R2", "id: R1")), {"radars[1].id", "duplicate id 'R1'"});
  expectMessage(errorOf(replaced("id: T2", "id: T1")), {"targets[1].id", "duplicate id 'T1'"});
}

TEST(ScenarioIo, RejectsNonPositivePeriod) {
  expectMessage(errorOf(replaced("period_s: 4.0", "period_s: 0")),
                {"case.yaml:2", "period_s", "must be > 0", "'0'"});
  expectMessage(errorOf(replaced("period_s: 4.0", "period_s: -4")), {"period_s", "'-4'"});
}

TEST(ScenarioIo, RejectsNanAndInf) {
  expectMessage(errorOf(replaced("position_m: [-2500, 0, 0]", "position_m: [.nan, 0, 0]")),
                {"radars[0].position_m[0]", "must be finite", "'.nan'"});
  expectMessage(errorOf(replaced("azimuth_deg: -0.3", "azimuth_deg: .inf")),
                {"radars[1].bias.azimuth_deg", "must be finite", "'.inf'"});
  expectMessage(errorOf(replaced("duration_s: 40", "duration_s: .inf")), {"duration_s", "'.inf'"});
}

TEST(ScenarioIo, RejectsEmptyRadarList) {
  std::string s = kGood;
  const auto a = s.find("radars:");
  const auto b = s.find("targets:");
  s.replace(a, b - a, "radars: []\n");
  expectMessage(errorOf(s), {"case.yaml", "radars", "must be a non-empty list"});
}

TEST(ScenarioIo, RejectsOtherBadValues) {
  expectMessage(errorOf(replaced("position_m: [-2500, 0, 0]", "position_m: [-2500, 0]")),
                {"radars[0].position_m", "list of 3 numbers"});
  expectMessage(errorOf(replaced("speed_kmh: 936", "speed_kmh: fast")),
                {"targets[0].speed_kmh", "must be a number", "'fast'"});
  expectMessage(errorOf(replaced("    velocity_mps: [0, -41.7, 0]",
                                 "    velocity_mps: [0, -41.7, 0]\n    course_deg: 3")),
                {"targets[1]", "either velocity_mps or speed_kmh"});
  expectMessage(errorOf(replaced("duration_s: 40", "duration_s: 2")),
                {"duration_s", ">= period_s"});
  expectMessage(errorOf(replaced("seed: 3", "seed: 1.5")), {"seed", "whole number"});
  expectMessage(errorOf("name: [unclosed"), {"case.yaml:", "not valid YAML"});
  expectMessage(errorOf(""), {"case.yaml", "is empty"});
}

TEST(ScenarioIo, AsynchronousRadarKeys) {
  const std::string radar1 =
      "    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}\n  - id: R2";
  const std::string keys =
      "    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}\n"
      "    max_range_m: 200000\n    period_s: 5\n    phase_s: 1.5\n    clutter_per_scan: 3\n"
      "    silent: [{from_s: 10, to_s: 20}]\n  - id: R2";
  const Scenario sc = parseScenario(replaced(radar1, keys), "case.yaml");
  ASSERT_TRUE(sc.radars[0].period_s && sc.radars[0].phase_s);
  EXPECT_EQ(*sc.radars[0].period_s, 5.0);
  EXPECT_EQ(sc.radars[0].clutter_per_scan, 3.0);
  EXPECT_TRUE(sc.radars[0].silentAt(15.0));
  EXPECT_FALSE(sc.synchronous());
  EXPECT_EQ(sc.radarScanTimes(0),
            (std::vector<double>{1.5, 6.5, 11.5, 16.5, 21.5, 26.5, 31.5, 36.5}));
  EXPECT_EQ(parseScenario(toYaml(sc), "again.yaml").radars[0].silent, sc.radars[0].silent);
  auto with = [&](const std::string& extra) {
    return replaced(radar1, "    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}\n" +
                                extra + "\n  - id: R2");
  };
  expectMessage(errorOf(with("    period_s: -4")), {"radars[0].period_s", "-4"});
  expectMessage(errorOf(with("    phase_s: -1")), {"radars[0].phase_s", "-1"});
  expectMessage(errorOf(with("    clutter_per_scan: -2")), {"radars[0].clutter_per_scan", "-2"});
  expectMessage(errorOf(with("    clutter_per_scan: 2")),
                {"radars[0].clutter_per_scan", "max_range_m"});
  expectMessage(errorOf(with("    silent: [{from_s: 30, to_s: 20}]")),
                {"radars[0].silent[0]", "after from_s"});
}

TEST(ScenarioIo, MissingFileIsAnInputError) {
  try {
    loadScenario("/nonexistent/x.yaml");
    FAIL();
  } catch (const InputError& e) {
    expectMessage(e.what(), {"/nonexistent/x.yaml", "cannot open"});
  }
}

TEST(ScenarioIo, ShippedPaperScenariosMatchTheSeedTable) {
  // docs/model.md, sec. 6: 11 targets, 150 scans of 4 s, sigma 50 m / 0.3 deg / 0.3 deg.
  const double speeds_kmh[] = {936, 150, 150, 800, 1000, 700, 1000, 800, 800, 50, 900};
  const double altitudes_km[] = {11, 0.5, 1.5, 11, 10, 3.5, 10, 4, 4, 2.5, 1};
  for (int L : {1, 2, 3, 5, 10, 15}) {
    for (const char* c : {"4.2", "4.3"}) {
      const std::string name = std::string("paper-") + c + "-L" + std::to_string(L) + "km.yaml";
      const Scenario sc = loadScenario(test::scenarioPath(name));
      EXPECT_EQ(sc.numScans(), 150) << name;
      ASSERT_EQ(sc.targets.size(), 11u);
      EXPECT_NEAR((sc.radars[1].position - sc.radars[0].position).norm(), 1000.0 * L, 1e-9);
      for (std::size_t t = 0; t < 11; ++t) {
        EXPECT_NEAR(sc.targets[t].velocity.norm() * 3.6, speeds_kmh[t], 1e-9) << name << t;
        EXPECT_NEAR(sc.targets[t].position[kUp], altitudes_km[t] * 1000.0, 1e-9);
      }
      EXPECT_EQ(sc.radars[0].bias, BiasVec::Zero());
      EXPECT_NEAR(sc.radars[1].bias[kAzimuth], -0.3 * kDegToRad, 1e-15);
      EXPECT_EQ(sc.radars[1].bias[kRange], std::string(c) == "4.2" ? 50.0 : 0.0);
    }
  }
}

}  // namespace
}  // namespace radreg::sim

namespace radreg::sim {
namespace {

TEST(ScenarioIo, ManoeuvresParseRoundTripAndNameBadFields) {
  const Scenario sc = loadScenario(test::scenarioPath("paper-4.2-L1km-manoeuvring.yaml"));
  ASSERT_EQ(sc.targets[0].turns.size(), 1u);
  EXPECT_DOUBLE_EQ(sc.targets[0].turns[0].from_s, 100.0);
  EXPECT_DOUBLE_EQ(sc.targets[0].turns[0].rate, 3.0 * kDegToRad);
  EXPECT_DOUBLE_EQ(sc.targets[1].random_acceleration_mps2, 0.5);
  const Scenario back = parseScenario(toYaml(sc), "round trip");
  EXPECT_DOUBLE_EQ(back.targets[0].turns[0].to_s, 160.0);
  EXPECT_NEAR(back.targets[0].turns[0].rate, 3.0 * kDegToRad, 1e-15);
  EXPECT_DOUBLE_EQ(back.targets[1].random_acceleration_mps2, 0.5);
  auto error = [](const std::string& target_line) {
    const std::string text = R"(name: t
period_s: 4
duration_s: 100
seed: 1
radars:
  - id: R1
    position_m: [0, 0, 0]
    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}
  - id: R2
    position_m: [1000, 0, 0]
    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}
targets:
  - )" + target_line + "\n";
    try {
      parseScenario(text, "test.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string base = "{id: T1, position_m: [5e4, 0, 1e3], speed_kmh: 500, course_deg: 0";
  EXPECT_NE(error(base + ", turns: [{from_s: 50, to_s: 40, rate_deg_s: 3}]}")
                .find("targets[0].turns[0].to_s"),
            std::string::npos);
  EXPECT_NE(
      error(base + ", random_acceleration_mps2: -1}").find("targets[0].random_acceleration_mps2"),
      std::string::npos);
  EXPECT_NE(error(base + ", turns: [{from_s: 0, to_s: 40, rate: 3}]}").find("rate"),
            std::string::npos);
}

TEST(ScenarioIo, NothingIsDroppedSilently) {
  // yaml-cpp keeps the first of two equal keys and loads documents one at a time.
  expectMessage(errorOf(std::string(kGood) + "name: u\n"), {"case.yaml:", "duplicate key 'name'"});
  expectMessage(errorOf(replaced(
                    "range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}\n  - id: R2",
                    "range_m: 50, range_m: 5, azimuth_deg: 0.3, elevation_deg: 0.3}\n  - id: R2")),
                {"radars[0].sigma.range_m", "duplicate key"});
  expectMessage(errorOf(std::string(kGood) + "---\nname: u\n"), {"more than one document"});
  expectMessage(errorOf("{\"name\": \"a\"} {\"name\": \"b\"}"), {"more than one document"});
  expectMessage(errorOf("? [a, b]\n: 1\n"), {"(key)", "plain name"});
}

TEST(ScenarioIo, AliasLoopsBombsAndTrailingCommasAreErrors) {
  expectMessage(errorOf("a: &x [*x]\n"), {"nested deeper than"});
  std::string bomb = "a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (int i = 1; i < 9; ++i) {
    const std::string n = std::to_string(i);
    bomb += "a";
    bomb += n;
    bomb += ": &a";
    bomb += n;
    bomb += " [";
    for (int k = 0; k < 10; ++k) {
      if (k) bomb += ", ";
      bomb += "*a";
      bomb += std::to_string(i - 1);
    }
    bomb += "]\n";
  }
  expectMessage(errorOf(bomb), {"aliases are expanded"});
  // yaml-cpp 0.7's LoadAll never returns on these (found by fuzz_scenario): a ',' it cannot
  // place shows as a second document.
  for (const char* hang :
       {"{},", "[] ,", "{}\n,", "\"s\",", "[[a]], b", ",", ",s\"", " ,", "# c\n,", "---\n,",
        "a: 1\n---\n{} ,", "&s\",", "!t ,", "&a !t [1] ,", "- a\n,", "  - {a: 1}\n , b: 2"})
    expectMessage(errorOf(hang), {"case.yaml:", "more than one document"});
  expectMessage(errorOf(std::string("a: 1\n\0,\x01", 9)),
                {"case.yaml:2:", "control character (code 0)"});
  expectMessage(errorOf("%YAML 1.2\n---\nname: x\n"), {"case.yaml:1:", "directive"});
  expectMessage(errorOf("name: a\xff\xfe\n"), {"case.yaml:1:", "not UTF-8"});
  EXPECT_NO_THROW(parseScenario(replaced("name: t", "name: Zürich-Ost"), "x"));
  // An apostrophe inside a plain scalar opens no quote; a comma inside quotes is text.
  EXPECT_NO_THROW(parseScenario(replaced("name: t", "name: it's, a \"test\""), "x"));
  EXPECT_NO_THROW(parseScenario(replaced("name: t", "name: 'a, b'  # c, d"), "x"));
}

TEST(ScenarioIo, ValueRulesNameTheLine) {
  // Found by validate() after parsing: the line is still the field's.
  expectMessage(errorOf(replaced("azimuth_deg: -0.3", "azimuth_deg: 190")),
                {"case.yaml:12: radars[1].bias.azimuth_deg", "(-180, 180]", "190"});
  expectMessage(errorOf(replaced("speed_kmh: 936", "speed_kmh: 15000")),
                {"case.yaml:14: targets[0].velocity_mps", "km/h"});
  expectMessage(errorOf(replaced("duration_s: 40", "duration_s: 1e12")),
                {"case.yaml:3: duration_s", "scans"});
}

TEST(ScenarioIo, LimitsAreRefusedBeforeAnythingIsAllocated) {
  Scenario sc = parseScenario(kGood, "x");
  sc.duration_s = 1e12;
  EXPECT_THROW(sc.validate(), InputError);
  sc = parseScenario(kGood, "x");
  sc.radars[1].period_s = 1e-6;
  EXPECT_THROW(sc.validate(), InputError);
  sc = parseScenario(kGood, "x");
  sc.radars[1].clutter_per_scan = 1e6;
  sc.radars[1].max_range_m = 1e5;
  EXPECT_THROW(sc.validate(), InputError);
  sc = parseScenario(kGood, "x");
  sc.targets.resize(static_cast<std::size_t>(Limits::kMaxRadarTargetPairs / 2) + 1, sc.targets[0]);
  EXPECT_THROW(sc.validate(), InputError);
  sc = parseScenario(kGood, "x");
  for (RadarSpec& r : sc.radars) r.reference = true;
  EXPECT_THROW(sc.validate(), InputError);
}

TEST(ScenarioIo, AFolderIsNotAScenario) {
  try {
    loadScenario(RADREG_TEST_SCENARIO_DIR);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    expectMessage(e.what(), {"is a folder"});
  }
}

}  // namespace
}  // namespace radreg::sim

namespace radreg::sim {
namespace {

const char* kWgs84 = R"(name: w
period_s: 5
duration_s: 100
radars:
  - id: R1
    position_wgs84: {lat_deg: 48.354, lon_deg: 11.786, height_m: 520}
    sigma: {range_m: 40, azimuth_deg: 0.06, elevation_deg: 0.08}
  - id: R2
    position_wgs84: {lat_deg: 50.033, lon_deg: 8.571, height_m: 140}
    sigma: {range_m: 40, azimuth_deg: 0.06, elevation_deg: 0.08}
targets:
  - {id: T1, position_wgs84: {lat_deg: 49.0, lon_deg: 10.0, height_m: 10000}, speed_kmh: 900, course_deg: 90}
)";

std::string wgs84With(const std::string& from, const std::string& to) {
  std::string s = kWgs84;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(ScenarioIo, Wgs84SitesAndGreatCircleTargets) {
  const Scenario sc = parseScenario(kWgs84, "w.yaml");
  const pipeline::GeodeticFrame frame({48.354, 11.786, 520.0});  // the first radar's site
  const auto sites = sc.sites();
  EXPECT_LT(sites[0].position.norm(), 1e-6);
  EXPECT_LT((sites[1].position - frame.position({50.033, 8.571, 140.0})).norm(), 1e-6);
  EXPECT_LT((sites[1].axes - frame.axes({50.033, 8.571, 140.0})).cwiseAbs().maxCoeff(), 1e-12);
  // The target keeps its ellipsoidal height and speed along its great circle.
  const TargetSpec& t = sc.targets[0];
  for (double time : {0.0, 50.0, 100.0}) {
    const pipeline::Geodetic g = frame.geodetic(t.positionAt(time));
    EXPECT_NEAR(g.height_m, 10000.0, 1e-4) << time;
  }
  EXPECT_NEAR((t.positionAt(100.0) - t.positionAt(0.0)).norm(), 25000.0, 1.0);
  EXPECT_NEAR(t.velocity.norm(), 250.0, 1e-9);
  // Round trip: the file keeps the geodetic form, and gives the same frame back.
  const std::string text = toYaml(sc);
  EXPECT_NE(text.find("position_wgs84"), std::string::npos);
  const Scenario back = parseScenario(text, "again.yaml");
  EXPECT_LT((back.sites()[1].position - sites[1].position).norm(), 1e-6);
  EXPECT_LT((back.targets[0].positionAt(60.0) - t.positionAt(60.0)).norm(), 1e-6);
  // An origin of its own moves the frame.
  const Scenario moved = parseScenario(
      wgs84With("radars:", "origin_wgs84: {lat_deg: 49, lon_deg: 10, height_m: 0}\nradars:"),
      "o.yaml");
  EXPECT_GT(moved.sites()[0].position.norm(), 100e3);
  EXPECT_NE(toYaml(moved).find("origin_wgs84"), std::string::npos);
}

TEST(ScenarioIo, Wgs84MistakesNameTheFieldAndLine) {
  expectMessage(errorOf(wgs84With("lat_deg: 50.033", "lat_deg: 95")),
                {"case.yaml:9", "radars[1].position_wgs84.lat_deg", "[-90, 90]", "95"});
  expectMessage(errorOf(wgs84With("lon_deg: 8.571, height_m: 140}",
                                  "lon_deg: 8.571, height_m: 140}\n    position_m: [0, 0, 0]")),
                {"radars[1]", "one of position_m and position_wgs84"});
  expectMessage(
      errorOf(wgs84With("position_wgs84: {lat_deg: 50.033, lon_deg: 8.571, height_m: 140}",
                        "position_m: [0, 0, 0]")),
      {"radars[1]", "every radar is given by position_wgs84"});
  expectMessage(errorOf(wgs84With("height_m: 520}", "height_m: 520, alt: 3}")),
                {"radars[0].position_wgs84.alt", "unknown key"});
  expectMessage(errorOf(wgs84With("course_deg: 90}", "course_deg: 90, velocity_mps: [1, 0, 0]}")),
                {"targets[0].velocity_mps", "not with position_wgs84"});
  expectMessage(errorOf(wgs84With("height_m: 10000}", "height_m: 1e7}")),
                {"targets[0].position_wgs84.height_m"});
  // A flat network has no frame on the ellipsoid for a target to fly in.
  expectMessage(errorOf(replaced("position_m: [10000, 30000, 500]",
                                 "position_wgs84: {lat_deg: 1, lon_deg: 2, height_m: 3}")),
                {"targets[1].position_wgs84", "needs radars given by position_wgs84"});
}

}  // namespace
}  // namespace radreg::sim
