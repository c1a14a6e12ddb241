// A simulated network scenario: radars with noise and constant biases, targets at constant
// velocity. Angles are held in radians; files give them in degrees (see scenario_io.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "radreg/engine/bounds.hpp"
#include "radreg/engine/network.hpp"

namespace radreg::sim {

struct RadarSpec {
  std::string id;
  Vec3 position = Vec3::Zero();    ///< ENU, m.
  Vec3 sigma = Vec3::Ones();       ///< range m, azimuth rad, elevation rad.
  BiasVec bias = BiasVec::Zero();  ///< range m, azimuth rad, elevation rad.
};

struct TargetSpec {
  std::string id;
  Vec3 position = Vec3::Zero();  ///< ENU at t = 0, m.
  Vec3 velocity = Vec3::Zero();  ///< ENU, m/s.
  Vec3 positionAt(double t_s) const { return position + velocity * t_s; }
};

struct Scenario {
  std::string name;
  double period_s = 4.0;  ///< Scans at k * period_s, k = 1 .. numScans().
  double duration_s = 600.0;
  std::uint64_t seed = 1;
  std::vector<RadarSpec> radars;
  std::vector<TargetSpec> targets;

  int numScans() const;
  double scanTime(int k) const { return (k + 1) * period_s; }  ///< k = 0 .. numScans() - 1
  std::vector<RadarSite> sites() const;
  /// All radars' true biases, radar-major like BiasInformation.
  VecX trueBias() const;
  /// Every true observation, for the bounds.
  std::vector<TruthTrack> truthTracks() const;
  /// Throws InputError naming the field and the value.
  void validate() const;
};

}  // namespace radreg::sim
