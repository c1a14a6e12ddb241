// What the subcommands share: exit statuses, loading files under a watchdog, and errors named
// by the option the user typed.
#pragma once

#include <string>

#include "radreg/engine/error.hpp"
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
sim::Scenario loadSitesWatched(const std::string& path);

}  // namespace radreg::cli
