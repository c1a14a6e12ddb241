// `radreg asterix dump`: every record of an ASTERIX recording decoded, one line each.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace radreg::cli {

struct AsterixDumpArgs {
  std::string file, framing = "auto";
  bool json = false;
};

/// Adds `asterix` with its `dump` subcommand to `app`; returns the `dump` command.
CLI::App* addAsterixCommands(CLI::App& app, AsterixDumpArgs& args);
/// Throws InputError (exit 2) naming the file, the byte and the item of malformed input.
void runAsterixDump(const AsterixDumpArgs& args);

}  // namespace radreg::cli
