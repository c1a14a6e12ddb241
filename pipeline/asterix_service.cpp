// ASTERIX radar service messages, CAT034 (ed. 1.27 - 1.29) and its predecessor CAT002 (ed. 1.0 -
// 1.1), read: the north markers and sector crossings that tell where a radar's antenna
// revolutions begin; and CAT001 (ed. 1.1 - 1.4), the legacy radars' target reports
// (docs/asterix.md).
#include "detail/asterix_reader.hpp"

#include <algorithm>
#include <optional>

namespace radreg::pipeline::asterix::detail {
namespace {

constexpr Sub kS1{Kind::kFixed, 1}, kS2{Kind::kFixed, 2}, kNoSub{Kind::kFixed, 0};
// I034/050 System Configuration and Status: COM, two spare bits, PSR, SSR, MDS (2 octets).
constexpr std::array<Sub, 6> k034_050{kS1, kNoSub, kNoSub, kS1, kS1, kS2};
// I034/060 System Processing Mode: COM, two spare bits, PSR, SSR, MDS.
constexpr std::array<Sub, 6> k034_060{kS1, kNoSub, kNoSub, kS1, kS1, kS1};

const std::array<Item, 14> kUap034 = {F("I034/010", 2),
                                      F("I034/000", 1),
                                      F("I034/030", 3),
                                      F("I034/020", 1),
                                      F("I034/041", 2),
                                      C("I034/050", k034_050),
                                      C("I034/060", k034_060),  //
                                      R("I034/070", 2),
                                      F("I034/100", 8),
                                      F("I034/110", 1),
                                      F("I034/120", 8),
                                      F("I034/090", 2),
                                      X("RE"),
                                      X("SP")};

// CAT002 ed. 1.0 - 1.1, FRN 1 .. 14.
const std::array<Item, 14> kUap002 = {
    F("I002/010", 2), F("I002/000", 1), F("I002/020", 1), F("I002/030", 3), F("I002/041", 2),
    E("I002/050"),
    E("I002/060"),  //
    R("I002/070", 2), F("I002/100", 8), F("I002/090", 2), E("I002/080"),    kNone,
    X("SP"),          X("RFS")};

// CAT001 ed. 1.1 - 1.4: two UAPs, told apart by I001/020's TYP (FRN 1 and 2 are the same in
// both). Plots, FRN 1 .. 21:
const std::array<Item, 21> kUap001Plot = {F("I001/010", 2),
                                          E("I001/020"),
                                          F("I001/040", 4),
                                          F("I001/070", 2),
                                          F("I001/090", 2),
                                          E("I001/130"),
                                          F("I001/141", 2),  //
                                          F("I001/050", 2),
                                          F("I001/120", 1),
                                          F("I001/131", 1),
                                          F("I001/080", 2),
                                          F("I001/100", 4),
                                          F("I001/060", 2),
                                          E("I001/030"),  //
                                          F("I001/150", 1),
                                          kNone,
                                          kNone,
                                          kNone,
                                          kNone,
                                          X("SP"),
                                          X("RFS")};
// Tracks, FRN 1 .. 28:
const std::array<Item, 28> kUap001Track = {F("I001/010", 2),
                                           E("I001/020"),
                                           F("I001/161", 2),
                                           F("I001/040", 4),
                                           F("I001/042", 4),
                                           F("I001/200", 4),
                                           F("I001/070", 2),  //
                                           F("I001/090", 2),
                                           F("I001/141", 2),
                                           E("I001/130"),
                                           F("I001/131", 1),
                                           F("I001/120", 1),
                                           E("I001/170"),
                                           E("I001/210"),  //
                                           F("I001/050", 2),
                                           F("I001/080", 2),
                                           F("I001/100", 4),
                                           F("I001/060", 2),
                                           E("I001/030"),
                                           X("SP"),
                                           X("RFS"),  //
                                           F("I001/150", 1),
                                           kNone,
                                           kNone,
                                           kNone,
                                           kNone,
                                           kNone,
                                           kNone};

}  // namespace

namespace {

// Where the two service categories keep what registration reads: the FRNs of the time of day,
// the sector number and the antenna rotation period (I0xx/010 and I0xx/000 are FRN 1 and 2).
struct ServiceLayout {
  std::uint8_t category;
  const std::array<Item, 14>& uap;
  int time_frn, sector_frn, period_frn;
  const char *time_item, *source_item, *type_item;
};

ServiceMessage serviceOf(Cursor& c, const ServiceLayout& l) {
  ServiceMessage m;
  m.category = l.category;
  bool source = false, type = false;
  readRecord(c, l.uap, [&](int frn, std::span<const std::uint8_t> b) {
    if (frn == 1) {
      m.sac = b[0];
      m.sic = b[1];
      source = true;
    } else if (frn == 2) {
      m.type = b[0];
      type = true;
    } else if (frn == l.time_frn) {
      m.time_of_day_s = timeOfDayOf(c, b, l.time_item);
    } else if (frn == l.sector_frn) {
      m.sector_deg = b[0] * (360.0 / 256.0);
    } else if (frn == l.period_frn) {
      m.rotation_period_s = u(b, 0, 2) / 128.0;
    }
  });
  if (!source) c.fail(std::string(l.source_item) + " (data source) is mandatory");
  if (!type) c.fail(std::string(l.type_item) + " (message type) is mandatory");
  return m;
}

}  // namespace

ServiceMessage cat002Of(Cursor& c) {
  return serviceOf(c, {2, kUap002, 4, 3, 5, "I002/030", "I002/010", "I002/000"});
}

ServiceMessage cat034Of(Cursor& c) {
  return serviceOf(c, {34, kUap034, 3, 4, 5, "I034/030", "I034/010", "I034/000"});
}

std::optional<Cat048Plot> cat001Of(Cursor& c) {
  // The FSPEC, then I001/010 and I001/020 (the same in both UAPs), then the rest of the UAP
  // that I001/020's TYP names.
  std::vector<int> frns;
  for (std::uint8_t o = 0x01; o & 0x01;) {
    o = c.byte("FSPEC");
    for (int b = 7; b >= 1; --b) frns.push_back((o >> b) & 0x01);
    if (frns.size() > kUap001Track.size() + 7) c.fail("FSPEC longer than the UAP");
  }
  Cat048Plot p;
  p.category = 1;
  bool source = false, track = false;
  auto item = [&](const auto& uap, std::size_t k) {
    if (k >= uap.size())
      c.fail("FSPEC announces FRN " + std::to_string(k + 1) + ", the UAP has " +
             std::to_string(uap.size()));
    return readItem(c, uap[k]);
  };
  for (std::size_t k = 0; k < std::min<std::size_t>(2, frns.size()); ++k) {
    if (!frns[k]) continue;
    const auto b = item(kUap001Plot, k);
    if (k == 0) {
      p.sac = b[0];
      p.sic = b[1];
      source = true;
    } else {
      track = (b[0] & 0x80) != 0;
      p.simulated = (b[0] & 0x40) != 0;
    }
  }
  if (!source) c.fail("no I001/010 (data source)");
  if (frns.size() < 2 || !frns[1]) c.fail("no I001/020 (target report descriptor)");
  for (std::size_t k = 2; k < frns.size(); ++k) {
    if (!frns[k]) continue;
    if (track) {
      (void)item(kUap001Track, k);  // a track is walked, not used: radreg takes plots
      continue;
    }
    const auto b = item(kUap001Plot, k);
    if (k == 2) {
      p.range_m = u(b, 0, 2) / 128.0 * kNmToM;
      p.azimuth_rad = u(b, 2, 2) * (2.0 * 3.14159265358979323846 / 65536.0);
    } else if (k == 4) {
      p.flight_level = static_cast<double>(signedField(u(b, 0, 2), 14)) / 4.0;
    } else if (k == 6) {
      p.truncated_time_s = u(b, 0, 2) / 128.0;
    }
  }
  if (track) return std::nullopt;
  return p;
}

}  // namespace radreg::pipeline::asterix::detail
