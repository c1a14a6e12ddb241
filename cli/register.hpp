// `radreg register`: a reports CSV or an ASTERIX recording (a file or a live feed on standard
// input) registered through pipeline::Registration.
#pragma once

#include <CLI/CLI.hpp>

#include <nlohmann/json.hpp>
#include <string>

#include "radreg/engine/error.hpp"
#include "radreg/pipeline/feed.hpp"
#include "radreg/pipeline/registration.hpp"
#include "radreg/pipeline/sites.hpp"

namespace radreg::cli {

struct RegisterArgs {
  std::string sites, reports, asterix, framing = "auto";
  std::string estimator = "pseudo", association, fusion = "auto", checks = "auto";
  std::string time_stamps = "auto";
  double process_noise = 1.0, follow = 0.0, window_s = 0.0, max_latency_s = 2.0;
  bool process_noise_given = false;
  std::string state_in, state_out, prior_from, out, compensated;
  bool json = false, no_map = false;
  std::string python = "/usr/bin/python3";
  CLI::Option* python_opt = nullptr;  ///< Given: checked before the work.
  std::string map_script;             ///< The map's plot script (set by the caller).
};

/// The options register and serve share: --process-noise, --time-stamps, --checks, --window-s.
void addRegistrationTuning(CLI::App& cmd, RegisterArgs& args);
/// Adds the subcommand's options to `reg`, stored in `args`.
void addRegisterOptions(CLI::App& reg, RegisterArgs& args);
// Shared with `serve`, which takes the same registration options.
/// An error of the library's registration under the option the user typed.
InputError underRegisterOption(const InputError& e);
/// A state file read for `option` (--state-in, --prior-from, --state).
pipeline::PipelineState loadState(const std::string& path, const char* option);
/// The sites' network with the process noise of `args`.
pipeline::Network networkOf(const pipeline::Sites& sites, const RegisterArgs& args);
/// The registration's options (estimator, fusion, window, checks, association, states).
pipeline::RegistrationOptions registrationOptions(const RegisterArgs& args);
/// The reorder window of a live feed and what it did.
nlohmann::ordered_json reorderJson(const pipeline::ReorderFeed& r);

/// Runs it. Throws InputError (exit 2) naming the option, file, line or field of bad input,
/// OutputError (exit 3) for an output that cannot be written.
void runRegister(RegisterArgs args);

}  // namespace radreg::cli
