// ASTERIX CAT034 (monoradar service messages, ed. 1.27 - 1.29) read: the north markers and
// sector crossings that tell where a radar's antenna revolutions begin (docs/asterix.md).
#include "detail/asterix_reader.hpp"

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

}  // namespace

Cat034Message cat034Of(Cursor& c) {
  Cat034Message m;
  bool source = false, type = false;
  readRecord(c, kUap034, [&](int frn, std::span<const std::uint8_t> b) {
    switch (frn) {
      case 1:
        m.sac = b[0];
        m.sic = b[1];
        source = true;
        break;
      case 2:
        m.type = b[0];
        type = true;
        break;
      case 3:
        m.time_of_day_s = timeOfDayOf(c, b, "I034/030");
        break;
      case 4:
        m.sector_deg = b[0] * (360.0 / 256.0);
        break;
      case 5:
        m.rotation_period_s = u(b, 0, 2) / 128.0;
        break;
      default:
        break;
    }
  });
  if (!source) c.fail("I034/010 (data source) is mandatory");
  if (!type) c.fail("I034/000 (message type) is mandatory");
  return m;
}

}  // namespace radreg::pipeline::asterix::detail
