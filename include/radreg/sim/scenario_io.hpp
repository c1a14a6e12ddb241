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

/// Loads a sites file: a `radars:` list with a scenario's radar keys (id, position_m, sigma,
/// optional prior_sigma, reference, period_s, ...); `name`, `period_s`, `duration_s` and
/// `targets` are optional, so every scenario file is a sites file (its biases and targets are
/// then not used). The result has the radars and no targets (unless the file has some).
Scenario loadSites(const std::string& path);
Scenario parseSites(const std::string& text, const std::string& source);

/// The scenario as YAML in the file schema (angles in degrees), loadable by loadScenario.
std::string toYaml(const Scenario& scenario);

}  // namespace radreg::sim
