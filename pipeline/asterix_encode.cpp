// ASTERIX CAT048, CAT021 and CAT034 records written (docs/asterix.md): the simulator's recordings
// and the codec's round-trip tests.
#include "radreg/pipeline/asterix.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <sstream>

#include "radreg/engine/error.hpp"
#include "radreg/pipeline/cat063.hpp"

namespace radreg::pipeline::asterix {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

// ---- Writing -------------------------------------------------------------------------------

namespace {

using Octets = std::vector<std::uint8_t>;

// A value rounded to `lsb` units that must fit [lo, hi]; throws naming the field otherwise.
std::int64_t quantise(const char* field, double value, double lsb, std::int64_t lo,
                      std::int64_t hi) {
  const double q = std::round(value / lsb);
  if (!(std::isfinite(value) && q >= static_cast<double>(lo) && q <= static_cast<double>(hi))) {
    std::ostringstream os;
    os << "cannot be written in ASTERIX (" << static_cast<double>(lo) * lsb << " .. "
       << static_cast<double>(hi) * lsb << "), got " << value;
    throw InputError(field, os.str());
  }
  return static_cast<std::int64_t>(q);
}

void put(Octets& o, std::uint64_t v, int n) {
  for (int i = n - 1; i >= 0; --i) o.push_back(static_cast<std::uint8_t>((v >> (8 * i)) & 0xFF));
}

// One record from its items, in FRN order: the FSPEC (7 bits per octet, FX on all but the
// last), then the items.
Octets record(const std::vector<std::pair<int, Octets>>& items) {
  const int last = items.back().first;
  Octets fspec(static_cast<std::size_t>((last - 1) / 7 + 1), 0);
  for (const auto& [frn, data] : items)
    fspec[static_cast<std::size_t>((frn - 1) / 7)] |=
        static_cast<std::uint8_t>(0x80 >> ((frn - 1) % 7));
  for (std::size_t i = 0; i + 1 < fspec.size(); ++i) fspec[i] |= 0x01;
  Octets out = fspec;
  for (const auto& [frn, data] : items) out.insert(out.end(), data.begin(), data.end());
  return out;
}

// Records into data blocks of category `cat`, each at most 65523 octets: 65535 less the final
// envelope's header and footer, so that any block can be wrapped in one.
constexpr std::size_t kMaxBlockOctets = 65535 - 12;
Octets blocks(int cat, const std::vector<Octets>& records) {
  Octets out;
  std::size_t header = 0;
  auto open = [&] {
    header = out.size();
    out.push_back(static_cast<std::uint8_t>(cat));
    out.push_back(0);
    out.push_back(0);
  };
  auto close = [&] {
    const std::size_t len = out.size() - header;
    out[header + 1] = static_cast<std::uint8_t>(len >> 8);
    out[header + 2] = static_cast<std::uint8_t>(len & 0xFF);
  };
  for (const Octets& r : records) {
    if (out.empty() || out.size() - header + r.size() > kMaxBlockOctets) {
      if (!out.empty()) close();
      open();
    }
    out.insert(out.end(), r.begin(), r.end());
  }
  if (!out.empty()) close();
  return out;
}

std::uint64_t twos(std::int64_t v, int bits) {
  return static_cast<std::uint64_t>(v) & ((std::uint64_t{1} << bits) - 1);
}

// `v` as `octets` big-endian octets; throws naming `field` unless it fits `bits`.
Octets unsignedItem(const char* field, std::uint64_t v, int bits, int octets) {
  if (v >> bits)
    throw InputError(field, "must fit " + std::to_string(bits) + " bits, got " + std::to_string(v));
  Octets o;
  put(o, v, octets);
  return o;
}

// `value` in `lsb` units as a `bits`-bit two's complement field of `octets` octets.
Octets signedItem(const char* field, double value, double lsb, int bits, int octets) {
  const std::int64_t half = std::int64_t{1} << (bits - 1);
  Octets o;
  put(o, twos(quantise(field, value, lsb, -half, half - 1), bits), octets);
  return o;
}

Octets timeOfDay(const char* field, double t) {
  Octets o;
  // A time that rounds up to midnight is midnight of the next day.
  const std::int64_t q = quantise(field, t, 1.0 / 128.0, 0, 86400 * 128);
  put(o, static_cast<std::uint64_t>(q % (86400 * 128)), 3);
  return o;
}

// I063/080 and I063/090: the gain (16 bits, 1e-5) then the bias (16 bits, 1/128 NM).
Octets rangeGainBias(const char* gain_field, const char* bias_field, const RangeGainBias& v) {
  Octets o = signedItem(gain_field, v.gain, 1e-5, 16, 2);
  const Octets b = signedItem(bias_field, v.bias_m / 1852.0, 1.0 / 128.0, 16, 2);
  o.insert(o.end(), b.begin(), b.end());
  return o;
}
constexpr double kCat063AngleLsbRad = 2.0 * kPi / 65536.0;

}  // namespace

std::vector<std::uint8_t> encodeCat063(std::span<const Cat063Record> records) {
  std::vector<Octets> out;
  for (const Cat063Record& r : records) {
    std::vector<std::pair<int, Octets>> items;
    items.push_back({1, {r.data_source.sac, r.data_source.sic}});
    if (r.service) items.push_back({2, {*r.service}});
    items.push_back({3, timeOfDay("I063/030", r.time_of_day_s)});
    items.push_back({4, {r.sensor.sac, r.sensor.sic}});
    // I063/060: CON (2 bits), PSR, SSR, then MDS, ADS, MLT GO, and no extension.
    items.push_back(
        {5,
         {static_cast<std::uint8_t>((static_cast<unsigned>(r.connection) << 6) |
                                    (r.psr_nogo ? 0x20 : 0) | (r.ssr_nogo ? 0x10 : 0))}});
    if (r.time_bias_s)
      items.push_back({6, signedItem("I063/070", *r.time_bias_s * 1e3, 1.0, 16, 2)});
    if (r.ssr_range)
      items.push_back({7, rangeGainBias("I063/080 gain", "I063/080 bias_m", *r.ssr_range)});
    if (r.ssr_azimuth_rad)
      items.push_back({8, signedItem("I063/081", *r.ssr_azimuth_rad, kCat063AngleLsbRad, 16, 2)});
    if (r.psr_range)
      items.push_back({9, rangeGainBias("I063/090 gain", "I063/090 bias_m", *r.psr_range)});
    if (r.psr_azimuth_rad)
      items.push_back({10, signedItem("I063/091", *r.psr_azimuth_rad, kCat063AngleLsbRad, 16, 2)});
    if (r.psr_elevation_rad)
      items.push_back(
          {11, signedItem("I063/092", *r.psr_elevation_rad, kCat063AngleLsbRad, 16, 2)});
    out.push_back(record(items));
  }
  return blocks(63, out);
}

std::vector<std::uint8_t> encodeCat048(std::span<const Cat048Plot> plots) {
  std::vector<Octets> records;
  for (const Cat048Plot& p : plots) {
    std::vector<std::pair<int, Octets>> items;
    items.push_back({1, {p.sac, p.sic}});
    items.push_back({2, timeOfDay("time_of_day_s", p.time_of_day_s)});
    if (p.type > 7) throw InputError("type", "must be 0 .. 7, got " + std::to_string(p.type));
    items.push_back({3, {static_cast<std::uint8_t>((p.type << 5) | (p.simulated ? 0x10 : 0))}});
    std::optional<Octets> extended;  // I048/RE with the ERR, for a range of 256 NM or more
    if (p.range_m && p.azimuth_rad) {
      Octets o;
      const std::int64_t rho = quantise("range_m", *p.range_m, kNmToM / 256.0, 0, 0xFFFFFF);
      put(o, static_cast<std::uint64_t>(std::min<std::int64_t>(rho, 0xFFFF)), 2);
      if (rho > 0xFFFF) {
        extended = Octets{5, 0x08};  // its length, the items indicator: ERR alone
        put(*extended, static_cast<std::uint64_t>(rho), 3);
      }
      const double turn = *p.azimuth_rad / (2.0 * kPi);
      const double a = (turn - std::floor(turn)) * 65536.0;
      if (!std::isfinite(a)) throw InputError("azimuth_rad", "must be finite");
      put(o, static_cast<std::uint64_t>(std::llround(a)) % 65536, 2);
      items.push_back({4, o});
    }
    if (p.flight_level)
      items.push_back({6, signedItem("flight_level", *p.flight_level, 0.25, 14, 2)});
    if (p.aircraft_address)
      items.push_back({8, unsignedItem("aircraft_address", *p.aircraft_address, 24, 3)});
    if (p.track_number) items.push_back({11, unsignedItem("track_number", *p.track_number, 12, 2)});
    if (p.height_m)
      items.push_back({19, signedItem("height_m", *p.height_m, 25.0 * kFtToM, 14, 2)});
    if (extended) items.push_back({28, *extended});
    records.push_back(record(items));
  }
  return blocks(48, records);
}

std::vector<std::uint8_t> encodeCat021(std::span<const Cat021Report> reports) {
  std::vector<Octets> records;
  for (const Cat021Report& r : reports) {
    std::vector<std::pair<int, Octets>> items;
    items.push_back({1, {r.sac, r.sic}});
    items.push_back({2, {0x00}});  // ATP 0: a 24-bit ICAO address; ARC 0: 25 ft altitude
    if (r.time_of_day_s) items.push_back({5, timeOfDay("time_of_day_s", *r.time_of_day_s)});
    if (r.lat_deg && r.lon_deg) {
      Octets o;
      const double lsb = 180.0 / 1073741824.0;
      const double lon = *r.lon_deg >= 180.0 ? *r.lon_deg - 360.0 : *r.lon_deg;
      put(o,
          twos(
              quantise("lat_deg", *r.lat_deg, lsb, -(std::int64_t{1} << 29), std::int64_t{1} << 29),
              32),
          4);
      put(o,
          twos(quantise("lon_deg", lon, lsb, -(std::int64_t{1} << 30), (std::int64_t{1} << 30) - 1),
               32),
          4);
      items.push_back({7, o});
    }
    if (r.target_address)
      items.push_back({11, unsignedItem("target_address", *r.target_address, 24, 3)});
    if (r.geometric_height_m)
      items.push_back(
          {16, signedItem("geometric_height_m", *r.geometric_height_m, 6.25 * kFtToM, 16, 2)});
    if (r.nucp && (*r.nucp < 0 || *r.nucp > 15))
      throw InputError("nucp", "must be 0 .. 15, got " + std::to_string(*r.nucp));
    if (r.nacp && (*r.nacp < 0 || *r.nacp > 15))
      throw InputError("nacp", "must be 0 .. 15, got " + std::to_string(*r.nacp));
    if (r.nacp || r.nucp) {
      // The first part: NUCp (MOPS version 0) or 0; the extension with NACp if there is one.
      Octets q = {static_cast<std::uint8_t>((r.nucp ? *r.nucp : 0) << 1)};
      if (r.nacp) {
        q[0] |= 0x01;
        q.push_back(static_cast<std::uint8_t>(*r.nacp << 1));
      }
      items.push_back({17, q});
    }
    if (r.nucp) items.push_back({18, {0x02}});  // I021/210: MOPS version 0, 1090 ES
    records.push_back(record(items));
  }
  return blocks(21, records);
}

std::vector<std::uint8_t> encodeCat034(std::span<const ServiceMessage> messages) {
  std::vector<Octets> records;
  for (const ServiceMessage& m : messages) {
    std::vector<std::pair<int, Octets>> items;
    items.push_back({1, {m.sac, m.sic}});
    items.push_back({2, {m.type}});
    if (m.time_of_day_s) items.push_back({3, timeOfDay("time_of_day_s", *m.time_of_day_s)});
    if (m.sector_deg)
      items.push_back({4,
                       {static_cast<std::uint8_t>(
                           quantise("sector_deg", *m.sector_deg, 360.0 / 256.0, 0, 255))}});
    if (m.rotation_period_s) {
      Octets o;
      put(o,
          static_cast<std::uint64_t>(
              quantise("rotation_period_s", *m.rotation_period_s, 1.0 / 128.0, 0, 65535)),
          2);
      items.push_back({5, o});
    }
    records.push_back(record(items));
  }
  return blocks(34, records);
}

// DO-260B / ED-102A: NACp's estimated position uncertainty, a 95 % horizontal bound.
}  // namespace radreg::pipeline::asterix
