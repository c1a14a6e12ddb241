// Scenario files: YAML, or JSON (the same keys). Units are in the key names; unknown keys,
// missing fields and bad values are errors that name the file, the field and the value.
#pragma once

#include <string>

#include "radreg/sim/scenario.hpp"

namespace radreg::sim {

/// Loads and validates a scenario file (.yaml, .yml or .json). Throws InputError whose
/// message starts with "<path>:<line>: <field>: ".
Scenario loadScenario(const std::string& path);

/// Parses and validates scenario text; `source` names it in error messages.
Scenario parseScenario(const std::string& text, const std::string& source);

// Sites files (the radars alone; every scenario file is one) are read by pipeline::loadSites
// (radreg/pipeline/sites.hpp).

/// The scenario as YAML in the file schema (angles in degrees), loadable by loadScenario.
std::string toYaml(const Scenario& scenario);

}  // namespace radreg::sim
