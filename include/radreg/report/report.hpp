// The documents of radreg's results, as the CLI prints them and the Python module returns them:
// JSON documents and plain-words summaries.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "radreg/pipeline/pipeline.hpp"
#include "radreg/sim/monte_carlo.hpp"

namespace radreg::report {

/// The `radreg run --json` document.
nlohmann::ordered_json runJson(const sim::MonteCarloSummary& summary);
/// The `radreg bound --json` document.
nlohmann::ordered_json boundJson(const sim::Scenario& scenario, const sim::Bounds& bounds);

/// The scenario's true biases at t = 0, per radar in file units, with the components a
/// register document shows: {"scenario", "radars": [{"id", "bias": {"range_m", ...}}]}.
nlohmann::ordered_json truthJson(const sim::Scenario& scenario);
/// The scenario's geometry for the map figure: radars, coverage, sampled target tracks.
nlohmann::ordered_json geometryJson(const sim::Scenario& scenario);

/// The `radreg register --json` document: each radar's estimate, sigma, applied and observable
/// components (file units), and what became of every report.
nlohmann::ordered_json registerJson(const pipeline::Pipeline& pipeline, const BiasEstimate& e,
                                    const pipeline::NetworkDiagnostics& diagnostics);
/// register's geometry.json for the map: the sites, and `plots` (a sample of the reports) at
/// their compensated ENU positions.
nlohmann::ordered_json registerGeometryJson(const pipeline::Pipeline& pipeline,
                                            const BiasEstimate& e,
                                            const std::vector<Report>& plots);
/// The same in plain words.
std::string registerText(const pipeline::Pipeline& pipeline, const BiasEstimate& e,
                         const pipeline::NetworkDiagnostics& diagnostics);

/// What was estimated and how good it is, in plain words.
/// The RMS over runs of each bias component's error / noise sigma after every scan (a row per
/// scan, empty where no run was observable yet): run's and campaign's timeseries.csv.
std::string timeSeriesCsv(const sim::MonteCarloSummary& summary);
std::string runText(const sim::Scenario& scenario, const sim::MonteCarloSummary& summary);
std::string boundText(const sim::Scenario& scenario, const sim::Bounds& bounds);

}  // namespace radreg::report
