// `radreg bound`: the static and dynamic Cramer-Rao bounds of a scenario.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace radreg::cli {

struct BoundArgs {
  std::string scenario;
  bool json = false;
};

void addBoundOptions(CLI::App& cmd, BoundArgs& args);
/// Throws InputError (exit 2) naming the file and field of a bad scenario.
void runBound(const BoundArgs& args);

}  // namespace radreg::cli
