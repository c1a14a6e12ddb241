#include "radreg/pipeline/asterix_recording.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"

namespace radreg::pipeline {
namespace {

const Vec3 kSigma(50.0, 1e-3, 1e-3);

TEST(AsterixRecording, ElevationForHeightInvertsTheHeightOfAReport) {
  const GeodeticFrame frame({48.0, 11.0, 500.0});
  const RadarSite far = frame.site("B", {49.5, 8.0, 120.0}, kSigma);
  const RadarSite flat{"F", Vec3(1000.0, -2000.0, 80.0), kSigma};
  for (const Vec3& z : {Vec3(250e3, 0.7, 0.02), Vec3(40e3, -2.5, 0.2), Vec3(120e3, 3.0, -0.005)}) {
    const double h = heightOfReport(far, &frame, z);
    EXPECT_NEAR(elevationForHeight(far, &frame, z[kRange], z[kAzimuth], h), z[kElevation], 1e-9);
    const double hf = heightOfReport(flat, nullptr, z);
    EXPECT_NEAR(hf, 80.0 + z[kRange] * std::sin(z[kElevation]), 1e-6);
    EXPECT_NEAR(elevationForHeight(flat, nullptr, z[kRange], z[kAzimuth], hf), z[kElevation], 1e-9);
  }
  // On the curved earth a level ray ends higher than the site: 250 km out, about 4.9 km.
  EXPECT_NEAR(heightOfReport(far, &frame, Vec3(250e3, 0.0, 0.0)) - 120.0, 4.9e3, 0.1e3);
  // No elevation reaches 30 km at 10 km range.
  EXPECT_TRUE(std::isnan(elevationForHeight(flat, nullptr, 10e3, 0.0, 30e3)));
}

TEST(AsterixRecording, EveryRecordIsUsedOrCountedWithItsReason) {
  const GeodeticFrame frame({48.0, 11.0, 500.0});
  const std::vector<RadarSite> sites = {frame.site("A", {48.0, 11.0, 500.0}, kSigma),
                                        frame.site("B", {48.5, 10.0, 300.0}, kSigma)};
  const std::vector<AsterixSource> sources = {{25, 1}, {25, 2}};
  asterix::Decoded d;
  asterix::Cat048Plot p;
  p.sac = 25;
  p.sic = 2;
  p.time_of_day_s = 86399.0;
  p.range_m = 80e3;
  p.azimuth_rad = 1.0;
  p.height_m = 9000.0;
  p.aircraft_address = 0xABCDEF;
  d.plots.push_back(p);
  asterix::Cat048Plot next = p;  // one second later: past midnight
  next.time_of_day_s = 0.0;
  d.plots.push_back(next);
  asterix::Cat048Plot other = p;
  other.sic = 9;  // a radar that is not in the sites
  d.plots.push_back(other);
  asterix::Cat048Plot fl = p;  // a 2-D radar's plot: flight level, no 3-D height
  fl.height_m.reset();
  fl.flight_level = 350.0;
  d.plots.push_back(fl);
  asterix::Cat048Plot high = p;
  high.height_m = 1e6;
  d.plots.push_back(high);
  asterix::Cat021Report a;
  a.time_of_day_s = 86399.5;
  a.lat_deg = 48.3;
  a.lon_deg = 10.5;
  a.geometric_height_m = 9100.0;
  a.target_address = 0xABCDEF;
  a.nacp = 9;
  d.adsb.push_back(a);
  asterix::Cat021Report vague = a;
  vague.nacp = 0;
  d.adsb.push_back(vague);
  asterix::Cat021Report anonymous = a;
  anonymous.target_address.reset();
  d.adsb.push_back(anonymous);
  const Recording r = recordingFromAsterix(d, sites, sources, &frame);
  const RecordingCounts& c = r.counts;
  EXPECT_EQ(c.plots, 5);
  EXPECT_EQ(c.plots_used, 2);
  EXPECT_EQ(c.plots_unknown_source, 1);
  EXPECT_EQ(c.plots_no_height, 1);
  EXPECT_EQ(c.plots_height_unreachable, 1);
  EXPECT_EQ(c.plots, c.plots_used + c.plotsRejected());
  EXPECT_EQ(c.adsb, 3);
  EXPECT_EQ(c.references_used, 1);
  EXPECT_EQ(c.adsb_no_accuracy, 1);
  EXPECT_EQ(c.adsb_no_address, 1);
  ASSERT_EQ(r.scans.size(), 2u);
  EXPECT_DOUBLE_EQ(r.scans[0].time_s, 86399.0);
  EXPECT_DOUBLE_EQ(r.scans[1].time_s, 86400.0);  // the next day, not 0
  EXPECT_EQ(r.scans[0].radar, 1);
  EXPECT_EQ(r.scans[0].labels[0], 0xABCDEFu);
  EXPECT_TRUE(r.labelled);
  ASSERT_EQ(r.references.size(), 1u);
  EXPECT_DOUBLE_EQ(r.references[0].time_s, 86399.5);
  EXPECT_NEAR(r.references[0].reference.sigma_m, 30.0 / 2.4477, 1e-9);
  EXPECT_LT((r.references[0].reference.position - frame.position({48.3, 10.5, 9100.0})).norm(),
            1e-6);
  // The plot's elevation gives back its height.
  EXPECT_NEAR(heightOfReport(sites[1], &frame, r.scans[0].reports[0].polar), 9000.0, 1e-3);
  // Sites in a flat frame: the ADS-B positions have no frame to go to.
  const std::vector<RadarSite> flat = {{"A", Vec3::Zero(), kSigma},
                                       {"B", Vec3(30e3, 0, 0), kSigma}};
  EXPECT_EQ(recordingFromAsterix(d, flat, sources, nullptr).counts.adsb_flat_sites, 1);
  EXPECT_THROW(recordingFromAsterix(d, sites, {{25, 1}, {25, 1}}, &frame), InputError);
}

TEST(AsterixFeed, BlockByBlockIsTheRecordingReadAtOnce) {
  // Plots across midnight in two CAT048 blocks and an ADS-B block, read from a stream one
  // block at a time: the same scans, references and counts as the whole recording decoded.
  const GeodeticFrame frame({48.0, 11.0, 500.0});
  const std::vector<RadarSite> sites = {frame.site("A", {48.0, 11.0, 500.0}, kSigma),
                                        frame.site("B", {48.5, 10.0, 300.0}, kSigma)};
  const std::vector<AsterixSource> sources = {{25, 1}, {25, 2}};
  std::vector<asterix::Cat048Plot> first, second;
  for (int k = 0; k < 6; ++k) {
    asterix::Cat048Plot p;
    p.sac = 25;
    p.sic = static_cast<std::uint8_t>(1 + k % 2);
    p.time_of_day_s = std::fmod(86390.0 + 4.0 * k, 86400.0);
    p.range_m = 60e3 + 1e3 * k;
    p.azimuth_rad = 0.3 * k;
    p.height_m = 9000.0;
    p.aircraft_address = 0x100 + k;
    (k < 3 ? first : second).push_back(p);
  }
  asterix::Cat021Report a;
  a.time_of_day_s = 86399.0;
  a.lat_deg = 48.3;
  a.lon_deg = 10.5;
  a.geometric_height_m = 9100.0;
  a.target_address = 0x101;
  a.nacp = 9;
  std::vector<std::uint8_t> bytes = asterix::encodeCat048(first);
  const auto b2 = asterix::encodeCat021(std::vector<asterix::Cat021Report>{a});
  const auto b3 = asterix::encodeCat048(second);
  bytes.insert(bytes.end(), b2.begin(), b2.end());
  bytes.insert(bytes.end(), b3.begin(), b3.end());
  const Recording whole =
      recordingFromAsterix(asterix::decode(bytes, "rec"), sites, sources, &frame);
  for (asterix::Framing framing : {asterix::Framing::kRaw, asterix::Framing::kFinal}) {
    const std::vector<std::uint8_t> stream =
        framing == asterix::Framing::kFinal ? asterix::wrapFinal(bytes) : bytes;
    std::istringstream in(std::string(stream.begin(), stream.end()));
    AsterixFeed feed(in, "feed", sites, sources, &frame, framing);
    Recording unit, all;
    int units = 0;
    while (feed.next(unit)) {
      ++units;
      all.scans.insert(all.scans.end(), unit.scans.begin(), unit.scans.end());
      all.references.insert(all.references.end(), unit.references.begin(), unit.references.end());
      all.counts = unit.counts;
    }
    EXPECT_EQ(units, 3);
    ASSERT_EQ(all.scans.size(), whole.scans.size());
    for (std::size_t i = 0; i < all.scans.size(); ++i) {
      EXPECT_EQ(all.scans[i].time_s, whole.scans[i].time_s) << i;  // 86402, not 2, past midnight
      EXPECT_EQ(all.scans[i].radar, whole.scans[i].radar);
      EXPECT_EQ(all.scans[i].labels, whole.scans[i].labels);
      EXPECT_EQ(all.scans[i].reports[0].polar, whole.scans[i].reports[0].polar);
    }
    ASSERT_EQ(all.references.size(), 1u);
    EXPECT_EQ(all.references[0].time_s, whole.references[0].time_s);
    EXPECT_EQ(all.counts.plots_used, whole.counts.plots_used);
    EXPECT_EQ(all.counts.references_used, 1);
    EXPECT_EQ(all.counts.envelopes, framing == asterix::Framing::kFinal ? 3 : 0);
  }
  // A stream cut inside its last block names the byte where that block began.
  std::istringstream cut(std::string(bytes.begin(), bytes.end() - 2));
  AsterixFeed feed(cut, "feed", sites, sources, &frame, asterix::Framing::kRaw);
  Recording unit;
  EXPECT_TRUE(feed.next(unit));
  EXPECT_TRUE(feed.next(unit));
  try {
    feed.next(unit);
    ADD_FAILURE() << "a cut block was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(
        std::string(e.what()).find("began at byte " + std::to_string(bytes.size() - b3.size()) +
                                   " (" + std::to_string(b3.size() - 2) + " of its " +
                                   std::to_string(b3.size()) + " octets)"),
        std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace radreg::pipeline
