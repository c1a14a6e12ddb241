// A generator of plots each stamped at its own time, written apart from sim/: radars turning
// at their own periods and phases, aircraft on straight lines, each plot's position taken at
// the time the beam passed it. Shared by tests/plot_times_acceptance_test.cpp and
// bench/intake_bench.cpp.
#pragma once

#include <algorithm>
#include <cmath>
#include <optional>
#include <random>
#include <vector>

#include <Eigen/Core>

namespace plot_times {

constexpr double kPiHere = 3.14159265358979323846;
constexpr double kDeg = kPiHere / 180.0;

struct Radar {
  const char* id;
  Eigen::Vector3d site, sigma, bias;  // m; m, rad, rad
  double period_s, phase_s;           // one turn; the first pass through north
};

inline const std::vector<Radar> kRadars = {{"A",
                                            {-30000.0, 0.0, 0.0},
                                            {50.0, 0.1 * kDeg, 0.1 * kDeg},
                                            {-30.0, 0.1 * kDeg, -0.05 * kDeg},
                                            4.0,
                                            0.3},
                                           {"B",
                                            {30000.0, 0.0, 0.0},
                                            {40.0, 0.12 * kDeg, 0.08 * kDeg},
                                            {50.0, -0.3 * kDeg, 0.3 * kDeg},
                                            5.0,
                                            1.7},
                                           {"C",
                                            {0.0, 40000.0, 0.0},
                                            {60.0, 0.1 * kDeg, 0.1 * kDeg},
                                            {20.0, 0.2 * kDeg, -0.1 * kDeg},
                                            4.8,
                                            2.9}};

struct Aircraft {
  Eigen::Vector3d p0, v;
  Eigen::Vector3d at(double t) const { return p0 + t * v; }
};

struct Plot {
  double time_s;
  int radar, aircraft;
  Eigen::Vector3d truth;     // the aircraft's position at time_s
  Eigen::Vector3d measured;  // range m, azimuth rad, elevation rad
};

// Range, azimuth from North clockwise in [0, 2 pi), elevation: written out here.
inline Eigen::Vector3d polarOf(const Eigen::Vector3d& d) {
  double az = std::atan2(d.x(), d.y());
  if (az < 0.0) az += 2.0 * kPiHere;
  return {d.norm(), az, std::atan2(d.z(), std::hypot(d.x(), d.y()))};
}

inline std::vector<Aircraft> drawAircraft(std::mt19937_64& rng, int count = 12) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Aircraft> out(static_cast<std::size_t>(count));
  for (Aircraft& a : out) {
    const double r = 20000.0 + 60000.0 * u(rng), b = 2.0 * kPiHere * u(rng);
    a.p0 = {r * std::sin(b), r * std::cos(b), 2000.0 + 9000.0 * u(rng)};
    const double speed = 100.0 + 150.0 * u(rng), course = 2.0 * kPiHere * u(rng);
    a.v = {speed * std::sin(course), speed * std::cos(course), 0.0};
  }
  return out;
}

// The time in [t0, t0 + period) at which the beam, at north at t0, points at the aircraft: the
// fixed point of t = t0 + azimuth(t) / 2 pi x period. None when it does not settle (an aircraft
// crossing north as the beam does, seen in one turn or the next): that plot is left out.
inline std::optional<double> beamTime(const Radar& radar, const Aircraft& a, double t0) {
  double t = t0;
  for (int i = 0; i < 30; ++i) {
    const double next = t0 + polarOf(a.at(t) - radar.site)[1] / (2.0 * kPiHere) * radar.period_s;
    if (std::abs(next - t) < 1e-9) return next;
    t = next;
  }
  return std::nullopt;
}

/// Every radar's plots over `duration_s`, each detected with probability `detection`, in time
/// order.
inline std::vector<Plot> generate(const std::vector<Aircraft>& aircraft, std::mt19937_64& rng,
                                  double duration_s, double detection) {
  std::normal_distribution<double> n;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Plot> plots;
  for (int r = 0; r < static_cast<int>(kRadars.size()); ++r) {
    const Radar& radar = kRadars[static_cast<std::size_t>(r)];
    for (double t0 = radar.phase_s; t0 < duration_s; t0 += radar.period_s)
      for (int k = 0; k < static_cast<int>(aircraft.size()); ++k) {
        const std::optional<double> t = beamTime(radar, aircraft[static_cast<std::size_t>(k)], t0);
        const bool detected = u(rng) < detection;
        if (!t || !detected) continue;
        Plot p{*t, r, k, aircraft[static_cast<std::size_t>(k)].at(*t), {}};
        p.measured = polarOf(p.truth - radar.site) + radar.bias;
        for (int c = 0; c < 3; ++c) p.measured[c] += radar.sigma[c] * n(rng);
        plots.push_back(p);
      }
  }
  std::sort(plots.begin(), plots.end(),
            [](const Plot& a, const Plot& b) { return a.time_s < b.time_s; });
  return plots;
}

}  // namespace plot_times
