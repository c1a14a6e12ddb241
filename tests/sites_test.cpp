// Sites files read by the pipeline alone (pipeline/sites.hpp): every shipped scenario is a
// sites file giving the network the simulator's scenario gives; WGS-84 sites come with their
// earth-centred frame; bad input names the file, the line and the field.
#include "radreg/pipeline/sites.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "radreg/engine/error.hpp"
#include "radreg/sim/scenario_io.hpp"

namespace radreg::pipeline {
namespace {

std::string refusal(const std::string& text) {
  try {
    (void)parseSites(text, "s.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(Sites, EveryScenarioIsASitesFileOfTheSameNetwork) {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(RADREG_TEST_SCENARIO_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string path = entry.path().string();
    const sim::Scenario sc = sim::loadScenario(path);
    const Sites s = loadSites(path);
    ++files;
    ASSERT_EQ(s.radars.size(), sc.radars.size()) << path;
    const std::vector<RadarSite> a = s.sites(), b = sc.sites();
    const std::vector<RadarPrior> pa = s.priors(), pb = sc.priors();
    ASSERT_EQ(a.size(), b.size()) << path;  // the radars, and an atmosphere block alike
    for (std::size_t r = 0; r < a.size(); ++r) {
      EXPECT_EQ(a[r].id, b[r].id) << path;
      EXPECT_EQ(a[r].position, b[r].position) << path << " " << a[r].id;
      EXPECT_EQ(a[r].sigma, b[r].sigma) << path;
      EXPECT_EQ(a[r].axes, b[r].axes) << path;
      EXPECT_EQ(a[r].measures, b[r].measures) << path;
      EXPECT_EQ(a[r].max_range_m, b[r].max_range_m) << path;
      EXPECT_EQ(pa[r].reference, pb[r].reference) << path;
      EXPECT_EQ(pa[r].estimate, pb[r].estimate) << path;
      EXPECT_EQ(pa[r].sigma.has_value(), pb[r].sigma.has_value()) << path;
      if (r < s.radars.size()) {
        EXPECT_EQ(s.radars[r].sac_sic.has_value(), sc.radars[r].sac_sic.has_value()) << path;
      }
    }
    EXPECT_EQ(s.frame().has_value(), sc.frame().has_value()) << path;
  }
  EXPECT_GT(files, 30);
}

TEST(Sites, Wgs84SitesGiveTheNetworkItsEarthCentre) {
  const Sites s = parseSites(R"(radars:
  - id: A
    position_wgs84: {lat_deg: 52.0, lon_deg: 4.0, height_m: 30}
    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}
    sac_sic: [1, 2]
  - id: B
    position_wgs84: {lat_deg: 52.5, lon_deg: 4.8, height_m: 10}
    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}
    sac_sic: [1, 3]
)",
                             "s.yaml");
  const Network n = s.network();
  ASSERT_TRUE(n.earth_centre_m.has_value());
  // The first site is the frame's origin; the earth's centre is about 6371 km below it.
  EXPECT_NEAR(n.sites[0].position.norm(), 0.0, 1e-6);
  EXPECT_NEAR((*n.earth_centre_m)[2], -6.37e6, 0.02e6);
  EXPECT_GT(n.sites[1].position.norm(), 50e3);
  EXPECT_FALSE(n.sites[0].datum.flat());
  ASSERT_EQ(s.asterixSources().size(), 2u);
  EXPECT_EQ(s.asterixSources()[1].sic, 3);
  // Flat sites: no frame, no earth centre; and a radar without sac_sic is named.
  const Sites flat = parseSites(R"({"radars": [
    {"id": "A", "position_m": [0, 0, 0], "sigma": {"range_m": 50, "azimuth_deg": 0.1,
     "elevation_deg": 0.1}},
    {"id": "B", "position_m": [5000, 0, 0], "sigma": {"range_m": 50, "azimuth_deg": 0.1,
     "elevation_deg": 0.1}, "bias": {"range_m": 10}}]})",
                                "s.json");
  EXPECT_FALSE(flat.network().earth_centre_m.has_value());
  try {
    (void)flat.asterixSources();
    ADD_FAILURE() << "a radar without sac_sic";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "radars[0].sac_sic");
  }
}

// measures: [range, azimuth] is a 2-D radar; without `atmosphere` the network ends with the
// atmosphere block, with its own prior entry; with it, none.
TEST(Sites, TwoDRadarsAndTheAtmosphere) {
  const std::string radars =
      "radars:\n"
      "  - {id: A, position_m: [0, 0, 0], measures: [range, azimuth],\n"
      "     sigma: {range_m: 40, azimuth_deg: 0.06}}\n"
      "  - {id: B, position_m: [90000, 0, 0], measures: [range, azimuth],\n"
      "     sigma: {range_m: 40, azimuth_deg: 0.06, height_m: 30}}\n";
  const Sites unknown = parseSites(radars, "s.yaml");
  ASSERT_EQ(unknown.sites().size(), 3u);
  EXPECT_TRUE(unknown.sites()[0].flight_level);
  EXPECT_EQ(unknown.sites()[0].measures, Measures::kRangeAzimuthHeight);
  EXPECT_NEAR(unknown.sites()[0].sigma[kHeight], defaultFlightLevelSigmaM(), 1e-12);
  EXPECT_DOUBLE_EQ(unknown.sites()[1].sigma[kHeight], 30.0);
  EXPECT_EQ(unknown.sites()[2].measures, Measures::kAtmosphere);
  EXPECT_EQ(atmosphereIndex(unknown.sites()), 2);
  ASSERT_EQ(unknown.priors().size(), 3u);
  EXPECT_EQ(unknown.priors()[2].estimate, defaultEstimate(Measures::kAtmosphere));
  const Sites known =
      parseSites("atmosphere: {qnh_hpa: 1030, temperature_offset_k: 15}\n" + radars, "s.yaml");
  ASSERT_EQ(known.sites().size(), 2u);
  EXPECT_DOUBLE_EQ(known.sites()[1].atmosphere.qnh_hpa, 1030.0);
  // `known: false` is a scenario's truth only: the registration estimates it.
  EXPECT_EQ(
      parseSites("atmosphere: {qnh_hpa: 1030, temperature_offset_k: 15, known: false}\n" + radars,
                 "s.yaml")
          .sites()
          .size(),
      3u);
  EXPECT_NE(refusal("atmosphere: {qnh_hpa: 1300, temperature_offset_k: 15}\n" + radars)
                .find("atmosphere.qnh_hpa: must be in [850, 1100] hPa, got 1300"),
            std::string::npos);
  EXPECT_NE(refusal("atmosphere: {qnh_hpa: 1013}\n" + radars).find("temperature_offset_k"),
            std::string::npos);
  EXPECT_NE(refusal("radars:\n  - {id: A, position_m: [0, 0, 0], measures: [range, azimuth],\n"
                    "     estimate: [range_m, height_m], sigma: {range_m: 40, azimuth_deg: 1}}\n")
                .find("a 2-D radar has no height bias of its own"),
            std::string::npos);
  EXPECT_NE(refusal("radars:\n  - {id: A, position_m: [0, 0, 0], measures: [range],\n"
                    "     sigma: {range_m: 40, azimuth_deg: 0.06}}\n")
                .find("or [range, azimuth] (a 2-D radar"),
            std::string::npos);
}

TEST(Sites, BadInputNamesTheFileTheLineAndTheField) {
  const std::string good_b =
      "  - id: B\n    position_m: [5000, 0, 0]\n"
      "    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}\n";
  auto with = [&](const std::string& a) { return "radars:\n" + a + good_b; };
  const std::string what =
      refusal(with("  - id: A\n    position_m: [0, 0, 0]\n"
                   "    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 200}\n"));
  EXPECT_NE(what.find("s.yaml:4: radars[0].sigma.elevation_deg"), std::string::npos) << what;
  EXPECT_NE(what.find("200"), std::string::npos) << what;
  const std::string dup = refusal(
      "radars:\n  - id: B\n    position_m: [0, 0, 0]\n"
      "    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}\n" +
      good_b);
  EXPECT_NE(dup.find("radars[1].id"), std::string::npos) << dup;
  EXPECT_NE(dup.find("duplicate"), std::string::npos) << dup;
  const std::string unknown =
      refusal(with("  - id: A\n    position_m: [0, 0, 0]\n    colour: red\n"
                   "    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}\n"));
  EXPECT_NE(unknown.find("s.yaml:4: radars[0].colour: unknown key"), std::string::npos) << unknown;
  EXPECT_NE(refusal("radars: []\n").find("radars: must be a non-empty list"), std::string::npos);
  EXPECT_NE(refusal("- 1\n").find("must be a mapping with a radars list"), std::string::npos);
  const std::string all_reference = refusal(
      "radars:\n  - id: A\n    position_m: [0, 0, 0]\n    reference: true\n"
      "    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}\n"
      "  - id: B\n    position_m: [5000, 0, 0]\n    reference: true\n"
      "    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}\n");
  EXPECT_NE(all_reference.find("nothing is left to estimate"), std::string::npos) << all_reference;
}

}  // namespace
}  // namespace radreg::pipeline
