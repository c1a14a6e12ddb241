#include "radreg/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "radreg/association/front_end.hpp"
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
  run.paths = scenario.drawPaths(rng);
  const std::vector<TargetPath>& paths = run.paths;
  const std::optional<pipeline::GeodeticFrame> frame = scenario.frame();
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
        // Stamped scan.time_s, measured time_offset_s before (eq. 4c).
        const Vec3 p = paths[t].positionAt(scan.time_s - bias[kTimeOffset]);
        // Draws are made for every (radar, target) in a fixed order, detected or not, so that
        // the data of one radar do not depend on another's coverage. A radar that always
        // detects draws no detection number, which keeps the stream of the scenarios that
        // predate detection probabilities unchanged.
        const double u = radar.detection_probability < 1.0 ? uniform(rng) : 0.0;
        Vec3 noise;
        for (int c = 0; c < kPolarDim; ++c) noise[c] = radar.sigma[c] * normal(rng);
        const Vec3 polar_true = radar.truePolar(p);
        const bool covered = polar_true[kRange] <= radar.max_range_m &&
                             polar_true[kElevation] >= radar.min_elevation;  // as covers()
        if (!covered || u >= radar.detection_probability) continue;
        const Vec3 m =
            radar.measures == Measures::kRangeAzimuthElevation
                ? polar_true
                : radar.trueMeasurement(p, frame ? &*frame : nullptr, scenario.atmosphere);
        Vec3 y = model.distort(m, bias) + noise;
        y[kAzimuth] = wrapAngle(y[kAzimuth]);
        // A radar reports nothing beyond its instrumented range (RadarSite::max_range_m).
        if (y[kRange] > radar.max_range_m) continue;
        scan.reports.push_back({static_cast<RadarIndex>(r), static_cast<std::uint64_t>(t), y});
        truth.positions.push_back(p);
      }
    }
    for (std::size_t t = 0; t < scenario.targets.size(); ++t) {
      const double s = scenario.targets[t].reference_sigma_m;
      if (!(s > 0.0)) continue;
      const Vec3 p = paths[t].positionAt(scan.time_s);
      const Vec3 n(normal(rng), normal(rng), normal(rng));
      scan.references.push_back({static_cast<std::uint64_t>(t), p + s * n, s});
    }
  }
  return run;
}

std::vector<TargetPath> radarScanPaths(const Scenario& scenario, std::uint64_t seed) {
  std::mt19937_64 motion(runSeed(seed, 0x5EED0F9A7B5ULL));
  return scenario.drawPaths(motion);
}

std::vector<SimulatedScan> simulateRadarScans(const Scenario& scenario, const BiasModel& model,
                                              std::uint64_t seed) {
  std::vector<SimulatedScan> out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<TargetPath> paths = radarScanPaths(scenario, seed);
  const std::optional<pipeline::GeodeticFrame> frame = scenario.frame();
  const std::vector<RadarSite> sites = scenario.sites();
  for (std::size_t r = 0; r < scenario.radars.size(); ++r) {
    const RadarSpec& radar = scenario.radars[r];
    std::mt19937_64 rng(runSeed(seed, 1000003ULL * (r + 1)));
    std::normal_distribution<double> normal(0.0, 1.0);
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    std::poisson_distribution<int> clutter(radar.clutter_per_scan > 0.0 ? radar.clutter_per_scan
                                                                        : 1.0);
    for (double t : scenario.radarScanTimes(r)) {
      SimulatedScan scan;
      scan.time_s = t;
      scan.radar = static_cast<RadarIndex>(r);
      const BiasVec bias = radar.biasAt(t);
      for (std::size_t k = 0; k < scenario.targets.size(); ++k) {
        const Vec3 p = paths[k].positionAt(t - bias[kTimeOffset]);  // eq. 4c
        const double u = uniform(rng);
        Vec3 noise;
        for (int c = 0; c < kPolarDim; ++c) noise[c] = radar.sigma[c] * normal(rng);
        if (!radar.covers(p) || u >= radar.detection_probability) continue;
        Vec3 y =
            model.distort(radar.trueMeasurement(p, frame ? &*frame : nullptr, scenario.atmosphere),
                          bias) +
            noise;
        y[kAzimuth] = wrapAngle(y[kAzimuth]);
        if (y[kRange] > radar.max_range_m) continue;  // beyond its instrumented range
        scan.reports.push_back({static_cast<RadarIndex>(r), 0, y});
        scan.labels.push_back(k);
        scan.positions.push_back(p);
      }
      // Clutter: uniform over the coverage disc in ground range and azimuth, elevation
      // uniform from the lowest angle up to 10 degrees above it.
      const int n_false = radar.clutter_per_scan > 0.0 ? clutter(rng) : 0;
      for (int i = 0; i < n_false; ++i) {
        const double rho = radar.max_range_m * std::sqrt(uniform(rng));
        const double az = 2.0 * kPi * uniform(rng) - kPi;
        const double el0 = std::max(radar.min_elevation, 0.0);
        const double el = el0 + (10.0 * kPi / 180.0) * uniform(rng);
        Vec3 m(rho, az, el);
        if (radar.measures == Measures::kRangeAzimuthHeight)
          m = polarFromLocal(sites[r], enuFromPolar(m));
        scan.reports.push_back({static_cast<RadarIndex>(r), 0, m});
        scan.labels.push_back(association::kNoLabel);
        scan.positions.push_back(Vec3::Constant(nan));
      }
      if (radar.silentAt(t)) continue;  // drawn anyway: the stream does not depend on outages
      out.push_back(std::move(scan));
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const SimulatedScan& a, const SimulatedScan& b) {
    return a.time_s != b.time_s ? a.time_s < b.time_s : a.radar < b.radar;
  });
  return out;
}

}  // namespace radreg::sim
