#include "radreg/pipeline/asterix_recording.hpp"

#include <gtest/gtest.h>

#include <cmath>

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

}  // namespace
}  // namespace radreg::pipeline
