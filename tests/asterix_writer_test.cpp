#include "radreg/sim/asterix_writer.hpp"

#include <gtest/gtest.h>

#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/pipeline/asterix.hpp"
#include "radreg/pipeline/asterix_recording.hpp"
#include "radreg/sim/monte_carlo.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "radreg/sim/simulator.hpp"
#include "test_util.hpp"

namespace radreg::sim {
namespace {

// A simulated run written as a recording and read back: every report comes back as the plot
// of its radar and time, at the format's resolution, with its target's address; every
// cooperative position as a reference whose sigma covers the simulated one.
TEST(AsterixWriter, ARunReadsBackAtTheFormatsResolution) {
  const Scenario sc = loadScenario(test::scenarioPath("network-wgs84.yaml"));
  const AdditivePolarBias model;
  std::vector<pipeline::RadarScan> scans;
  for (const auto& s : simulateRadarScans(sc, model, 5)) scans.push_back(s);
  const auto refs = simulatedReferences(sc, model, 5);
  ASSERT_FALSE(refs.empty());
  const AsterixRun rec = asterixRecording(sc, scans, refs);
  const auto decoded = pipeline::asterix::decode(rec.bytes, "sim");
  std::vector<pipeline::AsterixSource> sources;
  for (const auto& r : sc.radars) sources.push_back(*r.sac_sic);
  const auto frame = sc.frame();
  const pipeline::Recording back =
      pipeline::recordingFromAsterix(decoded, sc.sites(), sources, &*frame);
  EXPECT_EQ(back.counts.plots_used, rec.plots);
  EXPECT_EQ(back.counts.plotsRejected(), 0);
  EXPECT_EQ(back.counts.references_used, rec.adsb);
  std::size_t n = 0, i = 0;
  for (const auto& s : scans) n += s.reports.size();
  ASSERT_EQ(static_cast<std::size_t>(rec.plots), n);
  // Scans of one radar and time keep their reports' order.
  for (const auto& s : back.scans) {
    while (i < scans.size() && (scans[i].time_s != s.time_s || scans[i].radar != s.radar)) ++i;
    ASSERT_LT(i, scans.size());
    ASSERT_EQ(s.reports.size(), scans[i].reports.size());
    for (std::size_t k = 0; k < s.reports.size(); ++k) {
      const Vec3 d = s.reports[k].polar - scans[i].reports[k].polar;
      EXPECT_LE(std::abs(d[kRange]), 0.5 * 1852.0 / 256 + 1e-6);
      EXPECT_LE(std::abs(wrapAngle(d[kAzimuth])), 0.5 * 2 * kPi / 65536 + 1e-12);
      // Half a height step (12.5 ft), and the height that half a range step moves at that
      // elevation on the curved earth (dh/dr = sin(el) + r / R), seen at the plot's range.
      const double r = s.reports[k].polar[kRange], el = s.reports[k].polar[kElevation];
      const double dh = 12.5 * 0.3048 + (std::abs(std::sin(el)) + r / 6.371e6) * 1852.0 / 512;
      EXPECT_LE(std::abs(d[kElevation]), dh / (r * std::cos(el)) * 1.01);
      const std::uint64_t truth = scans[i].labels[k];
      EXPECT_EQ(s.labels[k], truth == association::kNoLabel ? truth : kFirstAddress + truth);
    }
  }
  for (const auto& r : back.references) EXPECT_GE(r.reference.sigma_m, 10.0);
}

TEST(AsterixWriter, NeedsEveryRadarsSource) {
  Scenario sc = loadScenario(test::scenarioPath("network-wgs84.yaml"));
  sc.radars[2].sac_sic.reset();
  try {
    (void)asterixRecording(sc, {}, {});
    ADD_FAILURE() << "a radar without sac_sic was written";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "radars[2].sac_sic");
  }
}

}  // namespace
}  // namespace radreg::sim
