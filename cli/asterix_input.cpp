#include "asterix_input.hpp"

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
  throw InputError("--asterix-framing", "must be auto, raw or final, got '" + text + "'");
}

pipeline::Recording readAsterix(std::istream& in, const std::string& source,
                                const pipeline::Sites& sites,
                                std::optional<pipeline::asterix::Framing> framing) {
  const std::vector<pipeline::AsterixSource> sources = sites.asterixSources();
  const auto frame = sites.frame();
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
  return {{"framing", pipeline::asterix::toString(c.framing)},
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
          {"other_blocks", c.other_blocks},
          {"categories", skippedJson(c)}};
}

std::string asterixCountsText(const pipeline::RecordingCounts& c) {
  std::ostringstream os;
  os << "ASTERIX";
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
      os << " (" << c.services_unknown_source << " of no radar of the sites, "
         << c.services_no_time << " without a time, " << c.services_other
         << " of other kinds, not needed)";
  }
  if (c.other_blocks > 0) os << "; " << skippedText(c);
  os << ".\n";
  return os.str();
}

}  // namespace radreg::cli
