// `radreg register`: a reports CSV or an ASTERIX recording (a file or a live feed on standard
// input) registered through pipeline::Registration.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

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

/// Adds the subcommand's options to `reg`, stored in `args`.
void addRegisterOptions(CLI::App& reg, RegisterArgs& args);
/// Runs it. Throws InputError (exit 2) naming the option, file, line or field of bad input,
/// OutputError (exit 3) for an output that cannot be written.
void runRegister(RegisterArgs args);

}  // namespace radreg::cli
