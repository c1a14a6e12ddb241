// `radreg simulate`: one run of a scenario's radar reports written as CSV or ASTERIX, the data
// `radreg register` reads.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace radreg::cli {

struct SimulateArgs {
  std::string scenario, reports, seed_text, asterix, framing = "raw";
  bool labels = false;
  CLI::Option* seed = nullptr;
};

void addSimulateOptions(CLI::App& cmd, SimulateArgs& args);
/// Throws InputError (exit 2) naming the file, field or option of bad input, OutputError
/// (exit 3) for an output that cannot be written.
void runSimulate(const SimulateArgs& args);

}  // namespace radreg::cli
