#include "asterix_input.hpp"

#include <fstream>
#include <iomanip>
#include <istream>
#include <sstream>
#include <vector>

#include "radreg/engine/error.hpp"
#include "radreg/pipeline/asterix.hpp"

namespace radreg::cli {

std::optional<pipeline::asterix::Framing> parseFraming(const std::string& text) {
  if (text == "auto") return std::nullopt;
  if (text == "raw") return pipeline::asterix::Framing::kRaw;
  if (text == "final") return pipeline::asterix::Framing::kFinal;
  if (text == "gps") return pipeline::asterix::Framing::kGps;
  throw InputError("--asterix-framing", "must be auto, raw, final or gps, got '" + text + "'");
}

pipeline::Recording readAsterix(std::istream& in, const std::string& source,
                                const pipeline::Sites& sites,
                                std::optional<pipeline::asterix::Framing> framing) {
  const std::vector<pipeline::AsterixSource> sources = sites.asterixSources();
  const auto frame = sites.frame();
  // A capture file (told by its magic number) holds the ASTERIX in its UDP payloads.
  std::uint8_t head[4] = {};
  if (source != "(stdin)") {
    std::ifstream peek(source, std::ios::binary);
    peek.read(reinterpret_cast<char*>(head), sizeof head);
  }
  if (pipeline::isCapture(head)) {
    pipeline::CaptureCounts counts;
    std::string raw;
    std::int64_t n = 0;
    for (const pipeline::Datagram& d :
         pipeline::readCapture(source, counts, pipeline::kMaxRecordingBytes)) {
      ++n;
      // A recorder's headers in the datagrams are taken off.
      const auto blocks = pipeline::asterix::datagramBlocks(
          d.payload, source + " (datagram " + std::to_string(n) + ")");
      raw.append(blocks.begin(), blocks.end());
    }
    if (raw.empty())
      throw InputError("(file)",
                       source + ": a capture of " + std::to_string(counts.packets) +
                           " packets with no UDP payload (" + std::to_string(counts.not_udp) +
                           " not UDP, " + std::to_string(counts.fragments) + " fragments, " +
                           std::to_string(counts.truncated) + " truncated, " +
                           std::to_string(counts.other_link) + " of an unknown link type)",
                       InputError::Verbatim{});
    std::istringstream payloads(raw);
    pipeline::Recording rec =
        pipeline::readRecording(payloads, source + " (UDP payloads)", sites.sites(), sources,
                                frame ? &*frame : nullptr, pipeline::asterix::Framing::kRaw);
    rec.counts.capture = counts;
    return rec;
  }
  return pipeline::readRecording(in, source, sites.sites(), sources, frame ? &*frame : nullptr,
                                 framing);
}

namespace {

// The categories skipped whole, by category ("34": {"blocks", "octets", "reason"}).
nlohmann::ordered_json skippedJson(const pipeline::RecordingCounts& c) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const auto& [cat, k] : c.skipped) {
    std::string key = std::to_string(cat);
    if (key.size() < 3) key.insert(0, 3 - key.size(), '0');
    j[key] = {{"blocks", k.blocks}, {"octets", k.octets}, {"reason", "category not read"}};
  }
  return j;
}

}  // namespace

std::string skippedText(const pipeline::RecordingCounts& c) {
  std::ostringstream os;
  os << c.other_blocks << " blocks of other categories skipped";
  const char* sep = " (";
  for (const auto& [cat, k] : c.skipped) {
    os << sep << "CAT" << std::setw(3) << std::setfill('0') << cat << std::setfill(' ') << " "
       << k.blocks;
    sep = ", ";
  }
  if (!c.skipped.empty()) os << ")";
  return os.str();
}

nlohmann::ordered_json asterixCountsJson(const pipeline::RecordingCounts& c) {
  nlohmann::ordered_json j = {{"framing", pipeline::asterix::toString(c.framing)},
                              {"envelopes", c.envelopes},
                              {"plots", c.plots},
                              {"plots_used", c.plots_used},
                              {"plots_rejected",
                               {{"unknown_source", c.plots_unknown_source},
                                {"no_position", c.plots_no_position},
                                {"no_height", c.plots_no_height},
                                {"height_unreachable", c.plots_height_unreachable}}},
                              {"adsb", c.adsb},
                              {"references_used", c.references_used},
                              {"adsb_rejected",
                               {{"no_address", c.adsb_no_address},
                                {"no_position", c.adsb_no_position},
                                {"no_accuracy", c.adsb_no_accuracy},
                                {"flat_sites", c.adsb_flat_sites}}},
                              {"services", c.services},
                              {"north_markers", c.north_markers},
                              {"services_rejected",
                               {{"unknown_source", c.services_unknown_source},
                                {"no_time", c.services_no_time},
                                {"not_needed", c.services_other}}},
                              {"tracks_not_read", c.tracks_not_read},
                              {"other_blocks", c.other_blocks},
                              {"categories", skippedJson(c)}};
  if (c.capture)
    j["capture"] = {{"packets", c.capture->packets},
                    {"udp", c.capture->udp},
                    {"payload_octets", c.capture->payload_octets},
                    {"not_udp", c.capture->not_udp},
                    {"fragments", c.capture->fragments},
                    {"truncated", c.capture->truncated},
                    {"other_link", c.capture->other_link}};
  return j;
}

std::string asterixCountsText(const pipeline::RecordingCounts& c) {
  std::ostringstream os;
  os << "ASTERIX";
  if (c.capture)
    os << " (a capture: " << c.capture->packets << " packets, " << c.capture->udp
       << " UDP datagrams read; " << c.capture->not_udp << " not UDP, " << c.capture->fragments
       << " fragments, " << c.capture->truncated << " truncated, " << c.capture->other_link
       << " of an unknown link type)";
  if (c.framing == pipeline::asterix::Framing::kGps) os << " (a GPS recording)";
  if (c.framing == pipeline::asterix::Framing::kFinal)
    os << " (final framing, " << c.envelopes << " envelopes)";
  os << ": " << c.plots << " CAT048 plots: " << c.plots_used << " used";
  if (c.plotsRejected() > 0)
    os << ", " << c.plotsRejected() << " rejected (" << c.plots_unknown_source
       << " of no radar of the sites, " << c.plots_no_position << " without a position, "
       << c.plots_no_height << " without a 3-D height, " << c.plots_height_unreachable
       << " with a height no elevation gives)";
  os << "; " << c.adsb << " CAT021 ADS-B reports: " << c.references_used << " used as references";
  if (c.adsbRejected() > 0)
    os << ", " << c.adsbRejected() << " rejected (" << c.adsb_no_address << " without an address, "
       << c.adsb_no_position << " without time, position or height, " << c.adsb_no_accuracy
       << " without NACp or NUCp, " << c.adsb_flat_sites << " for sites in a flat frame)";
  if (c.services > 0) {
    os << "; " << c.services << " CAT034 service messages: " << c.north_markers
       << " north markers used";
    if (c.services_unknown_source + c.services_no_time + c.services_other > 0)
      os << " (" << c.services_unknown_source << " of no radar of the sites, " << c.services_no_time
         << " without a time, " << c.services_other << " of other kinds, not needed)";
  }
  if (c.tracks_not_read > 0) os << "; " << c.tracks_not_read << " CAT001 track reports not read";
  if (c.other_blocks > 0) os << "; " << skippedText(c);
  os << ".\n";
  return os.str();
}

}  // namespace radreg::cli
