// Clocks that are off, on reports from a generator written apart from sim/: three radars 10-25
// km apart, range gains on all three, two of them with clocks 0.5 s behind and 0.3 s ahead,
// scanning at the same instants or at their own phases, labelled reports, straight lines.
//
// What a user must be able to rely on: over kRuns seeds, every component the
// pipeline applies lies within 4 of its reported sigmas of the truth, and an estimate that is
// not consistent with its own residuals is reported as such (SolveStatus::kDiverged) and not
// applied; over the runs, the RMS of error / sigma per component lies within the chi-square
// interval of a consistent estimator (two-sided 1 - 1e-3 / n per component).
#include <gtest/gtest.h>

#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "radreg/pipeline/pipeline.hpp"

namespace radreg::pipeline {
namespace {

constexpr int kRuns = 100;
constexpr std::uint64_t kSeed = 20261222;
constexpr double kPiHere = 3.14159265358979323846;
constexpr double kDeg = kPiHere / 180.0;
constexpr double kPeriod = 4.0;
constexpr int kScans = 150;
constexpr int kTargets = 12;

struct Radar {
  Eigen::Vector3d site;
  Eigen::Vector3d sigma;  // m, rad, rad
  Eigen::Vector3d bias;   // m, rad, rad
  double gain;            // reported range = (1 + gain) range + bias
  double offset_s;        // a report stamped t was measured at t - offset_s
  double phase_s;         // first scan time (asynchronous study)
};

// A is the network's clock; B and C are off. Baselines: A-B 15.8 km, A-C 20.6 km, B-C 25 km.
const std::vector<Radar> kRadars = {{{0.0, 0.0, 0.0},
                                     {30.0, 0.08 * kDeg, 0.08 * kDeg},
                                     {30.0, 0.2 * kDeg, -0.1 * kDeg},
                                     2e-4,
                                     0.0,
                                     0.0},
                                    {{15000.0, 5000.0, 30.0},
                                     {40.0, 0.1 * kDeg, 0.1 * kDeg},
                                     {-20.0, -0.15 * kDeg, 0.2 * kDeg},
                                     -1e-4,
                                     0.5,
                                     1.3},
                                    {{-5000.0, 20000.0, -20.0},
                                     {35.0, 0.09 * kDeg, 0.12 * kDeg},
                                     {10.0, 0.1 * kDeg, 0.05 * kDeg},
                                     1.5e-4,
                                     -0.3,
                                     2.7}};

struct Target {
  Eigen::Vector3d p0, v;
};

// Range, azimuth from North clockwise, elevation from the horizontal, written out here.
Eigen::Vector3d polar(const Eigen::Vector3d& d) {
  const double horizontal = std::hypot(d.x(), d.y());
  return {d.norm(), std::atan2(d.x(), d.y()), std::atan2(d.z(), horizontal)};
}

double wrap(double a) { return std::remainder(a, 2.0 * kPiHere); }

std::vector<Target> drawTargets(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Target> out(kTargets);
  const Eigen::Vector3d centre(3333.0, 8333.0, 0.0);
  for (Target& t : out) {
    const double r = 20000.0 + 70000.0 * u(rng), a = 2.0 * kPiHere * u(rng);
    t.p0 = centre + Eigen::Vector3d(r * std::sin(a), r * std::cos(a), 2000.0 + 9000.0 * u(rng));
    const double speed = 120.0 + 130.0 * u(rng), course = 2.0 * kPiHere * u(rng);
    t.v = {speed * std::sin(course), speed * std::cos(course), 0.0};
  }
  return out;
}

// Every radar's scans of one run, time-ordered; labels are the targets' indices.
std::vector<RadarScan> generate(const std::vector<Target>& targets, bool asynchronous,
                                std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<RadarScan> out;
  for (int k = 0; k < kScans; ++k)
    for (std::size_t r = 0; r < kRadars.size(); ++r) {
      const Radar& rad = kRadars[r];
      RadarScan s;
      s.time_s = 4.0 + kPeriod * k + (asynchronous ? rad.phase_s : 0.0);
      s.radar = static_cast<RadarIndex>(r);
      for (std::size_t t = 0; t < targets.size(); ++t) {
        const Eigen::Vector3d p = targets[t].p0 + (s.time_s - rad.offset_s) * targets[t].v;
        const Eigen::Vector3d truth = polar(p - rad.site);
        Eigen::Vector3d z = truth + rad.bias;
        z[0] += rad.gain * truth[0];
        for (int c = 0; c < 3; ++c) z[c] += rad.sigma[c] * g(rng);
        z[1] = wrap(z[1]);
        Report rep;
        rep.radar = s.radar;
        rep.polar = z;
        s.reports.push_back(rep);
        s.labels.push_back(t);
      }
      out.push_back(s);
    }
  std::stable_sort(out.begin(), out.end(),
                   [](const RadarScan& a, const RadarScan& b) { return a.time_s < b.time_s; });
  return out;
}

struct Tally {
  int runs = 0, diverged = 0, applied_checks = 0;
  double worst_applied_z = 0.0;
  int worst_run = -1;
  std::vector<double> sq_z;  // per component, over the runs whose estimate was not diverged
  std::vector<int> n_z;
};

// The components estimated, radar-major: range, azimuth, elevation, gain for all, offset for B, C.
std::vector<std::pair<int, double>> truthComponents() {
  std::vector<std::pair<int, double>> out;
  for (std::size_t r = 0; r < kRadars.size(); ++r) {
    const int base = static_cast<int>(r) * kBiasDim;
    for (int c = 0; c < 3; ++c) out.emplace_back(base + c, kRadars[r].bias[c]);
    out.emplace_back(base + kRangeGain, kRadars[r].gain);
    if (r > 0) out.emplace_back(base + kTimeOffset, kRadars[r].offset_s);
  }
  return out;
}

// `all_clocks`: A estimates its clock too, so no radar tells the network's time: a common
// offset of the three clocks is a gauge freedom (docs/model.md eq. 4d), every offset is
// unobservable, and the other components must be as good as with A as the clock.
Tally study(bool asynchronous, bool all_clocks = false) {
  Network net;
  for (std::size_t r = 0; r < kRadars.size(); ++r)
    net.sites.push_back(
        {std::string(1, static_cast<char>('A' + r)), kRadars[r].site, kRadars[r].sigma});
  net.priors.resize(kRadars.size());
  for (std::size_t r = 0; r < kRadars.size(); ++r) {
    net.priors[r].estimate[kRangeGain] = true;
    net.priors[r].estimate[kTimeOffset] = r > 0 || all_clocks;
  }
  net.process_noise.default_mps2 = 1.0;  // what `radreg register` assumes by default
  PipelineOptions o;
  o.estimator.kind = EstimatorKind::kDynamic;
  o.association.mode = association::AssociationMode::kTruth;
  o.direct_labels = true;
  const auto truth = truthComponents();
  Tally t;
  t.sq_z.assign(truth.size(), 0.0);
  t.n_z.assign(truth.size(), 0);
  for (int k = 0; k < kRuns; ++k) {
    const std::uint64_t seed = kSeed + static_cast<std::uint64_t>(k) + (asynchronous ? 5000 : 0);
    std::mt19937_64 rng(seed);
    const auto targets = drawTargets(rng);
    Pipeline p(net, std::make_shared<const AdditivePolarBias>(), o);
    for (const RadarScan& s : generate(targets, asynchronous, rng)) p.addRadarScan(s);
    p.finish();
    const BiasEstimate e = p.estimate();
    ++t.runs;
    if (e.status == SolveStatus::kDiverged) {
      ++t.diverged;
      if (t.diverged <= 3)
        std::printf(
            "seed %llu diverged: %s\n", static_cast<unsigned long long>(seed),
            dynamic_cast<const DynamicEstimator&>(p.estimator()).divergence().reason.c_str());
      for (bool a : e.applied)
        EXPECT_FALSE(a) << "seed " << seed << ": a diverged estimate applied";
      continue;
    }
    if (all_clocks)
      for (std::size_t r = 0; r < kRadars.size(); ++r) {
        const auto i =
            static_cast<std::size_t>(biasOffset(static_cast<RadarIndex>(r)) + kTimeOffset);
        EXPECT_FALSE(e.observable[i]) << "seed " << seed << ": radar " << r << "'s clock";
        EXPECT_FALSE(e.applied[i]) << "seed " << seed << ": radar " << r << "'s clock";
      }
    for (std::size_t i = 0; i < truth.size(); ++i) {
      const auto [idx, value] = truth[i];
      if (all_clocks && idx % kBiasDim == kTimeOffset) continue;
      if (!e.observable[static_cast<std::size_t>(idx)]) continue;
      double err = e.mean[idx] - value;
      if (idx % kBiasDim == kAzimuth) err = wrap(err);
      const double z = err / e.sigma[idx];
      t.sq_z[i] += z * z;
      ++t.n_z[i];
      if (e.applied[static_cast<std::size_t>(idx)]) {
        ++t.applied_checks;
        if (std::abs(z) > t.worst_applied_z) {
          t.worst_applied_z = std::abs(z);
          t.worst_run = static_cast<int>(seed);
        }
      }
    }
  }
  return t;
}

// `skip_clocks`: the clocks are unobservable (checked by study()), the rest is tested.
void expectHonest(const Tally& t, const char* what, bool skip_clocks = false) {
  SCOPED_TRACE(std::string(what) + ", seeds from " + std::to_string(kSeed));
  std::printf("%s: %d runs, %d diverged, worst applied |z| %.2f (seed %d); RMS z", what, t.runs,
              t.diverged, t.worst_applied_z, t.worst_run);
  for (std::size_t i = 0; i < t.sq_z.size(); ++i)
    std::printf(" %.2f", t.n_z[i] ? std::sqrt(t.sq_z[i] / t.n_z[i]) : 0.0);
  std::printf("\n");
  EXPECT_LT(t.worst_applied_z, 4.0) << "seed " << t.worst_run;
  // A diverged run is honest but useless: they must be rare, or the estimator is broken.
  EXPECT_LE(t.diverged, kRuns / 20);
  const int n = static_cast<int>(t.sq_z.size());
  for (int i = 0; i < n; ++i) {
    const int m = t.n_z[static_cast<std::size_t>(i)];
    if (m == 0 && skip_clocks &&
        truthComponents()[static_cast<std::size_t>(i)].first % kBiasDim == kTimeOffset)
      continue;
    ASSERT_GT(m, kRuns / 2) << "component " << i;
    const boost::math::chi_squared dist(m);
    const double tail = 1e-3 / (2.0 * n);
    const double hi = std::sqrt(boost::math::quantile(boost::math::complement(dist, tail)) / m);
    const double lo = std::sqrt(boost::math::quantile(dist, tail) / m);
    const double rms = std::sqrt(t.sq_z[static_cast<std::size_t>(i)] / m);
    EXPECT_LT(rms, hi) << "component " << i;
    EXPECT_GT(rms, lo) << "component " << i;
  }
}

TEST(ClockAcceptance, SynchronousScansWithOffsetClocksAndRangeGains) {
  expectHonest(study(false), "dynamic, three radars, clocks +0.5/-0.3 s, gains, synchronous");
}

TEST(ClockAcceptance, AsynchronousScansWithOffsetClocksAndRangeGains) {
  expectHonest(study(true), "dynamic, three radars, clocks +0.5/-0.3 s, gains, asynchronous");
}

// No radar is the clock: before the gauge was taken out, the offsets ran to hundreds of
// sigmas (and tens of seconds) and dragged every other component with them, all applied.
TEST(ClockAcceptance, WithoutAClockReferenceTheOffsetsAreUnobservableAndTheRestHonest) {
  expectHonest(study(false, true), "dynamic, three radars, every clock estimated, synchronous",
               true);
  expectHonest(study(true, true), "dynamic, three radars, every clock estimated, asynchronous",
               true);
}

}  // namespace
}  // namespace radreg::pipeline
