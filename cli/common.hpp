// What the subcommands share: exit statuses, loading files under a watchdog, and errors named
// by the option the user typed.
#pragma once

#include <cstdint>
#include <string>

#include "radreg/engine/error.hpp"
#include "radreg/pipeline/sites.hpp"
#include "radreg/sim/campaign.hpp"
#include "radreg/sim/monte_carlo.hpp"
#include "radreg/sim/scenario.hpp"

namespace radreg::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitOutput = 3;

/// "process_noise_scale" -> "--process-noise-scale": options' fields are the options.
std::string optionName(const std::string& field);
/// The same error under the name of the option the user typed.
InputError underOption(const InputError& e, const std::string& option);

/// A scenario or sites file parsed under a watchdog: the YAML library has had inputs it never
/// returns from, and a bad file must end in a clear exit 2 (naming the file), not a hang.
sim::Scenario loadScenarioWatched(const std::string& path);
pipeline::Sites loadSitesWatched(const std::string& path);

/// A seed as typed: digits only, 0 .. 2^64 - 1; InputError under `option` otherwise.
std::uint64_t parseSeed(const std::string& text, const std::string& option);

/// A one-line progress counter on stderr, only when stderr is a terminal and not `quiet`.
sim::ProgressFn makeProgress(bool quiet, const std::string& label);
/// The campaign's progress on stderr (runs done, time left), under the same conditions.
sim::CampaignProgressFn makeCampaignProgress(bool quiet, const std::string& label);

/// The files the tool ships beside it: in <prefix>/share/radreg when it runs installed as
/// <prefix>/bin/radreg, in the source tree when it runs from the build tree.
struct DataFiles {
  std::string scenario_dir, paper_plot, map_plot, campaign_plot;
  std::string web_dir;  ///< The dashboard of `serve`.
};
DataFiles dataFiles();

/// The options every subcommand sees.
struct GlobalArgs {
  bool quiet = false, verbose = false;
  DataFiles data;
};

}  // namespace radreg::cli
