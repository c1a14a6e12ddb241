#include "radreg/sim/simulator.hpp"

#include "radreg/engine/geometry.hpp"

namespace radreg::sim {

std::uint64_t runSeed(std::uint64_t seed, std::uint64_t run) {
  auto mix = [](std::uint64_t z) {
    z += 0x9E3779B97F4A7C15ULL;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  };
  return mix(mix(seed) ^ (run + 0x632BE59BD9B4E019ULL));
}

SimulatedRun simulateRun(const Scenario& scenario, const BiasModel& model, std::mt19937_64& rng) {
  SimulatedRun run;
  const int scans = scenario.numScans();
  run.scans.resize(static_cast<std::size_t>(scans));
  run.truth.resize(static_cast<std::size_t>(scans));
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const std::size_t per_scan = scenario.radars.size() * scenario.targets.size();
  for (int k = 0; k < scans; ++k) {
    Scan& scan = run.scans[static_cast<std::size_t>(k)];
    ScanTruth& truth = run.truth[static_cast<std::size_t>(k)];
    scan.time_s = scenario.scanTime(k);
    scan.reports.reserve(per_scan);
    truth.positions.reserve(per_scan);
    for (std::size_t r = 0; r < scenario.radars.size(); ++r) {
      const RadarSpec& radar = scenario.radars[r];
      const BiasVec bias = radar.biasAt(scan.time_s);
      for (std::size_t t = 0; t < scenario.targets.size(); ++t) {
        const Vec3 p = scenario.targets[t].positionAt(scan.time_s);
        // Draws are made for every (radar, target) in a fixed order, detected or not, so that
        // the data of one radar do not depend on another's coverage. A radar that always
        // detects draws no detection number, which keeps the stream of the scenarios that
        // predate detection probabilities unchanged.
        const double u = radar.detection_probability < 1.0 ? uniform(rng) : 0.0;
        Vec3 noise;
        for (int c = 0; c < kPolarDim; ++c) noise[c] = radar.sigma[c] * normal(rng);
        const Vec3 polar_true = polarFromEnu(p - radar.truePosition());
        const bool covered = polar_true[kRange] <= radar.max_range_m &&
                             polar_true[kElevation] >= radar.min_elevation;  // as covers()
        if (!covered || u >= radar.detection_probability) continue;
        Vec3 y = model.distort(polar_true, bias) + noise;
        y[kAzimuth] = wrapAngle(y[kAzimuth]);
        scan.reports.push_back({static_cast<RadarIndex>(r), static_cast<std::uint64_t>(t), y});
        truth.positions.push_back(p);
      }
    }
    for (std::size_t t = 0; t < scenario.targets.size(); ++t) {
      const double s = scenario.targets[t].reference_sigma_m;
      if (!(s > 0.0)) continue;
      const Vec3 p = scenario.targets[t].positionAt(scan.time_s);
      const Vec3 n(normal(rng), normal(rng), normal(rng));
      scan.references.push_back({static_cast<std::uint64_t>(t), p + s * n, s});
    }
  }
  return run;
}

}  // namespace radreg::sim
