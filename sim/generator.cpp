#include "radreg/sim/generator.hpp"

#include <cmath>
#include <random>

#include "radreg/engine/error.hpp"

namespace radreg::sim {

void GridOptions::validate() const {
  if (radars < 2) throw InputError("radars", "must be >= 2, got " + std::to_string(radars));
  if (radars > kMaxRadars)
    throw InputError("radars", "must be at most " + std::to_string(kMaxRadars) +
                                   " (the most a network may have), got " + std::to_string(radars));
  if (targets < 1) throw InputError("targets", "must be >= 1, got " + std::to_string(targets));
  if (static_cast<double>(radars) * targets > Limits::kMaxRadarTargetPairs)
    throw InputError("targets", std::to_string(radars) + " radars x " + std::to_string(targets) +
                                    " targets is over the limit of 1e7 radar-target pairs");
  if (!(spacing_m > 0.0 && spacing_m * std::sqrt(radars) <= Limits::kMaxCoordinateM))
    throw InputError("spacing_m", "must be > 0 and keep the grid within +-1e7 m");
  if (!(coverage_m > 0.0 && coverage_m <= Limits::kMaxCoordinateM))
    throw InputError("coverage_m", "must be in (0, 1e7] m");
  if (!(period_s > 0.0 && duration_s >= period_s))
    throw InputError("duration_s", "must be >= period_s > 0");
  if (duration_s / period_s > Limits::kMaxScansPerRadar)
    throw InputError("duration_s",
                     "asks for more than 1e5 scans of " + std::to_string(period_s) + " s");
  if (!(bias_sigma_scale >= 0.0)) throw InputError("bias_sigma_scale", "must be >= 0");
}

Scenario gridScenario(const GridOptions& o) {
  o.validate();
  std::mt19937_64 rng(o.seed);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  Scenario sc;
  // Appended piecewise: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
  sc.name = "grid-M";
  sc.name += std::to_string(o.radars);
  sc.name += "-T";
  sc.name += std::to_string(o.targets);
  sc.period_s = o.period_s;
  sc.duration_s = o.duration_s;
  sc.seed = o.seed;
  const int cols = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(o.radars))));
  const int rows = (o.radars + cols - 1) / cols;
  const Vec3 sigma(50.0, 0.3 * kDegToRad, 0.3 * kDegToRad);
  std::shared_ptr<const pipeline::GeodeticFrame> frame;
  if (o.wgs84_origin) {
    frame = std::make_shared<const pipeline::GeodeticFrame>(*o.wgs84_origin);
    sc.origin_wgs84 = *o.wgs84_origin;
  }
  for (int i = 0; i < o.radars; ++i) {
    RadarSpec r;
    r.id = "G";
    r.id += std::to_string(i + 1);
    r.position = Vec3((i % cols) * o.spacing_m, (i / cols) * o.spacing_m, 0.0);
    r.sigma = sigma;
    for (int k = 0; k < kPolarDim; ++k) r.bias[k] = o.bias_sigma_scale * sigma[k] * normal(rng);
    r.max_range_m = o.coverage_m;
    if (frame) {  // the grid point on the ellipsoid, below the flat grid's
      pipeline::Geodetic g = frame->geodetic(r.position);
      g.height_m = 0.0;
      r.wgs84 = g;
      r.position = frame->position(g);
      r.axes = frame->axes(g);
    }
    sc.radars.push_back(r);
  }
  const double margin = 0.5 * o.spacing_m;
  const double w = (cols - 1) * o.spacing_m + 2 * margin, h = (rows - 1) * o.spacing_m + 2 * margin;
  for (int t = 0; t < o.targets; ++t) {
    TargetSpec tg;
    tg.id = "T";
    tg.id += std::to_string(t + 1);
    tg.position = Vec3(-margin + w * uniform(rng), -margin + h * uniform(rng),
                       1000.0 + 11000.0 * uniform(rng));
    const double speed = 100.0 + 200.0 * uniform(rng), course = 2.0 * kPi * uniform(rng);
    tg.velocity = Vec3(speed * std::sin(course), speed * std::cos(course), 0.0);
    if (frame) {  // level flight at its altitude above the ellipsoid
      GreatCircle gc;
      gc.start = frame->geodetic(Vec3(tg.position[kEast], tg.position[kNorth], 0.0));
      gc.start.height_m = tg.position[kUp];
      gc.course_deg = course / kDegToRad;
      gc.speed_mps = speed;
      gc.frame = frame;
      tg.great_circle = gc;
      tg.nominalState(0.0, tg.position, tg.velocity);
    }
    sc.targets.push_back(tg);
  }
  sc.validate();
  return sc;
}

}  // namespace radreg::sim
