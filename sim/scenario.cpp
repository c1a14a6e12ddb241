#include "radreg/sim/scenario.hpp"

#include <cmath>
#include <set>
#include <sstream>
#include <unordered_set>

#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/engine/information.hpp"

namespace radreg::sim {

int Scenario::numScans() const {
  // A small tolerance so that 600 / 4 gives 150 scans despite rounding.
  return static_cast<int>(std::floor(duration_s / period_s + 1e-9));
}

std::vector<RadarSite> Scenario::sites() const {
  std::vector<RadarSite> out;
  out.reserve(radars.size());
  for (const RadarSpec& r : radars) out.push_back(r.site());
  pipeline::completeAtmosphere(out, atmosphere_known ? std::optional(atmosphere) : std::nullopt);
  return out;
}

std::vector<RadarSite> Scenario::trueSites() const {
  std::vector<RadarSite> out = sites();
  for (RadarSite& s : out)
    if (s.flight_level) s.atmosphere = atmosphere;
  return out;
}

Vec3 RadarSpec::truePolar(const Vec3& p) const {
  const Vec3 local = axes.transpose() * (p - truePosition());
  if (refraction_k == 1.0) return polarFromEnu(local);
  RadarSite bent;  // its rays over the effective earth (docs/model.md eq. 29)
  bent.datum = datum;
  bent.refraction_k = refraction_k;
  return polarFromLocal(bent, local);
}

Vec3 RadarSpec::trueMeasurement(const Vec3& p, const pipeline::GeodeticFrame* frame,
                                const Atmosphere& atmosphere) const {
  Vec3 m = truePolar(p);
  if (measures == Measures::kRangeAzimuthHeight)
    m[kHeight] = frame ? frame->geodetic(p).height_m : p[kUp];
  if (flight_level) m[kHeight] = pressureAltitudeOfHeight(atmosphere, m[kHeight]);
  return m;
}

std::optional<pipeline::GeodeticFrame> Scenario::frame() const {
  if (radars.empty() || !radars[0].wgs84) return std::nullopt;
  return pipeline::GeodeticFrame(origin_wgs84 ? *origin_wgs84 : *radars[0].wgs84);
}

bool RadarSpec::covers(const Vec3& p) const {
  const Vec3 polar = truePolar(p);
  return polar[kRange] <= max_range_m && polar[kElevation] >= min_elevation;
}

VecX Scenario::trueBias() const {
  // The atmosphere block's truth is the atmosphere's departure from the ISA.
  const bool block = atmosphereIndex(sites()) >= 0;
  VecX b = VecX::Zero(kBiasDim * static_cast<int>(radars.size() + (block ? 1 : 0)));
  if (block) {
    const int o = biasOffset(static_cast<RadarIndex>(radars.size()));
    b[o + kQnhSlot] = atmosphere.qnh_hpa - kIsaPressureHpa;
    b[o + kTemperatureSlot] = atmosphere.temperature_offset_k;
  }
  for (std::size_t i = 0; i < radars.size(); ++i)
    b.segment<kBiasDim>(biasOffset(static_cast<RadarIndex>(i))) =
        (radars[i].bias_change ? radars[i].bias_change->bias : radars[i].bias) +
        duration_s * radars[i].bias_drift;
  return b;
}

std::vector<RadarPrior> Scenario::priors() const {
  std::vector<RadarPrior> out;
  out.reserve(radars.size());
  for (const RadarSpec& r : radars) out.push_back(r.prior());
  if (atmosphereIndex(sites()) >= 0) out.push_back(pipeline::atmospherePrior());
  return out;
}

bool Scenario::hasGauge() const {
  for (const RadarSpec& r : radars) {
    if (r.reference || r.prior_sigma) return true;
    for (int k = 0; k < kPolarDim; ++k)  // an offset known to be zero (a gain fixes no frame)
      if (!r.estimate[static_cast<std::size_t>(k)]) return true;
  }
  for (const TargetSpec& t : targets)
    if (t.reference_sigma_m > 0.0) return true;
  return false;
}

std::vector<TruthTrack> Scenario::truthTracks() const {
  std::vector<TargetPath> nominal;
  nominal.reserve(targets.size());
  for (const TargetSpec& t : targets) nominal.emplace_back(t);
  return truthTracks(nominal);
}

std::vector<TruthTrack> Scenario::truthTracks(const std::vector<TargetPath>& paths) const {
  std::vector<TruthTrack> tracks(targets.size());
  const std::vector<RadarSite> site_list = trueSites();
  const int scans = numScans();
  for (std::size_t t = 0; t < targets.size(); ++t) {
    tracks[t].samples.reserve(static_cast<std::size_t>(scans) * radars.size());
    for (int k = 0; k < scans; ++k) {
      const double time = scanTime(k);
      const Vec3 p = paths[t].positionAt(time);
      const Vec3 v = paths[t].velocityAt(time);
      // The expected information: a radar that detects with probability Pd carries Pd times
      // the information of one that always does.
      for (std::size_t r = 0; r < radars.size(); ++r)
        // The estimators reject reports outside the model's geometry (checkPolar); so does the
        // bound, on the true position.
        if (radars[r].covers(p) && checkPolar(static_cast<RadarIndex>(r),
                                              radars[r].measures == Measures::kRangeAzimuthElevation
                                                  ? radars[r].truePolar(p)
                                                  : polarFromCommon(site_list[r], p),
                                              site_list) == ReportFault::kNone)
          tracks[t].samples.push_back({static_cast<RadarIndex>(r), time, p,
                                       radars[r].detection_probability, 0.0, v,
                                       radars[r].biasAt(time)[kTimeOffset]});
      if (targets[t].reference_sigma_m > 0.0)
        tracks[t].samples.push_back({kReferenceSample, time, p, 1.0, targets[t].reference_sigma_m});
    }
    tracks[t].process_noise = targets[t].processNoise();
  }
  return tracks;
}

bool Scenario::manoeuvres() const {
  for (const TargetSpec& t : targets)
    if (t.manoeuvres()) return true;
  return false;
}

bool Scenario::randomPaths() const {
  for (const TargetSpec& t : targets)
    if (t.random_acceleration_mps2 > 0.0) return true;
  return false;
}

ProcessNoiseOptions Scenario::matchedProcessNoise(double scale) const {
  ProcessNoiseOptions out;
  for (std::size_t t = 0; t < targets.size(); ++t) {
    if (!targets[t].manoeuvres()) continue;
    ProcessNoiseProfile p = targets[t].processNoise();
    p.base_mps2 *= scale;
    for (NoiseWindow& w : p.windows) w.sigma_mps2 *= scale;
    out.per_target.emplace(static_cast<std::uint64_t>(t), std::move(p));
  }
  return out;
}

std::vector<TargetPath> Scenario::drawPaths(std::mt19937_64& rng) const {
  std::vector<TargetPath> out;
  out.reserve(targets.size());
  const bool random = randomPaths();
  // A stream of its own, seeded by one draw, and only when needed: the report noise of
  // scenarios without random accelerations is the same as before they existed.
  std::mt19937_64 motion(random ? rng() : 0);
  for (const TargetSpec& t : targets) {
    if (t.random_acceleration_mps2 > 0.0)
      out.emplace_back(t, period_s, duration_s, motion);
    else
      out.emplace_back(t);
  }
  return out;
}

void TargetSpec::nominalState(double t_s, Vec3& p, Vec3& v) const {
  if (great_circle) {
    const GreatCircle& gc = *great_circle;
    // The speed is the aircraft's own at its height; the geodesic runs on the ellipsoid, shorter
    // by R / (R + h) (mean radius: the ellipsoid's own curvature changes this by < 1e-5).
    constexpr double kEarthRadius = 6371e3;
    double course = 0.0;
    const pipeline::Geodetic g = pipeline::travel(
        gc.start, gc.course_deg,
        gc.speed_mps * t_s * kEarthRadius / (kEarthRadius + gc.start.height_m), &course);
    p = gc.frame->position(g);
    v = gc.frame->axes(g) * Vec3(gc.speed_mps * std::sin(course * kDegToRad),
                                 gc.speed_mps * std::cos(course * kDegToRad), 0.0);
    return;
  }
  p = position;
  v = velocity;
  double now = 0.0;
  auto straight = [&](double until) {
    if (until <= now) return;
    p += v * (until - now);
    now = until;
  };
  // eq. 23: a horizontal turn at rate w turns the course angle; the position is the integral
  // of the rotating velocity, in closed form.
  auto turn = [&](double until, double w) {
    if (until <= now) return;
    const double tau = until - now;
    const double s = std::hypot(v[kEast], v[kNorth]);
    const double a0 = std::atan2(v[kNorth], v[kEast]);  // math angle from East
    const double a1 = a0 - w * tau;                     // clockwise = course increases
    if (std::abs(w * tau) < 1e-12 || s == 0.0) {
      p += v * tau;
    } else {
      p[kEast] += s / w * (std::sin(a0) - std::sin(a1));
      p[kNorth] += s / w * (std::cos(a1) - std::cos(a0));
      p[kUp] += v[kUp] * tau;
      v[kEast] = s * std::cos(a1);
      v[kNorth] = s * std::sin(a1);
    }
    now = until;
  };
  for (const Turn& tr : turns) {
    if (t_s <= tr.from_s) break;
    straight(tr.from_s);
    turn(std::min(t_s, tr.to_s), tr.rate);
  }
  straight(t_s);
}

ProcessNoiseProfile TargetSpec::processNoise() const {
  ProcessNoiseProfile out;
  out.base_mps2 = random_acceleration_mps2;
  // Level flight over the curved earth accelerates towards its centre by v^2 / R in the
  // common frame: a constant-velocity model drifts 1.8 km off in 600 s at 250 m/s.
  if (great_circle)
    out.base_mps2 = std::max(out.base_mps2, great_circle->speed_mps * great_circle->speed_mps /
                                                (6371e3 + great_circle->start.height_m));
  for (const Turn& tr : turns) {
    Vec3 p, v;
    nominalState(tr.from_s, p, v);
    out.windows.push_back(
        {tr.from_s, tr.to_s, std::abs(tr.rate) * std::hypot(v[kEast], v[kNorth])});
  }
  return out;
}

TargetPath::TargetPath(const TargetSpec& spec) : spec_(&spec) {}

TargetPath::TargetPath(const TargetSpec& spec, double period_s, double duration_s,
                       std::mt19937_64& rng)
    : spec_(&spec), period_s_(period_s) {
  // eq. 16: the acceleration is constant over each period, independent between periods.
  std::normal_distribution<double> normal(0.0, spec.random_acceleration_mps2);
  const int n = static_cast<int>(std::ceil(duration_s / period_s)) + 2;
  Vec3 dp = Vec3::Zero(), dv = Vec3::Zero();
  for (int k = 0; k < n; ++k) {
    const double ax = normal(rng), ay = normal(rng);
    const Vec3 a(ax, ay, 0.0);
    dp_.push_back(dp);
    dv_.push_back(dv);
    a_.push_back(a);
    dp += dv * period_s + 0.5 * a * period_s * period_s;
    dv += a * period_s;
  }
}

std::size_t TargetPath::knot(double t_s, double& since_s) const {
  const std::size_t k =
      std::min(a_.size() - 1, static_cast<std::size_t>(std::max(0.0, std::floor(t_s / period_s_))));
  since_s = t_s - static_cast<double>(k) * period_s_;
  return k;
}

Vec3 TargetPath::positionAt(double t_s) const {
  const Vec3 nominal = spec_->positionAt(t_s);
  if (a_.empty()) return nominal;
  double tau = 0.0;
  const std::size_t k = knot(t_s, tau);
  return nominal + dp_[k] + dv_[k] * tau + 0.5 * a_[k] * tau * tau;
}

Vec3 TargetPath::velocityAt(double t_s) const {
  const Vec3 nominal = spec_->velocityAt(t_s);
  if (a_.empty()) return nominal;
  double tau = 0.0;
  const std::size_t k = knot(t_s, tau);
  return nominal + dv_[k] + a_[k] * tau;
}

namespace {

[[noreturn]] void fail(const std::string& field, const std::string& what, double v) {
  std::ostringstream os;
  os << what << ", got " << v;
  throw InputError(field, os.str());
}

void checkScanCount(const std::string& field, double duration_s, double period_s) {
  // Before anything counts scans: duration / period must fit (and a cast of it is defined).
  if (duration_s / period_s > Limits::kMaxScansPerRadar) {
    std::ostringstream os;
    os << "asks for " << duration_s / period_s << " scans (duration_s / period_s); at most "
       << Limits::kMaxScansPerRadar << " are allowed";
    fail(field, os.str(), field == "duration_s" ? duration_s : period_s);
  }
}

// The scenario's size: its name, timing and how many radars and targets it has.
void checkSize(const Scenario& sc, bool require_targets) {
  if (sc.name.empty()) throw InputError("name", "must not be empty");
  pipeline::checkPrintable("name", sc.name);
  if (!(std::isfinite(sc.period_s) && sc.period_s > 0.0))
    fail("period_s", "must be > 0", sc.period_s);
  if (!(std::isfinite(sc.duration_s) && sc.duration_s >= sc.period_s))
    fail("duration_s", "must be finite and >= period_s", sc.duration_s);
  checkScanCount("duration_s", sc.duration_s, sc.period_s);
  if (sc.radars.empty()) throw InputError("radars", "the radar list is empty");
  if (require_targets && sc.targets.empty())
    throw InputError("targets", "the target list is empty");
  if (static_cast<double>(sc.radars.size()) * static_cast<double>(sc.targets.size()) >
      Limits::kMaxRadarTargetPairs) {
    std::ostringstream os;
    os << sc.radars.size() << " radars x " << sc.targets.size() << " targets is over the limit of "
       << Limits::kMaxRadarTargetPairs << " radar-target pairs";
    throw InputError("targets", os.str());
  }
}

// A radar's clutter: a rate the coverage bounds and the report limit allows.
void checkClutter(const std::string& f, const RadarSpec& r, std::size_t targets) {
  if (!(std::isfinite(r.clutter_per_scan) && r.clutter_per_scan >= 0.0))
    fail(f + ".clutter_per_scan", "must be >= 0", r.clutter_per_scan);
  if (r.clutter_per_scan > Limits::kMaxClutterPerScan)
    fail(f + ".clutter_per_scan",
         "must be at most " + std::to_string(int(Limits::kMaxClutterPerScan)), r.clutter_per_scan);
  if (static_cast<double>(targets) + r.clutter_per_scan > Limits::kMaxReportsPerScan)
    fail(f + ".clutter_per_scan",
         "with " + std::to_string(targets) + " targets is over the limit of " +
             std::to_string(int(Limits::kMaxReportsPerScan)) + " reports per scan",
         r.clutter_per_scan);
  if (!(r.clutter_per_scan == 0.0 || std::isfinite(r.max_range_m)))
    fail(f + ".clutter_per_scan", "needs a finite max_range_m (the coverage)", r.clutter_per_scan);
}

// The simulator's rules for radar `f` (the site's own rules are validateSiteSpecs').
void checkRadar(const Scenario& sc, const std::string& f, const RadarSpec& r) {
  pipeline::checkBiasValues(f + ".bias", r.bias, r.measures);
  if (!(r.min_elevation >= -kPi / 2 && r.min_elevation < kPi / 2))
    fail(f + ".min_elevation_deg", "must be in [-90, 90)", r.min_elevation * kRadToDeg);
  if (r.period_s && !(std::isfinite(*r.period_s) && *r.period_s > 0.0))
    fail(f + ".period_s", "must be positive", *r.period_s);
  if (r.period_s) checkScanCount(f + ".period_s", sc.duration_s, *r.period_s);
  if (r.phase_s && !(std::isfinite(*r.phase_s) && *r.phase_s >= 0.0))
    fail(f + ".phase_s", "must be >= 0", *r.phase_s);
  checkClutter(f, r, sc.targets.size());
  for (std::size_t w = 0; w < r.silent.size(); ++w) {
    const std::string fw = f + ".silent[" + std::to_string(w) + "]";
    if (!std::isfinite(r.silent[w].first))
      fail(fw + ".from_s", "must be finite", r.silent[w].first);
    if (!(std::isfinite(r.silent[w].second) && r.silent[w].second > r.silent[w].first))
      fail(fw + ".to_s", "must be finite and > from_s", r.silent[w].second);
  }
  if (!(r.detection_probability > 0.0 && r.detection_probability <= 1.0))
    fail(f + ".detection_probability", "must be in (0, 1]", r.detection_probability);
  if (!r.survey_error.allFinite()) throw InputError(f + ".survey_error_m", "must be finite");
  pipeline::checkCoordinate(f + ".survey_error_m", r.survey_error);
  if (!r.bias_drift.allFinite()) throw InputError(f + ".bias_drift", "must be finite");
  if (r.bias_drift != BiasVec::Zero())
    pipeline::checkBiasValues(f + ".bias_drift (at the end)", r.biasAt(sc.duration_s), r.measures);
  if (r.bias_change) {
    if (!std::isfinite(r.bias_change->time_s))
      fail(f + ".bias_change.time_s", "must be finite", r.bias_change->time_s);
    pipeline::checkBiasValues(f + ".bias_change", r.bias_change->bias, r.measures);
  }
}

// A target's turns: finite, in order, and within what an aircraft can pull at its speed.
void checkTurns(const std::string& field, const TargetSpec& t) {
  const double horizontal = std::hypot(t.velocity[kEast], t.velocity[kNorth]);
  double last_end = 0.0;
  for (std::size_t j = 0; j < t.turns.size(); ++j) {
    const Turn& tr = t.turns[j];
    const std::string tf = field + ".turns[" + std::to_string(j) + "]";
    if (!std::isfinite(tr.rate)) fail(tf + ".rate_deg_s", "must be finite", tr.rate * kRadToDeg);
    // A turn keeps the speed, so its centripetal acceleration is rate x horizontal speed.
    if (std::abs(tr.rate) * horizontal > Limits::kMaxAccelerationMps2) {
      std::ostringstream os;
      os << "a turn of " << tr.rate * kRadToDeg << " deg/s at " << horizontal << " m/s pulls "
         << std::abs(tr.rate) * horizontal << " m/s^2, more than an aircraft can: at most "
         << Limits::kMaxAccelerationMps2 << " m/s^2 (about 10 g)";
      throw InputError(tf + ".rate_deg_s", os.str());
    }
    if (!(std::isfinite(tr.from_s) && tr.from_s >= last_end))
      fail(tf + ".from_s", "must be >= 0 and after the previous turn's end", tr.from_s);
    if (!(std::isfinite(tr.to_s) && tr.to_s > tr.from_s))
      fail(tf + ".to_s", "must be after from_s", tr.to_s);
    last_end = tr.to_s;
  }
}

void checkTarget(const std::string& field, const TargetSpec& t,
                 std::unordered_set<std::string>& ids) {
  if (t.id.empty()) throw InputError(field + ".id", "must not be empty");
  pipeline::checkPrintable(field + ".id", t.id);
  if (!ids.insert(t.id).second) throw InputError(field + ".id", "duplicate id '" + t.id + "'");
  pipeline::checkCoordinate(field + ".position_m", t.position);
  if (!t.velocity.allFinite()) throw InputError(field + ".velocity_mps", "must be finite");
  const double speed = t.velocity.norm();
  if (!(speed <= Limits::kMaxSpeedMps)) {
    std::ostringstream os;
    os << "a speed of " << speed << " m/s (" << speed * 3.6
       << " km/h) is more than any aircraft flies: at most " << Limits::kMaxSpeedMps << " m/s ("
       << Limits::kMaxSpeedMps * 3.6 << " km/h)";
    throw InputError(field + ".velocity_mps", os.str());
  }
  const double ra = t.random_acceleration_mps2;
  if (!(std::isfinite(ra) && ra >= 0.0))
    fail(field + ".random_acceleration_mps2", "must be finite and >= 0", ra);
  if (ra > Limits::kMaxAccelerationMps2)
    fail(field + ".random_acceleration_mps2",
         "is more than an aircraft can pull (at most " +
             std::to_string(int(Limits::kMaxAccelerationMps2)) + " m/s^2, about 10 g)",
         ra);
  checkTurns(field, t);
}

}  // namespace

double Scenario::maxScansPerRadar() const {
  double most = duration_s / period_s;
  for (const RadarSpec& r : radars)
    if (r.period_s) most = std::max(most, duration_s / *r.period_s);
  return most;
}

void Scenario::validate(bool require_targets) const {
  checkSize(*this, require_targets);
  // The sites' own rules (sigmas, positions, ids, priors, something left to estimate).
  std::vector<const pipeline::SiteSpec*> specs;
  for (const RadarSpec& r : radars) specs.push_back(&r);
  pipeline::validateSiteSpecs(specs);
  for (std::size_t i = 0; i < radars.size(); ++i)
    checkRadar(*this, "radars[" + std::to_string(i) + "]", radars[i]);
  std::unordered_set<std::string> ids;
  ids.reserve(targets.size());
  for (std::size_t i = 0; i < targets.size(); ++i)
    checkTarget("targets[" + std::to_string(i) + "]", targets[i], ids);
}

std::vector<double> Scenario::radarScanTimes(std::size_t r) const {
  const RadarSpec& spec = radars[r];
  std::vector<double> out;
  if (!spec.period_s && !spec.phase_s) {
    for (int k = 0; k < numScans(); ++k) out.push_back(scanTime(k));
    return out;
  }
  const double period = spec.period_s.value_or(period_s);
  const double phase = spec.phase_s.value_or(period);
  for (int k = 0;; ++k) {
    const double t = phase + k * period;
    if (t > duration_s + 1e-9) break;
    out.push_back(t);
  }
  return out;
}

bool Scenario::synchronous() const {
  for (const RadarSpec& r : radars)
    if (r.period_s || r.phase_s || r.clutter_per_scan > 0.0 || !r.silent.empty()) return false;
  return true;
}

}  // namespace radreg::sim
