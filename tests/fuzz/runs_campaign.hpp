// The campaign fuzz_runs unpacks into (and its seeds were packed from): two small studies, one
// through the association front end, time series on.
#pragma once

#include <vector>

#include "radreg/sim/campaign.hpp"
#include "radreg/sim/scenario_io.hpp"

namespace radreg::fuzz {

inline sim::Campaign runsCampaign() {
  const char* kScenario = R"(name: fuzz-runs
period_s: 4
duration_s: 40
seed: 3
radars:
  - {id: A, position_m: [0, 0, 0], sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}}
  - id: B
    position_m: [5000, 0, 0]
    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}
    bias: {range_m: 50, azimuth_deg: -0.3, elevation_deg: 0.3}
targets:
  - {id: T1, position_m: [40000, 30000, 8000], speed_kmh: 800, course_deg: 270}
  - {id: T2, position_m: [-20000, 50000, 4000], speed_kmh: 500, course_deg: 120}
)";
  const sim::Scenario sc = sim::parseScenario(kScenario, "fuzz");
  std::vector<sim::MonteCarloStudy> studies;
  sim::MonteCarloOptions o;
  o.runs = 3;
  o.threads = 1;
  studies.emplace_back(sc, o);
  o.association.mode = association::AssociationMode::kEstimated;
  o.runs = 2;
  studies.emplace_back(sc, o);
  return sim::Campaign(std::move(studies));
}

}  // namespace radreg::fuzz
