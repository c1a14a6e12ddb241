// `radreg register --asterix`: a recording read into radreg's reports, and its counts shown.
#pragma once

#include <iosfwd>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "radreg/pipeline/asterix.hpp"
#include "radreg/pipeline/asterix_recording.hpp"
#include "radreg/pipeline/sites.hpp"

namespace radreg::cli {

/// `--asterix-framing`: "auto" (detect), "raw" or "final".
std::optional<pipeline::asterix::Framing> parseFraming(const std::string& text);

/// Reads and converts the recording `in` for the radars of `sites` (each needs sac_sic), in
/// `framing` (nullopt: detected). Throws InputError naming the radar without one, the file past
/// pipeline::kMaxRecordingBytes, or what the decoder found malformed.
pipeline::Recording readAsterix(std::istream& in, const std::string& source,
                                const pipeline::Sites& sites,
                                std::optional<pipeline::asterix::Framing> framing = std::nullopt);

nlohmann::ordered_json asterixCountsJson(const pipeline::RecordingCounts& c);
std::string asterixCountsText(const pipeline::RecordingCounts& c);
/// "N blocks of other categories skipped (CAT034 n, ...)".
std::string skippedText(const pipeline::RecordingCounts& c);

}  // namespace radreg::cli
