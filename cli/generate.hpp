// `radreg generate grid` (a synthetic network scenario) and `radreg generate sweep` (a family of
// scenario files over a grid of parameters).
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "radreg/sim/generator.hpp"

namespace radreg::cli {

struct GridArgs {
  sim::GridOptions grid;
  std::string out;
  double spacing_km = 100.0, coverage_km = 150.0;
  std::vector<double> wgs84;  ///< LAT LON, or empty.
};
struct SweepArgs {
  std::string base, out;
  std::vector<std::string> params;
};

/// Adds `grid` and `sweep` under `gen`; returns them.
std::pair<CLI::App*, CLI::App*> addGenerateCommands(CLI::App& gen, GridArgs& grid,
                                                    SweepArgs& sweep);
/// Both throw InputError (exit 2) naming the option or field of bad input, OutputError (exit
/// 3) for an output that cannot be written.
void runGrid(GridArgs args);
void runSweep(const SweepArgs& args);

}  // namespace radreg::cli
