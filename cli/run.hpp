// `radreg run`: a Monte Carlo study of one scenario, as text, JSON or an output folder.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

#include "common.hpp"
#include "study.hpp"

namespace radreg::cli {

struct RunArgs {
  std::string scenario, out;
  StudyArgs study;
  bool json = false, no_map = false;
  std::string python = "/usr/bin/python3";
  CLI::Option* python_opt = nullptr;  ///< Given: checked before the runs.
};

void addRunOptions(CLI::App& cmd, RunArgs& args);
/// Throws InputError (exit 2) naming the file, field or option of bad input, OutputError
/// (exit 3) for an output that cannot be written.
void runRun(const RunArgs& args, const GlobalArgs& global);

}  // namespace radreg::cli
