#include "radreg/pipeline/asterix.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <initializer_list>
#include <optional>
#include <sstream>

#include "detail/asterix_reader.hpp"
#include "radreg/engine/error.hpp"

namespace radreg::pipeline::asterix {
namespace {

using namespace detail;  // the reading machinery

constexpr double kPi = 3.14159265358979323846;

// ---- The UAPs (docs/asterix.md) ------------------------------------------------------------

// CAT048 ed. 1.21 - 1.31, FRN 1 .. 28.
const std::array<Item, 28> kUap048 = {F("I048/010", 2),
                                      F("I048/140", 3),
                                      E("I048/020"),
                                      F("I048/040", 4),
                                      F("I048/070", 2),
                                      F("I048/090", 2),
                                      C("I048/130", k048_130),  //
                                      F("I048/220", 3),
                                      F("I048/240", 6),
                                      R("I048/250", 8),
                                      F("I048/161", 2),
                                      F("I048/042", 4),
                                      F("I048/200", 4),
                                      E("I048/170"),  //
                                      F("I048/210", 4),
                                      E("I048/030"),
                                      F("I048/080", 2),
                                      F("I048/100", 4),
                                      F("I048/110", 2),
                                      C("I048/120", k048_120),
                                      F("I048/230", 2),  //
                                      F("I048/260", 7),
                                      F("I048/055", 1),
                                      F("I048/050", 2),
                                      F("I048/065", 1),
                                      F("I048/060", 2),
                                      X("SP"),
                                      X("RE")};

// CAT021 ed. 2.1 - 2.5, FRN 1 .. 49.
const std::array<Item, 49> kUap021 = {F("I021/010", 2),
                                      E("I021/040"),
                                      F("I021/161", 2),
                                      F("I021/015", 1),
                                      F("I021/071", 3),
                                      F("I021/130", 6),
                                      F("I021/131", 8),  //
                                      F("I021/072", 3),
                                      F("I021/150", 2),
                                      F("I021/151", 2),
                                      F("I021/080", 3),
                                      F("I021/073", 3),
                                      F("I021/074", 4),
                                      F("I021/075", 3),  //
                                      F("I021/076", 4),
                                      F("I021/140", 2),
                                      E("I021/090"),
                                      F("I021/210", 1),
                                      F("I021/070", 2),
                                      F("I021/230", 2),
                                      F("I021/145", 2),  //
                                      F("I021/152", 2),
                                      F("I021/200", 1),
                                      F("I021/155", 2),
                                      F("I021/157", 2),
                                      F("I021/160", 4),
                                      F("I021/165", 2),
                                      F("I021/077", 3),  //
                                      F("I021/170", 6),
                                      F("I021/020", 1),
                                      C("I021/220", k021_220),
                                      F("I021/146", 2),
                                      F("I021/148", 2),
                                      C("I021/110", k021_110),
                                      F("I021/016", 1),  //
                                      F("I021/008", 1),
                                      E("I021/271"),
                                      F("I021/132", 1),
                                      R("I021/250", 8),
                                      F("I021/260", 7),
                                      F("I021/400", 1),
                                      C("I021/295", k021_295),  //
                                      kNone,
                                      kNone,
                                      kNone,
                                      kNone,
                                      kNone,
                                      X("RE"),
                                      X("SP")};

// The Extended Range Report of an I048/RE (Reserved Expansion Field, `re` with its length
// octet first), in metres, or none. The field's items indicator announces, in order, MD5, M5N,
// M4E, RPC, ERR, RTC and CPC; the items before ERR are skipped by their own structure (compound
// items of fixed subfields with an FX-extended primary subfield, M4E an extended item).
std::optional<double> extendedRange(const Cursor& c, std::span<const std::uint8_t> re) {
  std::size_t at = 1;
  auto need = [&](std::size_t n, const char* what) {
    if (re.size() < at + n)
      c.fail(std::string("I048/RE: ") + what + " runs past the field's length of " +
             std::to_string(re.size()));
  };
  need(1, "the items indicator");
  const std::uint8_t indicator = re[at++];
  if (!(indicator & 0x08)) return std::nullopt;  // no ERR
  if (indicator & 0x01) c.fail("I048/RE: an items indicator longer than one octet");
  // Skips a compound item whose subfields have the given sizes.
  auto compound = [&](std::initializer_list<std::size_t> sizes, const char* name) {
    std::vector<bool> present;
    for (std::uint8_t o = 0x01; o & 0x01;) {
      need(1, name);
      o = re[at++];
      for (int b = 7; b >= 1; --b) present.push_back((o >> b) & 0x01);
    }
    std::size_t k = 0;
    for (const std::size_t size : sizes) {
      if (k < present.size() && present[k]) {
        need(size, name);
        at += size;
      }
      ++k;
    }
    for (; k < present.size(); ++k)
      if (present[k]) c.fail(std::string("I048/RE: ") + name + ": an unknown subfield");
  };
  if (indicator & 0x80) compound({1, 4, 6, 2, 2, 1, 1}, "MD5");
  if (indicator & 0x40) compound({1, 4, 6, 2, 2, 1, 1, 1}, "M5N");
  if (indicator & 0x20)
    for (std::uint8_t o = 0x01; o & 0x01;) {
      need(1, "M4E");
      o = re[at++];
    }
  if (indicator & 0x10) compound({1, 2, 2, 2}, "RPC");
  need(3, "ERR");
  return u(re, at, 3) / 256.0 * kNmToM;
}

Cat048Plot plotOf(Cursor& c) {
  Cat048Plot p;
  bool source = false, time = false;
  std::optional<double> extended_range;
  readRecord(c, kUap048, [&](int frn, std::span<const std::uint8_t> b) {
    switch (frn) {
      case 1:
        p.sac = b[0];
        p.sic = b[1];
        source = true;
        break;
      case 2:
        p.time_of_day_s = timeOfDayOf(c, b, "I048/140");
        time = true;
        break;
      case 3:
        p.type = static_cast<std::uint8_t>(b[0] >> 5);
        p.simulated = (b[0] & 0x10) != 0;
        break;
      case 4:
        p.range_m = u(b, 0, 2) / 256.0 * kNmToM;
        p.azimuth_rad = u(b, 2, 2) * (2.0 * kPi / 65536.0);
        break;
      case 6:
        p.flight_level = static_cast<double>(signedField(u(b, 0, 2), 14)) / 4.0;
        break;
      case 11:
        p.track_number = static_cast<std::uint16_t>(u(b, 0, 2) & 0x0FFF);
        break;
      case 8:
        p.aircraft_address = u(b, 0, 3);
        break;
      case 19:
        p.height_m = static_cast<double>(signedField(u(b, 0, 2), 14)) * 25.0 * kFtToM;
        break;
      case 28:
        extended_range = extendedRange(c, b);
        break;
      default:
        break;
    }
  });
  // Past 256 NM the range is the ERR's (I048/040 then carries its largest value).
  if (extended_range && p.range_m) p.range_m = extended_range;
  if (!source) c.fail("no I048/010 (data source)");
  if (!time) c.fail("no I048/140 (time of day)");
  return p;
}

// A CAT021 record at the cursor: its source, time, position, address, accuracy and height.
Cat021Report adsbOf(Cursor& c) {
  Cat021Report r;
  bool source_id = false;
  std::optional<int> nucp_or_nic, mops_version;
  std::optional<double> t071, t073, lat130, lon130;
  readRecord(c, kUap021, [&](int frn, std::span<const std::uint8_t> b) {
    switch (frn) {
      case 1:
        r.sac = b[0];
        r.sic = b[1];
        source_id = true;
        break;
      case 5:
        t071 = timeOfDayOf(c, b, "I021/071");
        break;
      case 12:
        t073 = timeOfDayOf(c, b, "I021/073");
        break;
      case 6:
        lat130 = static_cast<double>(signedField(u(b, 0, 3), 24)) * 180.0 / 8388608.0;
        lon130 = static_cast<double>(signedField(u(b, 3, 3), 24)) * 180.0 / 8388608.0;
        break;
      case 7:
        r.lat_deg = static_cast<double>(signedField(u(b, 0, 4), 32)) * 180.0 / 1073741824.0;
        r.lon_deg = static_cast<double>(signedField(u(b, 4, 4), 32)) * 180.0 / 1073741824.0;
        break;
      case 11:
        r.target_address = u(b, 0, 3);
        break;
      case 17:  // NACp: the second octet's bits 5..2, if the first extends
        if (b.size() >= 2) r.nacp = (b[1] >> 1) & 0x0F;
        nucp_or_nic = (b[0] >> 1) & 0x0F;
        break;
      case 18:  // I021/210 MOPS version: VN, bits 6..4
        mops_version = (b[0] >> 3) & 0x07;
        break;
      case 21:  // I021/145, 1/4 FL
        r.flight_level = static_cast<double>(signedField(u(b, 0, 2), 16)) / 4.0;
        break;
      case 16:
        r.geometric_height_m = static_cast<double>(signedField(u(b, 0, 2), 16)) * 6.25 * kFtToM;
        break;
      default:
        break;
    }
  });
  if (!source_id) c.fail("no I021/010 (data source)");
  auto latitude = [&](const std::optional<double>& lat, const char* item) {
    if (!lat || std::abs(*lat) <= 90.0) return;
    std::ostringstream os;
    os << item << ": latitude must be in [-90, 90], got " << *lat;
    c.fail(os.str());
  };
  latitude(r.lat_deg, "I021/131");
  latitude(lat130, "I021/130");
  if (r.lon_deg && std::abs(*r.lon_deg) > 180.0) {
    std::ostringstream os;
    os << "I021/131: longitude must be in [-180, 180], got " << *r.lon_deg;
    c.fail(os.str());
  }
  r.time_of_day_s = t071 ? t071 : t073;
  // The first part of I021/090 is NUCp for MOPS version 0 and NIC (an integrity bound, not an
  // accuracy) from version 1 on: it is read only where I021/210 says version 0.
  if (mops_version == 0) r.nucp = nucp_or_nic;
  if (!r.lat_deg && lat130) {
    r.lat_deg = lat130;
    r.lon_deg = lon130;
  }
  return r;
}

// A CAT021 record read with the table of editions 2.1-2.5, whose errors say so: the earlier
// editions (0.23, 0.26, 1.x) lay their items out otherwise, and are refused, not misread.
Cat021Report adsbOfEdition2(Cursor& c) {
  try {
    return adsbOf(c);
  } catch (const InputError& e) {
    throw InputError("asterix",
                     std::string(e.what()) +
                         " (read as CAT021 edition 2.1-2.5; a recording of edition 0.23, 0.26 "
                         "or 1.x has other item tables and is not read)",
                     InputError::Verbatim{});
  }
}

}  // namespace

void detail::forEachBlock(std::span<const std::uint8_t> bytes, const std::string& source,
                          const std::function<void(int, std::size_t, std::size_t)>& use) {
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    if (bytes.size() - pos < 3) {
      std::ostringstream os;
      os << source << ": byte " << pos << ": a data block header needs 3 octets, the file has "
         << bytes.size() - pos << " left";
      throw InputError("asterix", os.str(), InputError::Verbatim{});
    }
    const int cat = bytes[pos];
    const std::size_t len = (static_cast<std::size_t>(bytes[pos + 1]) << 8) | bytes[pos + 2];
    if (len < 4 || len > bytes.size() - pos) {
      std::ostringstream os;
      os << source << ": byte " << pos << ": CAT" << cat << " data block of length " << len
         << (len < 4 ? " (a block has a 3-octet header and at least one record)"
                     : " runs past the end of the file (" + std::to_string(bytes.size() - pos) +
                           " octets left)");
      throw InputError("asterix", os.str(), InputError::Verbatim{});
    }
    use(cat, pos, len);
    pos += len;
  }
}

std::vector<std::span<const std::uint8_t>> dataBlocks(std::span<const std::uint8_t> bytes,
                                                      const std::string& source) {
  std::vector<std::span<const std::uint8_t>> out;
  forEachBlock(bytes, source, [&](int, std::size_t pos, std::size_t len) {
    out.push_back(bytes.subspan(pos, len));
  });
  return out;
}

Decoded decode(std::span<const std::uint8_t> bytes, const std::string& source) {
  Decoded out;
  forEachBlock(bytes, source, [&](int cat, std::size_t pos, std::size_t len) {
    ++out.blocks;
    if (cat != 48 && cat != 21 && cat != 34 && cat != 1 && cat != 2) {
      out.order.push_back({pos, cat, -1});
      ++out.other_blocks;
      SkippedCategory& skipped = out.skipped[cat];
      ++skipped.blocks;
      skipped.octets += static_cast<std::int64_t>(len);
      return;
    }
    Cursor c(bytes, pos + 3, pos + len, source, cat);
    while (!c.done()) {
      c.nextRecord();
      ++out.records;
      const std::size_t at = c.pos();
      std::int64_t index = static_cast<std::int64_t>(cat == 48 || cat == 1   ? out.plots.size()
                                                     : cat == 34 || cat == 2 ? out.services.size()
                                                                             : out.adsb.size());
      if (cat == 48) {
        out.plots.push_back(plotOf(c));
      } else if (cat == 1) {
        std::optional<Cat048Plot> plot = cat001Of(c);
        if (plot) {
          out.plots.push_back(*plot);
        } else {
          ++out.tracks_not_read;
          index = -2;  // a track
        }
      } else if (cat == 34) {
        out.services.push_back(cat034Of(c));
      } else if (cat == 2) {
        out.services.push_back(cat002Of(c));
      } else {
        out.adsb.push_back(adsbOfEdition2(c));
      }
      out.order.push_back({at, cat, index});
    }
  });
  return out;
}

double nacpBound95(int nacp) {
  static constexpr std::array<double, 12> kBound = {
      0.0,          10 * kNmToM,  4 * kNmToM,    2 * kNmToM, 1 * kNmToM, 0.5 * kNmToM,
      0.3 * kNmToM, 0.1 * kNmToM, 0.05 * kNmToM, 30.0,       10.0,       3.0};
  return nacp >= 1 && nacp <= 11 ? kBound[static_cast<std::size_t>(nacp)] : 0.0;
}

double nucpBound95(int nucp) {
  // DO-260 (DO-242): the 95 % accuracy bound of each NUCp, 9 .. 1.
  static constexpr std::array<double, 10> kBound = {
      0.0,           10 * kNmToM,  5 * kNmToM,    1 * kNmToM, 0.5 * kNmToM,
      0.25 * kNmToM, 0.1 * kNmToM, 0.05 * kNmToM, 10.0,       3.0};
  return nucp >= 1 && nucp <= 9 ? kBound[static_cast<std::size_t>(nucp)] : 0.0;
}

int nacpOf(double bound95_m) {
  for (int n = 11; n >= 1; --n)
    if (bound95_m <= nacpBound95(n)) return n;
  return 0;
}

}  // namespace radreg::pipeline::asterix
