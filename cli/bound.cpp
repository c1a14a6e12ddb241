#include "bound.hpp"

#include <iostream>

#include "common.hpp"
#include "radreg/report/report.hpp"

namespace radreg::cli {

void addBoundOptions(CLI::App& cmd, BoundArgs& a) {
  cmd.add_option("scenario", a.scenario, "Scenario file (.yaml or .json)")->required();
  cmd.add_flag("--json", a.json, "Print JSON on stdout");
}

void runBound(const BoundArgs& a) {
  const sim::Scenario sc = loadScenarioWatched(a.scenario);
  const auto b = sim::computeBounds(sc, AdditivePolarBias{});
  if (a.json)
    std::cout << report::boundJson(sc, b).dump(2) << "\n";
  else
    std::cout << report::boundText(sc, b);
}

}  // namespace radreg::cli
