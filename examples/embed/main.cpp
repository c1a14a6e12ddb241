// Embedding radreg in a tracker: three radars that scan at their own rates, with biases the
// application does not know, report plots without any association. The pipeline tracks them,
// decides which plots are the same aircraft, estimates each radar's biases and removes the
// ones it can trust. The plots come from this file's own generator, not from radreg's
// simulator. Exit status 0 when every bias that was applied is within 5 sigma of the truth.
#include <radreg/radreg.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <vector>

namespace {

constexpr double kDeg = radreg::kDegToRad;

struct Truth {
  radreg::RadarSite site;  // what the application tells radreg
  radreg::Vec3 bias;       // what radreg must find: range m, azimuth rad, elevation rad
  double period_s, phase_s;
};

struct Aircraft {
  radreg::Vec3 p0, v;  // ENU m and m/s at t = 0
};

// Range, azimuth from North clockwise and elevation above the horizontal of an ENU offset.
radreg::Vec3 polar(const radreg::Vec3& d) {
  return {d.norm(), std::atan2(d.x(), d.y()), std::atan2(d.z(), std::hypot(d.x(), d.y()))};
}

}  // namespace

int main() {
  // The sites, in one East-North-Up frame (m), with each radar's noise sigmas. R1 is surveyed
  // and calibrated: a reference, known to be bias-free, which fixes the absolute frame.
  const std::vector<Truth> radars = {
      {{"R1", {-20000, 0, 30}, {40, 0.08 * kDeg, 0.08 * kDeg}}, {0, 0, 0}, 4.0, 0.0},
      {{"R2", {15000, 5000, 10}, {50, 0.1 * kDeg, 0.1 * kDeg}},
       {60, -0.25 * kDeg, 0.2 * kDeg},
       5.0,
       1.3},
      {{"R3", {0, 30000, 50}, {60, 0.12 * kDeg, 0.1 * kDeg}},
       {-40, 0.3 * kDeg, -0.15 * kDeg},
       6.0,
       2.9}};
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Aircraft> aircraft(14);
  for (Aircraft& a : aircraft) {
    const double r = 15000 + 60000 * u(rng), b = 2 * radreg::kPi * u(rng);
    const double speed = 120 + 130 * u(rng), course = 2 * radreg::kPi * u(rng);
    a = {{r * std::sin(b), 10000 + r * std::cos(b), 2000 + 9000 * u(rng)},
         {speed * std::sin(course), speed * std::cos(course), 0}};
  }

  radreg::pipeline::Network net;
  for (const Truth& t : radars) net.sites.push_back(t.site);
  net.priors.resize(radars.size());
  net.priors[0].reference = true;
  radreg::pipeline::PipelineOptions options;  // default: local trackers + front end, pseudo
  options.estimator.kind = radreg::pipeline::EstimatorKind::kDynamic;  // the motion model too
  radreg::pipeline::Pipeline pipeline(net, std::make_shared<const radreg::AdditivePolarBias>(),
                                      options);

  // Ten minutes of plots, each radar's scan at its own times, fed in time order as a live
  // system would (a scan is processed once a later time arrives).
  std::vector<radreg::pipeline::RadarScan> scans;
  for (std::size_t r = 0; r < radars.size(); ++r)
    for (double t = radars[r].phase_s + radars[r].period_s; t <= 600.0; t += radars[r].period_s) {
      radreg::pipeline::RadarScan s;
      s.time_s = t;
      s.radar = static_cast<radreg::RadarIndex>(r);
      for (const Aircraft& a : aircraft) {
        radreg::Vec3 z = polar(a.p0 + t * a.v - radars[r].site.position) + radars[r].bias;
        for (int c = 0; c < 3; ++c) z[c] += radars[r].site.sigma[c] * g(rng);
        radreg::Report plot;
        plot.radar = s.radar;
        plot.polar = z;
        s.reports.push_back(plot);  // no labels: the pipeline associates
      }
      scans.push_back(s);
    }
  std::stable_sort(scans.begin(), scans.end(),
                   [](const auto& a, const auto& b) { return a.time_s < b.time_s; });
  for (const auto& s : scans) pipeline.addRadarScan(s);
  pipeline.finish();

  const radreg::BiasEstimate e = pipeline.estimate();
  std::printf("%s\n", e.briefReport().c_str());
  bool ok = e.status == radreg::SolveStatus::kObservable;
  const char* names[] = {"range (m)", "azimuth (deg)", "elevation (deg)"};
  for (std::size_t r = 0; r < radars.size(); ++r) {
    std::printf("%s\n", radars[r].site.id.c_str());
    for (int k = 0; k < 3; ++k) {
      const int i = radreg::kBiasDim * static_cast<int>(r) + k;  // radar-major, kBiasDim each
      const double unit = k == radreg::kRange ? 1.0 : 1.0 / kDeg;
      const double err = radreg::wrapAngle(e.mean[i] - radars[r].bias[k]);
      const double z = e.sigma[i] > 0
                           ? std::abs(k == 0 ? e.mean[i] - radars[r].bias[k] : err) / e.sigma[i]
                           : 0.0;
      std::printf("  %-16s true %9.4f  estimate %9.4f +- %.4f  %s\n", names[k],
                  radars[r].bias[k] * unit, e.mean[i] * unit, e.sigma[i] * unit,
                  e.applied[static_cast<std::size_t>(i)] ? "applied" : "not applied");
      if (e.applied[static_cast<std::size_t>(i)] && z > 5.0) ok = false;
    }
  }
  // Compensation: R2's plot of the first aircraft at t = 300 s, before and after.
  const radreg::Vec3 p = aircraft[0].p0 + 300.0 * aircraft[0].v;
  radreg::Report plot;
  plot.radar = 1;
  plot.polar = polar(p - radars[1].site.position) + radars[1].bias;
  const radreg::Vec3 raw = radreg::commonFromPolar(radars[1].site, plot.polar);
  const radreg::Vec3 fixed = radreg::commonFromPolar(radars[1].site, pipeline.compensate(plot, e));
  std::printf("R2's noise-free plot of aircraft 0 at 300 s: %.1f m off raw, %.1f m compensated\n",
              (raw - p).norm(), (fixed - p).norm());
  const radreg::IntakeCounts in = pipeline.intake();
  std::printf("plots: %lld received, %lld in confirmed tracks; estimator: %s\n",
              static_cast<long long>(pipeline.counts().received),
              static_cast<long long>(pipeline.counts().tracked), in.summary().c_str());
  return ok ? 0 : 1;
}
