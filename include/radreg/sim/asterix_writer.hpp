// A simulated run as an ASTERIX recording (`radreg simulate --asterix`): every radar report as
// a CAT048 plot with the 3-D height the radar would compute from it, real targets with a Mode S
// address; the cooperative targets' own positions as CAT021 ADS-B reports.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "radreg/pipeline/pipeline.hpp"
#include "radreg/sim/scenario.hpp"

namespace radreg::sim {

/// Target k's Mode S address in simulated recordings.
inline constexpr std::uint32_t kFirstAddress = 0x3C0000;

struct AsterixRun {
  std::vector<std::uint8_t> bytes;
  std::int64_t plots = 0, adsb = 0;
};

/// `scans` are the radars' reports (labels: target indices, or none), `references` the
/// cooperative targets' positions at their times. Throws InputError naming the radar without
/// sac_sic, or ("references") for ADS-B of a scenario not on WGS-84.
AsterixRun asterixRecording(const Scenario& scenario, const std::vector<pipeline::RadarScan>& scans,
                            const std::vector<pipeline::TimedReference>& references);

/// The cooperative targets' own position reports of run `seed`, at the scenario's scan times.
std::vector<pipeline::TimedReference> simulatedReferences(const Scenario& scenario,
                                                          const BiasModel& model,
                                                          std::uint64_t seed);

}  // namespace radreg::sim
