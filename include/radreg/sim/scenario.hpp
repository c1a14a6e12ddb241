// A simulated network scenario: radars with noise and constant biases, targets at constant
// velocity. Angles are held in radians; files give them in degrees (see scenario_io.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "radreg/engine/bounds.hpp"
#include "radreg/engine/motion.hpp"
#include "radreg/engine/network.hpp"
#include "radreg/engine/prior.hpp"
#include "radreg/pipeline/asterix_source.hpp"
#include "radreg/pipeline/geodesy.hpp"
#include "radreg/pipeline/sites.hpp"

namespace radreg::sim {

/// The sizes and values a scenario and a study may ask for (docs/formats.md, "Limits"). Beyond the
/// sizes a run would allocate gigabytes or run for days; beyond the values no aircraft or
/// radar is meant. Both are refused as bad input.
struct Limits {
  static constexpr std::size_t kMaxScenarioBytes = pipeline::kMaxDocumentBytes;  ///< A file.
  static constexpr double kMaxScansPerRadar = 1e5;       ///< duration_s / period_s, every radar.
  static constexpr double kMaxClutterPerScan = 1e5;      ///< A radar's Poisson mean.
  static constexpr double kMaxReportsPerScan = 1e6;      ///< Targets + clutter, one radar's scan.
  static constexpr double kMaxRadarTargetPairs = 1e7;    ///< radars x targets.
  static constexpr int kMaxRuns = 100000;                ///< Monte Carlo runs of one study.
  static constexpr double kMaxRunScans = 1e7;            ///< runs x scans of the busiest radar.
  static constexpr double kMaxSpeedMps = 3400.0;         ///< About Mach 10 (12,240 km/h).
  static constexpr double kMaxAccelerationMps2 = 100.0;  ///< About 10 g, random or in a turn.
  static constexpr double kMaxCoordinateM = pipeline::kMaxCoordinateM;  ///< |x|, |y|, |z|.
  static constexpr int kMaxThreads = 1024;
};
inline constexpr std::size_t kMaxScenarioBytes = Limits::kMaxScenarioBytes;

/// A change of a radar's true bias at a time (a fault to be detected).
struct BiasChange {
  double time_s = 0.0;
  BiasVec bias = BiasVec::Zero();  ///< The bias from time_s on.
};

/// A simulated radar: the site a registration is told of, and the truth the simulator draws
/// its reports from.
struct RadarSpec : pipeline::SiteSpec {
  BiasVec bias = BiasVec::Zero();   ///< The same components and units as the sigma.
  double min_elevation = -kPi / 2;  ///< rad
  double detection_probability = 1.0;
  Vec3 survey_error = Vec3::Zero();  ///< True position = position + survey_error (a fault).
  std::optional<BiasChange> bias_change;
  /// A bias that drifts: added at this rate (m/s, rad/s, rad/s) from t = 0 on.
  BiasVec bias_drift = BiasVec::Zero();
  /// Own scan period and phase, s: scans at phase_s + k * period_s (k = 0, 1, ...) inside the
  /// run. Unset: the scenario's period, with scans at (k + 1) * period.
  std::optional<double> period_s, phase_s;
  double clutter_per_scan = 0.0;  ///< Poisson mean of false reports per scan, in coverage.
  /// Windows [from, to) s in which the radar sends nothing (an outage).
  std::vector<std::pair<double, double>> silent;
  bool silentAt(double t_s) const {
    for (const auto& [a, b] : silent)
      if (t_s >= a && t_s < b) return true;
    return false;
  }

  Vec3 truePosition() const { return position + survey_error; }
  /// Where the radar truly sees the common-frame point `p` (range, azimuth, elevation).
  Vec3 truePolar(const Vec3& p) const;
  /// What it measures of `p` without bias or noise: truePolar, with the height in place of the
  /// elevation for a radar that measures height (the point's ellipsoidal height in `frame`,
  /// exactly; its z without a frame).
  /// A 2-D radar's is the pressure altitude of that height in `atmosphere` (eq. 41).
  Vec3 trueMeasurement(const Vec3& p, const pipeline::GeodeticFrame* frame,
                       const Atmosphere& atmosphere = {}) const;
  BiasVec biasAt(double t_s) const {
    const BiasVec base = bias_change && t_s >= bias_change->time_s ? bias_change->bias : bias;
    return bias_drift == BiasVec::Zero() ? base : BiasVec(base + t_s * bias_drift);
  }
  /// Whether a target at `p` is inside the coverage (true geometry).
  bool covers(const Vec3& p) const;
};

/// A coordinated horizontal turn: the course changes at `rate` (rad/s, > 0 to the right, i.e.
/// clockwise seen from above) over [from_s, to_s); speed and climb rate are kept.
struct Turn {
  double from_s = 0.0;
  double to_s = 0.0;
  double rate = 0.0;
};

/// Level flight along a geodesic of the WGS-84 ellipsoid (a great circle) at constant speed
/// and ellipsoidal height.
struct GreatCircle {
  pipeline::Geodetic start;
  double course_deg = 0.0;  ///< Initial course, from north, clockwise.
  double speed_mps = 0.0;   ///< The aircraft's own speed, at its height.
  std::shared_ptr<const pipeline::GeodeticFrame> frame;  ///< The scenario's common frame.
};

struct TargetSpec {
  std::string id;
  Vec3 position = Vec3::Zero();    ///< ENU at t = 0, m.
  Vec3 velocity = Vec3::Zero();    ///< ENU, m/s, at t = 0.
  double reference_sigma_m = 0.0;  ///< > 0: a cooperative target reporting its own position.
  std::vector<Turn> turns;         ///< Sorted, not overlapping.
  /// Horizontal random acceleration std, m/s^2 per axis, drawn afresh for every scenario period
  /// (discrete white-noise acceleration, docs/model.md eq. 16), different in every run. 0: none.
  double random_acceleration_mps2 = 0.0;
  /// Given by position_wgs84: the flight, which then sets `position` and `velocity` at t = 0
  /// (no turns, no random acceleration).
  std::optional<GreatCircle> great_circle;

  /// The nominal path (turns, no random acceleration) at t_s >= 0.
  Vec3 positionAt(double t_s) const {
    if (turns.empty() && !great_circle) return position + velocity * t_s;
    Vec3 p, v;
    nominalState(t_s, p, v);
    return p;
  }
  /// ... its velocity.
  Vec3 velocityAt(double t_s) const {
    if (turns.empty() && !great_circle) return velocity;
    Vec3 p, v;
    nominalState(t_s, p, v);
    return v;
  }
  void nominalState(double t_s, Vec3& p, Vec3& v) const;
  bool manoeuvres() const { return !turns.empty() || random_acceleration_mps2 > 0.0; }
  /// The process noise that matches this target's true motion: the random acceleration, and
  /// during each turn its centripetal acceleration (rate x horizontal speed).
  ProcessNoiseProfile processNoise() const;
};

/// One run's true path of a target: the nominal path plus the random-acceleration part, which
/// is a discrete white-noise acceleration random walk on the scenario's period grid.
class TargetPath {
 public:
  /// Nominal path (no random part).
  explicit TargetPath(const TargetSpec& spec);
  /// With the random part drawn from `rng` up to `duration_s` on a grid of `period_s`.
  TargetPath(const TargetSpec& spec, double period_s, double duration_s, std::mt19937_64& rng);
  Vec3 positionAt(double t_s) const;
  Vec3 velocityAt(double t_s) const;

 private:
  const TargetSpec* spec_;
  double period_s_ = 0.0;
  std::vector<Vec3> dp_, dv_, a_;  // random part's knots at k * period, and the acceleration after
  // The knot at or before t_s, and the time since it.
  std::size_t knot(double t_s, double& since_s) const;
};

struct Scenario {
  std::string name;
  double period_s = 4.0;  ///< Scans at k * period_s, k = 1 .. numScans().
  double duration_s = 600.0;
  std::uint64_t seed = 1;
  std::vector<RadarSpec> radars;
  std::vector<TargetSpec> targets;
  /// With radars on WGS-84 sites: the origin of the common frame (the tangent frame there;
  /// default the first radar's site). Targets' position_m are in that frame.
  std::optional<pipeline::Geodetic> origin_wgs84;
  /// The atmosphere the 2-D radars' flight levels are measured in (the truth; default the
  /// ISA), and whether the registration is told it (`atmosphere: {..., known}`); untold, it is
  /// estimated beside the biases (docs/model.md sec. 22).
  Atmosphere atmosphere;
  bool atmosphere_known = true;

  int numScans() const;
  /// Radar r's scan times inside the run.
  std::vector<double> radarScanTimes(std::size_t r) const;
  /// Every radar scans at the common times without clutter or outages: the simulator's
  /// scans carry truth association directly.
  bool synchronous() const;
  double scanTime(int k) const { return (k + 1) * period_s; }  ///< k = 0 .. numScans() - 1
  /// What the registration is told: the radars, and the atmosphere block when the atmosphere
  /// is not known.
  std::vector<RadarSite> sites() const;
  /// sites() with the 2-D radars in the true atmosphere: what they really measure in (bounds).
  std::vector<RadarSite> trueSites() const;
  /// The common frame when the radars are on WGS-84 (origin_wgs84, or the first radar's
  /// site), else empty (one flat frame).
  std::optional<pipeline::GeodeticFrame> frame() const;
  /// All radars' true biases (at the end of the run), radar-major like BiasInformation.
  /// The biases at the end of the run (after any bias_change), what a run's estimate is
  /// scored against.
  VecX trueBias() const;
  /// Priors and references for the network estimator.
  std::vector<RadarPrior> priors() const;
  /// Any prior, reference radar, cooperative target or component that is not estimated.
  bool hasGauge() const;
  /// Every true observation on the nominal paths, for the bounds, with each target's matched
  /// process noise.
  std::vector<TruthTrack> truthTracks() const;
  /// The same on one run's true paths (one per target).
  std::vector<TruthTrack> truthTracks(const std::vector<TargetPath>& paths) const;
  bool manoeuvres() const;  ///< Any target turns or accelerates at random.
  /// Any target accelerates at random: each run's paths, and so its bound, are its own.
  bool randomPaths() const;
  /// The process noise that matches every target's true motion, by report label (target index),
  /// times `scale`; targets flying straight lines are left out (zero).
  ProcessNoiseOptions matchedProcessNoise(double scale = 1.0) const;
  /// Each target's path in one run: random parts drawn from `rng` (nothing is drawn when no
  /// target accelerates at random).
  std::vector<TargetPath> drawPaths(std::mt19937_64& rng) const;
  /// Throws InputError naming the field and the value: sizes within Limits, physically
  /// meaningful values, something left to estimate.
  void validate(bool require_targets = true) const;
  /// Scans of the radar that scans most often (what `runs x scans` is counted in).
  double maxScansPerRadar() const;
};

}  // namespace radreg::sim
