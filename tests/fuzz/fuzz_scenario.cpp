// libFuzzer target: the scenario and sites parser (YAML and JSON) and the validation behind it. Bad
// input must end in InputError and nothing else; a scenario that is accepted must write out as YAML
// that is accepted again.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "radreg/engine/error.hpp"
#include "radreg/pipeline/sites.hpp"
#include "radreg/sim/scenario_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {  // the same text as a sites file (name, times and targets optional)
    (void)radreg::pipeline::parseSites(text, "fuzz");
  } catch (const radreg::InputError&) {
  }
  radreg::sim::Scenario sc;
  try {
    sc = radreg::sim::parseScenario(text, "fuzz");
  } catch (const radreg::InputError&) {
    return 0;
  }
  (void)sc.numScans();
  (void)sc.maxScansPerRadar();
  const std::string yaml = radreg::sim::toYaml(sc);
  try {
    (void)radreg::sim::parseScenario(yaml, "fuzz (written back)");
  } catch (const radreg::InputError& e) {
    std::fprintf(stderr, "an accepted scenario was refused once written back: %s\n%s\n", e.what(),
                 yaml.c_str());
    std::abort();
  }
  return 0;
}
