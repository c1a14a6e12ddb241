#include "radreg/pipeline/asterix.hpp"
#include "radreg/pipeline/asterix_recording.hpp"
#include "radreg/pipeline/cat063.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "radreg/engine/error.hpp"

namespace radreg::pipeline::asterix {
namespace {

using Bytes = std::vector<std::uint8_t>;
constexpr double kPi = 3.14159265358979323846;

// Worked out by hand from the CAT048 specification (ed. 1.21, UAP and item layouts):
// SAC 25 SIC 201; time of day 33502.75 s = 4288352 / 128 -> 41 6F 60; I048/020 TYP 5 (Mode S
// roll-call), not simulated -> A0; RHO 50 NM = 12800 / 256 -> 32 00, THETA 90 deg = 16384 x
// 360 / 2^16 -> 40 00; aircraft address 3C 65 86; track number 0x123; 3-D height 30000 ft =
// 1200 x 25 ft -> 04 B0.
// FSPEC: FRN 1-4 (F0) + FX -> F1; FRN 8 (80), FRN 11 (10) + FX -> 91; FRN 19 (08) -> 08.
const Bytes kPlotRecord = {0xF1, 0x91, 0x08, 0x19, 0xC9, 0x41, 0x6F, 0x60, 0xA0, 0x32,
                           0x00, 0x40, 0x00, 0x3C, 0x65, 0x86, 0x01, 0x23, 0x04, 0xB0};

Bytes block(int cat, const Bytes& records) {
  const std::size_t len = records.size() + 3;
  Bytes b(len);
  b[0] = static_cast<std::uint8_t>(cat);
  b[1] = static_cast<std::uint8_t>(len >> 8);
  b[2] = static_cast<std::uint8_t>(len & 0xFF);
  std::copy(records.begin(), records.end(), b.begin() + 3);
  return b;
}

void expectThePlot(const Cat048Plot& p) {
  EXPECT_EQ(p.sac, 25);
  EXPECT_EQ(p.sic, 201);
  EXPECT_DOUBLE_EQ(p.time_of_day_s, 33502.75);
  EXPECT_EQ(p.type, 5);
  EXPECT_FALSE(p.simulated);
  ASSERT_TRUE(p.range_m && p.azimuth_rad && p.height_m && p.track_number && p.aircraft_address);
  EXPECT_DOUBLE_EQ(*p.range_m, 50.0 * 1852.0);
  EXPECT_DOUBLE_EQ(*p.azimuth_rad, kPi / 2);
  EXPECT_DOUBLE_EQ(*p.height_m, 30000.0 * 0.3048);
  EXPECT_EQ(*p.track_number, 0x123);
  EXPECT_EQ(*p.aircraft_address, 0x3C6586u);
  EXPECT_FALSE(p.flight_level);
}

TEST(Asterix, DecodesACat048RecordWorkedOutByHand) {
  const Decoded d = decode(block(48, kPlotRecord), "hand");
  ASSERT_EQ(d.plots.size(), 1u);
  EXPECT_EQ(d.blocks, 1);
  EXPECT_EQ(d.records, 1);
  expectThePlot(d.plots[0]);
}

TEST(Asterix, EncodesTheSameBytes) {
  Cat048Plot p;
  p.sac = 25;
  p.sic = 201;
  p.time_of_day_s = 33502.75;
  p.type = 5;
  p.range_m = 50.0 * 1852.0;
  p.azimuth_rad = kPi / 2;
  p.height_m = 30000.0 * 0.3048;
  p.track_number = 0x123;
  p.aircraft_address = 0x3C6586;
  EXPECT_EQ(encodeCat048(std::vector<Cat048Plot>{p}), block(48, kPlotRecord));
}

// The plot's block in a final envelope, worked out by hand: length 8 + 23 + 4 = 35 -> 00 23;
// board, line, day 00 00 00; time of day 33502.75 s = 3350275 hundredths -> 33 1F 03; then the
// block and the footer A5 A5 A5 A5.
TEST(Asterix, FinalFramingWorkedOutByHand) {
  const Bytes raw = block(48, kPlotRecord);
  Bytes final = {0x00, 0x23, 0x00, 0x00, 0x00, 0x33, 0x1F, 0x03};
  final.insert(final.end(), raw.begin(), raw.end());
  final.insert(final.end(), {0xA5, 0xA5, 0xA5, 0xA5});
  EXPECT_EQ(wrapFinal(raw), final);
  EXPECT_EQ(detectFraming(final), Framing::kFinal);
  EXPECT_EQ(detectFraming(raw), Framing::kRaw);
  std::int64_t envelopes = 0;
  EXPECT_EQ(unwrapFinal(final, "f", &envelopes), raw);
  EXPECT_EQ(envelopes, 1);
  // Two envelopes read back to the two blocks.
  Bytes two = final;
  two.insert(two.end(), final.begin(), final.end());
  const Decoded d = decode(unwrapFinal(two, "f", &envelopes), "f");
  EXPECT_EQ(envelopes, 2);
  ASSERT_EQ(d.plots.size(), 2u);
  expectThePlot(d.plots[1]);
}

TEST(Asterix, AMalformedEnvelopeIsAnErrorNamingWhere) {
  const Bytes raw = block(48, kPlotRecord);
  const Bytes good = wrapFinal(raw);
  auto error = [](const Bytes& b) {
    try {
      (void)unwrapFinal(b, "rec.ast");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  Bytes bad_footer = good;
  bad_footer.back() = 0x00;
  EXPECT_NE(error(bad_footer).find("rec.ast: byte 0: final envelope 0: does not end in the footer"),
            std::string::npos);
  Bytes two = good;
  two.insert(two.end(), good.begin(), good.end() - 1);  // the second one truncated
  EXPECT_NE(error(two).find("byte 35: final envelope 1: length 35 runs past the end"),
            std::string::npos)
      << error(two);
  Bytes short_len = good;
  short_len[1] = 0x05;
  EXPECT_NE(error(short_len).find("length 5 is under the 12 octets"), std::string::npos);
  EXPECT_NE(error(Bytes{0x00, 0x0C}).find("needs a 12-octet header and footer"), std::string::npos);
}

TEST(Asterix, SkipsEveryKindOfItemItDoesNotUse) {
  // The plot above with, by hand: I048/130 compound (primary A0: SRL and SAM, then 10 C8);
  // I048/250 repetitive (REP 1, 8 octets); I048/030 extended (03 40: FX set, then clear);
  // I048/120 compound (primary 40: RDS, repetitive REP 2 x 6 octets); SP (length 3 counts
  // itself: 03 AA BB). FSPEC: F0 + FRN 7 (02) + FX -> F3; FRN 8, 10, 11 (80 20 10) + FX ->
  // B1; FRN 16, 19, 20 (40 08 04) + FX -> 4D; FRN 27 (04) -> 04.
  const Bytes r = {0xF3, 0xB1, 0x4D, 0x04,                                      // FSPEC
                   0x19, 0xC9, 0x41, 0x6F, 0x60, 0xA0, 0x32, 0x00, 0x40, 0x00,  // 010 140 020 040
                   0xA0, 0x10, 0xC8,                                            // 130
                   0x3C, 0x65, 0x86,                                            // 220
                   0x01, 1,    2,    3,    4,    5,    6,    7,    8,           // 250
                   0x01, 0x23,                                                  // 161
                   0x03, 0x40,                                                  // 030
                   0x04, 0xB0,                                                  // 110
                   0x40, 0x02, 1,    2,    3,    4,    5,    6,    7,    8,
                   9,    10,   11,   12,  // 120
                   0x03, 0xAA, 0xBB};     // SP
  Bytes two = r;
  two.insert(two.end(), kPlotRecord.begin(), kPlotRecord.end());  // a second record after it
  const Decoded d = decode(block(48, two), "hand");
  ASSERT_EQ(d.plots.size(), 2u);
  expectThePlot(d.plots[0]);
  expectThePlot(d.plots[1]);
}

// CAT021 ed. 2.4 by hand: SAC 25 SIC 202; I021/040 00; I021/071 33502.75 s -> 41 6F 60;
// I021/131 latitude 48.354 deg = 288442845 x 180 / 2^30 -> 11 31 49 DD, longitude -11.786 deg
// = -70306229 -> FB CF 36 4B; I021/080 3C 65 86; I021/140 10000 m = 5249 x 6.25 ft -> 14 81;
// I021/090 first octet 01 (FX), second NACp 9 -> 12.
// FSPEC: FRN 1, 2, 5, 7 (80 40 08 02) + FX -> CB; FRN 11 (10) + FX -> 11; FRN 16, 17 (40 20)
// -> 60.
const Bytes kAdsbRecord = {0xCB, 0x11, 0x60, 0x19, 0xCA, 0x00, 0x41, 0x6F, 0x60, 0x11, 0x31, 0x49,
                           0xDD, 0xFB, 0xCF, 0x36, 0x4B, 0x3C, 0x65, 0x86, 0x14, 0x81, 0x01, 0x12};

TEST(Asterix, DecodesAndEncodesACat021RecordWorkedOutByHand) {
  const Decoded d = decode(block(21, kAdsbRecord), "hand");
  ASSERT_EQ(d.adsb.size(), 1u);
  const Cat021Report& a = d.adsb[0];
  EXPECT_EQ(a.sac, 25);
  EXPECT_EQ(a.sic, 202);
  ASSERT_TRUE(a.time_of_day_s && a.lat_deg && a.lon_deg && a.geometric_height_m &&
              a.target_address && a.nacp);
  EXPECT_DOUBLE_EQ(*a.time_of_day_s, 33502.75);
  EXPECT_NEAR(*a.lat_deg, 48.354, 180.0 / (1 << 30));
  EXPECT_NEAR(*a.lon_deg, -11.786, 180.0 / (1 << 30));
  EXPECT_NEAR(*a.geometric_height_m, 10000.0, 6.25 * 0.3048 / 2);
  EXPECT_EQ(*a.target_address, 0x3C6586u);
  EXPECT_EQ(*a.nacp, 9);
  Cat021Report w;
  w.sac = 25;
  w.sic = 202;
  w.time_of_day_s = 33502.75;
  w.lat_deg = 48.354;
  w.lon_deg = -11.786;
  w.geometric_height_m = 10000.0;
  w.target_address = 0x3C6586;
  w.nacp = 9;
  EXPECT_EQ(encodeCat021(std::vector<Cat021Report>{w}), block(21, kAdsbRecord));
  // The low-resolution position (I021/130, 180 / 2^23 deg) when the high one is absent:
  // FRN 1, 5, 6 (80 08 04) -> FSPEC 8C; latitude 22 62 94, longitude FB CF 36.
  const Bytes low = {0x8C, 0x19, 0xCA, 0x41, 0x6F, 0x60, 0x22, 0x62, 0x94, 0xFB, 0xCF, 0x36};
  const Decoded l = decode(block(21, low), "hand");
  ASSERT_TRUE(l.adsb[0].lat_deg);
  EXPECT_NEAR(*l.adsb[0].lat_deg, 0x226294 * 180.0 / (1 << 23), 1e-12);
  EXPECT_NEAR(*l.adsb[0].lon_deg, (0xFBCF36 - (1 << 24)) * 180.0 / (1 << 23), 1e-12);
}

// An aircraft of MOPS version 0 gives its accuracy as NUCp, worked out by hand: FSPEC FRN 1, 2
// (C0) + FX, FRN 11 (10) + FX, FRN 17 and 18 (30) -> C1 11 30; I021/010 19 CA; I021/040 00;
// I021/080 3C 65 86; I021/090 NUCp 7, no extension -> 0E; I021/210 VN 0, LTT 2 -> 02. With
// VN 2 (DO-260B, 22) the same bits are NIC, an integrity bound: not read as NUCp.
TEST(Asterix, NucpOfMopsVersionZeroStandsForItsBound) {
  const Bytes v0 = {0xC1, 0x11, 0x30, 0x19, 0xCA, 0x00, 0x3C, 0x65, 0x86, 0x0E, 0x02};
  const Decoded d = decode(block(21, v0), "v0");
  ASSERT_EQ(d.adsb.size(), 1u);
  ASSERT_TRUE(d.adsb[0].nucp);
  EXPECT_EQ(*d.adsb[0].nucp, 7);
  EXPECT_FALSE(d.adsb[0].nacp);
  Bytes v2 = v0;
  v2.back() = 0x22;
  const Decoded e = decode(block(21, v2), "v2");
  EXPECT_FALSE(e.adsb[0].nucp);
  // Written and read back; the bounds of DO-260's table.
  Cat021Report w;
  w.sac = 25;
  w.sic = 202;
  w.target_address = 0x3C6586;
  w.nucp = 7;
  EXPECT_EQ(encodeCat021(std::vector<Cat021Report>{w}), block(21, v0));
  EXPECT_DOUBLE_EQ(nucpBound95(7), 0.05 * 1852.0);
  EXPECT_DOUBLE_EQ(nucpBound95(9), 3.0);
  EXPECT_DOUBLE_EQ(nucpBound95(1), 10 * 1852.0);
  EXPECT_DOUBLE_EQ(nucpBound95(0), 0.0);
  EXPECT_DOUBLE_EQ(nucpBound95(10), 0.0);
}

TEST(Asterix, OtherCategoriesAreSkippedWholeAndCounted) {
  Bytes file = block(65, {0x80, 0x19, 0xC9});  // a CAT065 SDPS service message
  const Bytes plot = block(48, kPlotRecord);
  file.insert(file.end(), plot.begin(), plot.end());
  for (const Bytes& other : {block(62, {0x80, 0x19, 0xC9, 0x00}), block(65, {0x80, 0x19, 0xC9})})
    file.insert(file.end(), other.begin(), other.end());
  const Decoded d = decode(file, "f");
  EXPECT_EQ(d.blocks, 4);
  EXPECT_EQ(d.other_blocks, 3);
  ASSERT_EQ(d.plots.size(), 1u);
  // By category: its blocks and their octets, headers included.
  ASSERT_EQ(d.skipped.size(), 2u);
  EXPECT_EQ(d.skipped.at(65).blocks, 2);
  EXPECT_EQ(d.skipped.at(65).octets, 12);
  EXPECT_EQ(d.skipped.at(62).blocks, 1);
  EXPECT_EQ(d.skipped.at(62).octets, 7);
}

// A CAT034 north marker and a sector crossing, octet by octet (ed. 1.29): FSPEC F8 (I034/010,
// /000, /030, /020, /041), SAC 25 SIC 201, type, time of day 36000.5 s (0x465040), sector,
// rotation period 4 s (0x0200). Every other item of the UAP is walked.
TEST(Asterix, Cat034NorthMarkersAndSectorCrossingsAreRead) {
  const Bytes north = {0xF8, 0x19, 0xC9, 0x01, 0x46, 0x50, 0x40, 0x00, 0x02, 0x00};
  const Bytes sector = {0xF8, 0x19, 0xC9, 0x02, 0x46, 0x50, 0x50, 0x40, 0x02, 0x00};
  // I034/010, I034/000, I034/050 (COM and MDS: 1 + 1 + 2 octets), I034/070 (two counters),
  // I034/090 and an RE of 3 octets.
  const Bytes status = {0xC5, 0x8C, 0x19, 0xC9, 0x01, 0x84, 0x00, 0x00, 0x00, 0x02,
                        0x00, 0x05, 0x00, 0x07, 0x00, 0x00, 0x03, 0xAA, 0xBB};
  Bytes file = block(34, north);
  for (const Bytes& b : {block(34, sector), block(34, status)})
    file.insert(file.end(), b.begin(), b.end());
  const Decoded d = decode(file, "f");
  ASSERT_EQ(d.services.size(), 3u);
  EXPECT_EQ(d.other_blocks, 0);
  const ServiceMessage& m = d.services[0];
  EXPECT_EQ(m.sac, 25);
  EXPECT_EQ(m.sic, 201);
  EXPECT_EQ(m.type, 1);
  EXPECT_DOUBLE_EQ(*m.time_of_day_s, 36000.5);
  EXPECT_DOUBLE_EQ(*m.rotation_period_s, 4.0);
  EXPECT_TRUE(m.north());
  EXPECT_DOUBLE_EQ(*d.services[1].sector_deg, 90.0);
  EXPECT_FALSE(d.services[1].north());  // a crossing of sector 90 deg
  EXPECT_TRUE(d.services[2].north());
  EXPECT_FALSE(d.services[2].time_of_day_s);
  // Written back octet for octet.
  EXPECT_EQ(encodeCat034(std::vector<ServiceMessage>{d.services[0], d.services[1]}), [&] {
    Bytes b = block(34, north);
    b.insert(b.end(), sector.begin(), sector.end());
    b[2] = static_cast<std::uint8_t>(b.size());
    return b;
  }());
  // The data source and the type are mandatory.
  EXPECT_THROW((void)decode(block(34, {0x80, 0x19, 0xC9}), "f"), InputError);
}

// Legacy radars (CAT001 ed. 1.2 and CAT002 ed. 1.1), octet by octet: a plot (FSPEC EA: I001/010,
// /020 TYP 0, /040 RHO 50 NM = 6400 / 128 and THETA 90 deg, /090 FL 330, /141 truncated time
// 100.5 s), a track (TYP 1: walked, not read) and a CAT002 north marker at 36000.5 s.
TEST(Asterix, Cat001PlotsAndCat002NorthMarkersAreRead) {
  Bytes file = block(1, {0xEA, 0x19, 0xC9, 0x20, 0x19, 0x00, 0x40, 0x00, 0x05, 0x28, 0x32, 0x40,
                         0xC0, 0x19, 0xC9, 0x80});
  const Bytes north = block(2, {0xF0, 0x19, 0xC9, 0x01, 0x00, 0x46, 0x50, 0x40});
  file.insert(file.end(), north.begin(), north.end());
  const Decoded d = decode(file, "legacy");
  ASSERT_EQ(d.plots.size(), 1u);
  const Cat048Plot& p = d.plots[0];
  EXPECT_EQ(p.category, 1);
  EXPECT_EQ(p.sac, 25);
  EXPECT_EQ(p.sic, 201);
  EXPECT_DOUBLE_EQ(*p.range_m, 50.0 * 1852.0);
  EXPECT_DOUBLE_EQ(*p.azimuth_rad, kPi / 2);
  EXPECT_DOUBLE_EQ(*p.flight_level, 330.0);
  EXPECT_DOUBLE_EQ(*p.truncated_time_s, 100.5);
  EXPECT_FALSE(p.height_m);
  EXPECT_EQ(d.tracks_not_read, 1);
  ASSERT_EQ(d.services.size(), 1u);
  EXPECT_EQ(d.services[0].category, 2);
  EXPECT_TRUE(d.services[0].north());
  EXPECT_DOUBLE_EQ(*d.services[0].time_of_day_s, 36000.5);
  ASSERT_EQ(d.order.size(), 3u);
  EXPECT_EQ(d.order[1].index, -2);  // the track
  // Converted: the north marker is a radar's; the plot, without a 3-D height, is counted.
  const std::vector<RadarSite> sites = {{"A", Vec3::Zero(), Vec3(50, 1e-3, 1e-3)},
                                        {"B", Vec3(1e4, 0, 0), Vec3(50, 1e-3, 1e-3)}};
  const Recording r = recordingFromAsterix(d, sites, {{25, 201}, {25, 202}}, nullptr);
  EXPECT_EQ(r.counts.north_markers, 1);
  EXPECT_EQ(r.counts.plots, 1);
  EXPECT_EQ(r.counts.plots_no_height, 1);
  EXPECT_EQ(r.counts.tracks_not_read, 1);
  EXPECT_THROW((void)decode(block(1, {0x80, 0x19, 0xC9}), "f"), InputError);  // no I001/020
}

// The GPS recording format of some recorders: a 2200-octet header, then each data block and 10
// octets of a GPS time stamp. Told apart from raw and final framing, and read like the raw
// recording of the same blocks, in a whole and as a stream.
TEST(Asterix, AGpsRecordingIsToldApartAndReadLikeItsBlocks) {
  const Bytes plot = block(48, kPlotRecord), other = block(62, {0x80, 0x19, 0xC9, 0x00});
  Bytes gps(kGpsHeader, 0xCD), raw;
  for (const Bytes* b : {&plot, &other, &plot}) {
    gps.insert(gps.end(), b->begin(), b->end());
    for (int i = 0; i < 10; ++i) gps.push_back(static_cast<std::uint8_t>(i));
    raw.insert(raw.end(), b->begin(), b->end());
  }
  EXPECT_EQ(detectFraming(gps), Framing::kGps);
  EXPECT_EQ(detectFraming(raw), Framing::kRaw);
  EXPECT_EQ(unwrapGps(gps, "g"), raw);
  const std::vector<RadarSite> sites = {{"A", Vec3::Zero(), Vec3(50, 1e-3, 1e-3)},
                                        {"B", Vec3(1e4, 0, 0), Vec3(50, 1e-3, 1e-3)}};
  std::istringstream in(std::string(gps.begin(), gps.end()));
  const Recording r = readRecording(in, "g.gps", sites, {{25, 201}, {25, 202}}, nullptr);
  EXPECT_EQ(r.counts.framing, Framing::kGps);
  EXPECT_EQ(r.counts.plots, 2);
  EXPECT_EQ(r.counts.other_blocks, 1);
  Bytes cut = gps;
  cut.resize(cut.size() - 4);  // the last block's GPS octets cut short
  EXPECT_THROW((void)unwrapGps(cut, "g"), InputError);
  std::istringstream cut_in(std::string(cut.begin(), cut.end()));
  EXPECT_THROW(
      (void)readRecording(cut_in, "g.gps", sites, {{25, 201}, {25, 202}}, nullptr, Framing::kGps),
      InputError);
}

TEST(Asterix, MalformedDataIsAnErrorNamingWhereAndWhat) {
  auto error = [](const Bytes& b) {
    try {
      (void)decode(b, "rec.ast");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  auto has = [](const std::string& m, std::initializer_list<const char*> parts) {
    for (const char* p : parts) EXPECT_NE(m.find(p), std::string::npos) << p << " in: " << m;
  };
  has(error({48, 0, 2}), {"rec.ast", "byte 0", "length 2"});
  has(error({48, 0, 40, 0xF1}), {"byte 0", "runs past the end"});
  has(error({48, 0}), {"header needs 3 octets"});
  Bytes cut = block(48, Bytes(kPlotRecord.begin(), kPlotRecord.begin() + 10));
  has(error(cut), {"CAT048 record 1", "I048/040 needs 4 octet(s)"});
  // CAT021 FRN 43 is not used by the UAP: FSPEC 01 01 01 01 01 01 02 -> FRN 43 (7th octet,
  // first bit) would be 80; use FX chains to reach it.
  has(error(block(21, {0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x80})),
      {"CAT021 record 1", "UAP does not have"});
  // I048/120 announcing its third subfield (spare in the UAP).
  has(error(block(48, {0xF1, 0x01, 0x04, 0x19, 0xC9, 0x41, 0x6F, 0x60, 0xA0, 0x32, 0x00, 0x40, 0x00,
                       0x20})),
      {"I048/120", "subfield 3"});
  has(error(block(48, {0x00})), {"no item"});
  // A time of day of 100000 s (0xC35000 / 128): past midnight.
  has(error(block(48, {0xC0, 0x19, 0xC9, 0xC3, 0x50, 0x00})),
      {"I048/140: a time of day must be below 86400 s, got 100000"});
  // A latitude of 138.6 deg in I021/131 (31 4A 00 00 x 180 / 2^30).
  has(error(block(21, {0x82, 0x19, 0xCA, 0x31, 0x4A, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00})),
      {"I021/131: latitude must be in [-90, 90], got 138.6", "read as CAT021 edition 2.1-2.5",
       "0.23, 0.26 or 1.x"});
  // An edition 0.26 record (FRN 1-4: I021/010, I021/040 of 2 octets, I021/030, I021/130 of 8
  // octets with a latitude of 45 deg) read with the 2.x table runs out of step: refused, naming
  // the edition it was read as.
  has(error(block(21, {0xF0, 0x19, 0xCA, 0x01, 0x00, 0x41, 0x6F, 0x60, 0x00, 0x80, 0x00, 0x00, 0x00,
                       0x20, 0x00, 0x00})),
      {"CAT021", "edition 2.1-2.5"});
  has(error(block(48, {0x40, 0x41, 0x6F, 0x60})), {"no I048/010"});
}

TEST(Asterix, RoundTripsToTheFormatsResolution) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Cat048Plot> plots(5000);  // more than one data block of 65535 octets
  for (Cat048Plot& p : plots) {
    p.sac = 1;
    p.sic = 2;
    p.time_of_day_s = 86399.0 * u(rng);
    p.range_m = 250.0 * 1852.0 * u(rng);
    p.azimuth_rad = 2.0 * kPi * u(rng) - kPi;
    p.height_m = 20000.0 * u(rng) - 1000.0;
    p.flight_level = 400.0 * u(rng);
    p.aircraft_address = static_cast<std::uint32_t>(0xFFFFFF * u(rng));
  }
  const Bytes bytes = encodeCat048(plots);
  const Decoded d = decode(bytes, "rt");
  EXPECT_GT(d.blocks, 1);
  ASSERT_EQ(d.plots.size(), plots.size());
  for (std::size_t i = 0; i < plots.size(); ++i) {
    const Cat048Plot &a = plots[i], &b = d.plots[i];
    EXPECT_NEAR(b.time_of_day_s, a.time_of_day_s, 0.5 / 128 + 1e-9);
    EXPECT_NEAR(*b.range_m, *a.range_m, 0.5 * 1852.0 / 256 + 1e-6);
    double da = std::remainder(*b.azimuth_rad - *a.azimuth_rad, 2.0 * kPi);
    EXPECT_LE(std::abs(da), 0.5 * 2.0 * kPi / 65536 + 1e-12);
    EXPECT_NEAR(*b.height_m, *a.height_m, 0.5 * 25 * 0.3048 + 1e-6);
    EXPECT_NEAR(*b.flight_level, *a.flight_level, 0.125 + 1e-9);
    EXPECT_EQ(*b.aircraft_address, *a.aircraft_address);
  }
  Cat048Plot far = plots[0];
  far.range_m = 300.0 * 1852.0;  // past the 16-bit field's 256 NM: the ERR of I048/RE
  const Decoded back = decode(encodeCat048(std::vector<Cat048Plot>{far}), "far");
  ASSERT_EQ(back.plots.size(), 1u);
  EXPECT_NEAR(*back.plots[0].range_m, *far.range_m, 0.5 * 1852.0 / 256 + 1e-6);
  far.range_m = 70000.0 * 1852.0;  // past the ERR's 65536 NM
  try {
    (void)encodeCat048(std::vector<Cat048Plot>{far});
    ADD_FAILURE() << "a range past 65536 NM was written";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "range_m");
  }
}

// A plot at 257 NM, worked out by hand (CAT048 ed. 1.21 and its Reserved Expansion Field,
// ed. 1.11): FSPEC FRN 1, 2, 4 (D0) + FX -> D1, 01, 01, FRN 28 (02); I048/010 19 C9; I048/140
// 41 6F 60; I048/040 RHO at its largest FF FF, THETA 90 deg 40 00; I048/RE: its length, the
// items indicator, then the ERR 257 x 256 = 0x010100. Once with ERR alone (length 5, indicator
// 08) and once after an RPC with its score alone (length 7, indicator 18, RPC 80 0A).
TEST(Asterix, TheExtendedRangeReportGivesRangesPast256Nm) {
  const Bytes head = {0xD1, 0x01, 0x01, 0x02, 0x19, 0xC9, 0x41, 0x6F, 0x60, 0xFF, 0xFF, 0x40, 0x00};
  for (const Bytes& re :
       {Bytes{0x05, 0x08, 0x01, 0x01, 0x00}, Bytes{0x07, 0x18, 0x80, 0x0A, 0x01, 0x01, 0x00}}) {
    Bytes record = head;
    record.insert(record.end(), re.begin(), re.end());
    const Decoded d = decode(block(48, record), "err");
    ASSERT_EQ(d.plots.size(), 1u);
    EXPECT_DOUBLE_EQ(*d.plots[0].range_m, 257.0 * 1852.0);
    EXPECT_DOUBLE_EQ(*d.plots[0].azimuth_rad, kPi / 2);
  }
  // Without ERR the field changes nothing; an ERR cut short is an error naming the item.
  Bytes no_err = head;
  for (const std::uint8_t o : Bytes{0x03, 0x10, 0x00}) no_err.push_back(o);  // RPC, no ERR
  const Decoded d = decode(block(48, no_err), "no-err");
  EXPECT_DOUBLE_EQ(*d.plots[0].range_m, 65535.0 / 256.0 * 1852.0);
  Bytes short_err = head;
  for (const std::uint8_t o : Bytes{0x04, 0x08, 0x01, 0x01}) short_err.push_back(o);
  try {
    (void)decode(block(48, short_err), "short");
    ADD_FAILURE() << "a cut ERR was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("I048/RE"), std::string::npos) << e.what();
  }
}

TEST(Asterix, NacpStandsForItsBound) {
  EXPECT_DOUBLE_EQ(nacpBound95(9), 30.0);
  EXPECT_DOUBLE_EQ(nacpBound95(8), 92.6);
  EXPECT_DOUBLE_EQ(nacpBound95(0), 0.0);
  EXPECT_DOUBLE_EQ(nacpBound95(13), 0.0);
  EXPECT_EQ(nacpOf(25.0), 9);
  EXPECT_EQ(nacpOf(30.0), 9);
  EXPECT_EQ(nacpOf(31.0), 8);
  EXPECT_EQ(nacpOf(2.0), 11);
  EXPECT_EQ(nacpOf(1e6), 0);
}

// ---- CAT063 ---------------------------------------------------------------------------------

// Worked out by hand from the CAT063 specification (ed. 1.6, UAP and item layouts): service
// SAC 0 SIC 1; time of day 3600.5 s = 460864 / 128 -> 07 08 40; sensor SAC 25 SIC 201; I063/060
// CON 1 (degraded) -> 40; I063/070 -12 ms -> FF F4; I063/090 gain 2e-4 = 20 x 1e-5 -> 00 14 and
// bias 0.0234375 NM = 3 / 128 NM (43.406 m) -> 00 03; I063/091 0.098876953125 deg = 18 x 360 / 2^16
// -> 00 12; I063/092 -9 LSB -> FF F7.
// FSPEC: FRN 1, 3, 4, 5, 6 (BC) + FX -> BD; FRN 9, 10, 11 -> 70.
const Bytes kCat063Record = {0xBD, 0x70, 0x00, 0x01, 0x07, 0x08, 0x40, 0x19, 0xC9, 0x40,
                             0xFF, 0xF4, 0x00, 0x14, 0x00, 0x03, 0x00, 0x12, 0xFF, 0xF7};
constexpr double kLsbRad = 2.0 * kPi / 65536.0;

Cat063Record handRecord() {
  Cat063Record r;
  r.data_source = {0, 1};
  r.time_of_day_s = 3600.5;
  r.sensor = {25, 201};
  r.connection = Connection::kDegraded;
  r.time_bias_s = -0.012;
  r.psr_range = RangeGainBias{2e-4, 3.0 / 128.0 * 1852.0};
  r.psr_azimuth_rad = 18 * kLsbRad;
  r.psr_elevation_rad = -9 * kLsbRad;
  return r;
}

TEST(Cat063, EncodesARecordAsTheSpecificationLaysItOut) {
  const Cat063Record r = handRecord();
  EXPECT_EQ(encodeCat063(std::span<const Cat063Record>(&r, 1)), block(63, kCat063Record));
}

TEST(Cat063, DecodesTheHandWorkedRecord) {
  const std::vector<Cat063Record> got = decodeCat063(block(63, kCat063Record), "t");
  ASSERT_EQ(got.size(), 1u);
  const Cat063Record& r = got[0];
  EXPECT_EQ(r.data_source.sac, 0);
  EXPECT_EQ(r.data_source.sic, 1);
  EXPECT_DOUBLE_EQ(r.time_of_day_s, 3600.5);
  EXPECT_EQ(r.sensor.sac, 25);
  EXPECT_EQ(r.sensor.sic, 201);
  EXPECT_EQ(r.connection, Connection::kDegraded);
  EXPECT_FALSE(r.psr_nogo);
  ASSERT_TRUE(r.time_bias_s && r.psr_range && r.psr_azimuth_rad && r.psr_elevation_rad);
  EXPECT_NEAR(*r.time_bias_s, -0.012, 1e-12);
  EXPECT_NEAR(r.psr_range->gain, 2e-4, 1e-12);
  EXPECT_NEAR(r.psr_range->bias_m, 3.0 / 128.0 * 1852.0, 1e-9);
  EXPECT_NEAR(*r.psr_azimuth_rad, 18 * kLsbRad, 1e-15);
  EXPECT_NEAR(*r.psr_elevation_rad, -9 * kLsbRad, 1e-15);
  EXPECT_FALSE(r.ssr_range || r.ssr_azimuth_rad);
}

// Random values in the format's range come back within half a least significant bit.
TEST(Cat063, RoundTripsWithinHalfALeastSignificantBit) {
  const std::uint32_t seed = 63;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Cat063Record> in;
  for (int i = 0; i < 200; ++i) {
    Cat063Record r;
    r.sensor = {static_cast<std::uint8_t>(i % 256), static_cast<std::uint8_t>(i / 3)};
    r.time_of_day_s = 43200.0 + 40000.0 * u(rng);
    r.connection = static_cast<Connection>(i % 4);
    r.ssr_nogo = i % 2 == 0;
    RangeGainBias rg{3e-1 * u(rng), 400e3 * u(rng)};
    if (i % 2 == 0) {
      r.ssr_range = rg;
      r.ssr_azimuth_rad = 3.1 * u(rng);
    } else {
      r.psr_range = rg;
      r.psr_azimuth_rad = 3.1 * u(rng);
      r.psr_elevation_rad = 0.5 * u(rng);
      r.time_bias_s = 30.0 * u(rng);
    }
    in.push_back(r);
  }
  const std::vector<Cat063Record> out = decodeCat063(encodeCat063(in), "t");
  ASSERT_EQ(out.size(), in.size()) << "seed " << seed;
  const double range_lsb = 1852.0 / 128.0;
  for (std::size_t i = 0; i < in.size(); ++i) {
    SCOPED_TRACE("record " + std::to_string(i) + ", seed " + std::to_string(seed));
    const Cat063Record &a = in[i], &b = out[i];
    EXPECT_EQ(b.sensor.sac, a.sensor.sac);
    EXPECT_EQ(b.sensor.sic, a.sensor.sic);
    EXPECT_EQ(b.connection, a.connection);
    EXPECT_EQ(b.ssr_nogo, a.ssr_nogo);
    EXPECT_NEAR(b.time_of_day_s, a.time_of_day_s, 0.5 / 128.0 + 1e-9);
    const auto& ra = a.ssr_range ? a.ssr_range : a.psr_range;
    const auto& rb = a.ssr_range ? b.ssr_range : b.psr_range;
    ASSERT_TRUE(rb.has_value());
    EXPECT_NEAR(rb->gain, ra->gain, 0.5e-5 + 1e-12);
    EXPECT_NEAR(rb->bias_m, ra->bias_m, 0.5 * range_lsb + 1e-9);
    const auto& aa = a.ssr_range ? a.ssr_azimuth_rad : a.psr_azimuth_rad;
    const auto& ab = a.ssr_range ? b.ssr_azimuth_rad : b.psr_azimuth_rad;
    ASSERT_TRUE(ab.has_value());
    EXPECT_NEAR(*ab, *aa, 0.5 * kLsbRad + 1e-12);
    if (a.psr_elevation_rad) {
      ASSERT_TRUE(b.psr_elevation_rad && b.time_bias_s);
      EXPECT_NEAR(*b.psr_elevation_rad, *a.psr_elevation_rad, 0.5 * kLsbRad + 1e-12);
      EXPECT_NEAR(*b.time_bias_s, *a.time_bias_s, 0.5e-3 + 1e-12);
    }
  }
}

TEST(Cat063, AValueTheFormatCannotCarryIsRefusedNamingTheItem) {
  Cat063Record r = handRecord();
  r.psr_range->bias_m = 300.0 * 1852.0;  // past 256 NM
  try {
    encodeCat063(std::span<const Cat063Record>(&r, 1));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "I063/090 bias_m");
  }
  r = handRecord();
  r.psr_azimuth_rad = 3.2;  // past 180 deg
  EXPECT_THROW(encodeCat063(std::span<const Cat063Record>(&r, 1)), InputError);
}

TEST(Cat063, AMalformedRecordIsNamedByItsByteAndItem) {
  Bytes cut = block(63, kCat063Record);
  cut.resize(cut.size() - 1);
  cut[2] = static_cast<std::uint8_t>(cut.size());  // a block that ends inside I063/092
  try {
    decodeCat063(cut, "feed");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("I063/092"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("feed: byte"), std::string::npos) << e.what();
  }
  // FRN 12 is spare: its FSPEC bit is an error.
  Bytes spare = kCat063Record;
  spare[1] |= 0x02;
  EXPECT_THROW(decodeCat063(block(63, spare), "feed"), InputError);
  // Without I063/050 a record tells of no sensor.
  const Bytes no_sensor = {0xA0, 0x00, 0x01, 0x07, 0x08, 0x40};
  try {
    decodeCat063(block(63, no_sensor), "feed");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("I063/050"), std::string::npos) << e.what();
  }
}

TEST(Cat063, BlocksOfOtherCategoriesAreSkippedAndCounted) {
  Bytes bytes = block(48, kPlotRecord);
  const Bytes c63 = block(63, kCat063Record);
  bytes.insert(bytes.end(), c63.begin(), c63.end());
  std::int64_t others = -1;
  EXPECT_EQ(decodeCat063(bytes, "t", &others).size(), 1u);
  EXPECT_EQ(others, 1);
}

}  // namespace
}  // namespace radreg::pipeline::asterix
