// A pipeline's state as a file: what it has learnt (information, linearisation points, open
// targets, counts), so that a run can stop and resume, and a saved estimate can seed another
// run as its prior.
//
// The file is JSON: {"format": "radreg-state", "version": 1, "sites": [...], "estimator_kind",
// "fusion", "window_s", "direct_labels", "estimator": {"type": "pairwise" | "network" |
// "dynamic", ...}, "younger": null | {...}, ...}. Values are in the engine's units (m, rad, s),
// written with 17 significant digits so that they read back bit for bit. It is a machine file:
// read it with readState, which checks every field (docs/model.md sec. 14).
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

#include "radreg/pipeline/pipeline.hpp"

namespace radreg::pipeline {

/// The largest state file read (bytes) and the deepest nesting of its arrays and objects.
inline constexpr std::int64_t kMaxStateBytes = std::int64_t{1} << 30;
inline constexpr int kMaxStateDepth = 16;
/// The most values (numbers, strings, arrays, objects) a state may hold: parsing costs about
/// 35 bytes of memory per value beside the text (a 24 MB state of short numbers, refused at
/// this limit, peaked at 373 MB), so this bounds it under 400 MB. A state of 256 radars holds
/// about 2 million (its retired information alone is 1280 x 1280).
inline constexpr std::int64_t kMaxStateValues = 10'000'000;

/// The state as the JSON text described above.
std::string stateToJson(const PipelineState& state);
/// Parses a state; throws InputError naming `source` and the field ("source: estimator.units[3].Y:
/// must be 6 x 6, got 3 x 3") for text that is not JSON, a duplicate key, a missing or extra
/// field, a value of the wrong type or size, or a file over the limits. The values' fit to a
/// network is checked when a Pipeline restores it.
PipelineState stateFromJson(const std::string& text, const std::string& source);
/// Reads a whole stream (at most kMaxStateBytes) and parses it.
PipelineState readState(std::istream& in, const std::string& source);

/// What a pipeline knows now, as a prior for a new run over the same radars: the information
/// of its data and priors, and the estimate's (minimum-norm) mean.
BiasPrior posteriorPrior(const Pipeline& pipeline);

}  // namespace radreg::pipeline
