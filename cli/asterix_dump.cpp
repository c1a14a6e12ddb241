#include "asterix_dump.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <span>
#include <vector>

#include "output.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/pipeline/asterix.hpp"
#include "radreg/pipeline/asterix_recording.hpp"
#include "radreg/pipeline/capture.hpp"

namespace radreg::cli {
namespace {

namespace ax = pipeline::asterix;
using ordered_json = nlohmann::ordered_json;

std::string hexAddress(std::uint32_t a) {
  char s[8];
  std::snprintf(s, sizeof s, "%06X", a & 0xFFFFFFu);
  return s;
}

template <class T>
void put(ordered_json& j, const char* key, const std::optional<T>& v) {
  if (v) j[key] = *v;
}

ordered_json plotJson(const ax::Cat048Plot& p) {
  ordered_json j;
  j["sac"] = p.sac;
  j["sic"] = p.sic;
  if (p.category != 1) j["time_of_day_s"] = p.time_of_day_s;
  put(j, "truncated_time_of_day_s", p.truncated_time_s);
  put(j, "range_m", p.range_m);
  if (p.azimuth_rad) j["azimuth_deg"] = *p.azimuth_rad * 180.0 / 3.14159265358979323846;
  put(j, "flight_level", p.flight_level);
  put(j, "height_m", p.height_m);
  if (p.aircraft_address) j["mode_s_address"] = hexAddress(*p.aircraft_address);
  put(j, "track_number", p.track_number);
  return j;
}

ordered_json adsbJson(const ax::Cat021Report& a) {
  ordered_json j;
  j["sac"] = a.sac;
  j["sic"] = a.sic;
  put(j, "time_of_day_s", a.time_of_day_s);
  put(j, "lat_deg", a.lat_deg);
  put(j, "lon_deg", a.lon_deg);
  put(j, "geometric_height_m", a.geometric_height_m);
  put(j, "flight_level", a.flight_level);
  put(j, "nacp", a.nacp);
  put(j, "nucp", a.nucp);
  if (a.target_address) j["mode_s_address"] = hexAddress(*a.target_address);
  return j;
}

ordered_json serviceJson(const ax::ServiceMessage& m) {
  ordered_json j;
  j["sac"] = m.sac;
  j["sic"] = m.sic;
  put(j, "time_of_day_s", m.time_of_day_s);
  j["message_type"] = m.type;
  put(j, "sector_deg", m.sector_deg);
  put(j, "rotation_period_s", m.rotation_period_s);
  return j;
}

// One line: the JSON object, or its fields as key=value.
void printLine(const ordered_json& j, bool json) {
  if (json) {
    std::cout << j.dump() << '\n';
    return;
  }
  const char* sep = "";
  for (const auto& [k, v] : j.items()) {
    std::cout << sep << k << '=' << (v.is_string() ? v.get<std::string>() : v.dump());
    sep = " ";
  }
  std::cout << '\n';
}

// The records of one unit of data blocks at `base` in the file (or in its datagram: `packet`,
// the capture's packet number, is then given first).
void dumpBlocks(std::span<const std::uint8_t> blocks, std::size_t base, const std::string& source,
                bool json, std::int64_t packet = 0) {
  const ax::Decoded d = ax::decode(blocks, source);
  for (const ax::Decoded::Entry& e : d.order) {
    ordered_json j;
    if (packet > 0) j["packet"] = packet;
    j["offset"] = base + e.offset;
    j["category"] = e.category;
    ordered_json body;
    if (e.index == -2) {
      j["skipped"] = "a track report (radreg reads plots)";
      printLine(j, json);
      continue;
    }
    if (e.index < 0) {
      j["skipped"] = "category not read";
      printLine(j, json);
      continue;
    }
    const auto i = static_cast<std::size_t>(e.index);
    body = e.category == 48   ? plotJson(d.plots[i])
           : e.category == 21 ? adsbJson(d.adsb[i])
                              : serviceJson(d.services[i]);
    for (const auto& [k, v] : body.items()) j[k] = v;
    printLine(j, json);
  }
}

}  // namespace

CLI::App* addAsterixCommands(CLI::App& app, AsterixDumpArgs& a) {
  CLI::App* asterix = app.add_subcommand("asterix", "Look into ASTERIX recordings");
  asterix->require_subcommand(1);
  CLI::App* dump = asterix->add_subcommand(
      "dump",
      "Every record decoded, one line each (CAT048 plots, CAT021 ADS-B, CAT034 service "
      "messages; blocks of other categories named as skipped)");
  dump->add_option("file", a.file, "ASTERIX recording (raw data blocks or final framing)")
      ->required();
  dump->add_option("--asterix-framing", a.framing,
                   "auto (detected from the first octets), raw, final or gps")
      ->check(CLI::IsMember({"auto", "raw", "final", "gps"}))
      ->capture_default_str();
  dump->add_flag("--json", a.json, "One JSON object per line (absent items are absent keys)");
  return dump;
}

void runAsterixDump(const AsterixDumpArgs& a) {
  checkInputFile(a.file, "file", "recording");
  std::ifstream in(a.file, std::ios::binary);
  if (!in) throw InputError("(file)", a.file + ": cannot be opened", InputError::Verbatim{});
  std::vector<std::uint8_t> bytes;
  char buf[1 << 16];
  while (in.read(buf, sizeof buf) || in.gcount() > 0) {
    bytes.insert(bytes.end(), buf, buf + in.gcount());
    if (bytes.size() > pipeline::kMaxRecordingBytes)
      throw InputError("(file)", a.file + ": more than 1 GiB of ASTERIX", InputError::Verbatim{});
  }
  if (bytes.empty()) throw InputError("(file)", a.file + ": is empty", InputError::Verbatim{});
  if (pipeline::isCapture(bytes)) {
    // Each UDP datagram's payload: data blocks, offsets within the datagram.
    pipeline::CaptureCounts counts;
    std::int64_t n = 0;
    for (const pipeline::Datagram& d :
         pipeline::readCapture(a.file, counts, pipeline::kMaxRecordingBytes)) {
      ++n;
      const std::string where = a.file + " (datagram " + std::to_string(n) + ")";
      // Offsets are those of the blocks, without any ORADIS headers.
      dumpBlocks(ax::datagramBlocks(d.payload, where), 0, where, a.json, n);
    }
    return;
  }
  const ax::Framing framing = a.framing == "raw"     ? ax::Framing::kRaw
                              : a.framing == "final" ? ax::Framing::kFinal
                              : a.framing == "gps"   ? ax::Framing::kGps
                                                     : ax::detectFraming(bytes);
  const std::span<const std::uint8_t> all(bytes);
  const bool gps = framing == ax::Framing::kGps;
  if (gps && all.size() < ax::kGpsHeader)
    (void)ax::unwrapGps(all, a.file);  // refused, naming the header
  std::size_t pos = gps ? ax::kGpsHeader : 0;
  while (pos < all.size()) {
    // One unit at a time: a data block, or a final envelope (validated whole by unwrapFinal).
    const bool final_framing = framing == ax::Framing::kFinal;
    const std::size_t header = final_framing ? 8 : 3;
    std::size_t len = all.size() - pos;
    if (len >= header)
      len = final_framing ? (std::size_t{all[pos]} << 8 | all[pos + 1])
                          : (std::size_t{all[pos + 1]} << 8 | all[pos + 2]);
    len = std::min(std::max<std::size_t>(len, 1), all.size() - pos);
    const auto unit = all.subspan(pos, len);
    if (gps && all.size() - pos < len + ax::kGpsPost)
      (void)ax::unwrapGps(all.subspan(pos - ax::kGpsHeader), a.file);  // refused, naming it
    if (final_framing)
      dumpBlocks(ax::unwrapFinal(unit, a.file + " (byte " + std::to_string(pos) + ")"), pos + 8,
                 a.file, a.json);
    else
      dumpBlocks(unit, pos, a.file, a.json);
    pos += len + (gps ? ax::kGpsPost : 0);
  }
}

}  // namespace radreg::cli
