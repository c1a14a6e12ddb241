// Three 2-D SSR radars (range, azimuth and the aircraft's Mode S flight level) on a hot,
// high-pressure day (+15 K, QNH 1030 hPa), registered from reports of a generator written apart
// from sim/ and from the engine's atmosphere: pressure altitudes come from integrating the
// hydrostatic equation here (dp/dz = -g p / (R T), with the ISA's temperature at each pressure
// plus the deviation), the flight level is quantised to 25 ft with an altimetry error, and the
// bound is built here by central differences of this file's own measurement function.
//
// Over kRuns runs with fixed seeds (printed on failure), the network estimator (exact and graph
// fusion) with the atmosphere estimated beside the biases (docs/model.md sec. 22):
// - honest sigmas: per range and azimuth bias, the RMS of (estimate - truth) / sigma in
//   [0.7, 1.4] and its mean within 0.3 (4.2 standard errors over kRuns runs: a chance
//   failure of one of 6 components is below 2e-4);
// - with the atmosphere given (the true one), the same RMS z;
// - efficiency: the RMS error within 1.3 times this file's bound, and radreg's own static
//   bound within 2 % of this file's;
// - the atmosphere ignored (the ISA assumed): the error it makes, in sigmas, printed and
//   required far outside the sigmas.
// And the same runs' reports unlabelled, through the data path `radreg register` takes (local
// trackers, the association front end reading the flight levels in the current atmosphere
// estimate, pseudo-measurements): the same honesty and efficiency, and the atmosphere's RMS z
// in [0.7, 1.4] as well.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/LU>

#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/bounds.hpp"
#include "radreg/engine/network_estimator.hpp"
#include "radreg/graph/graph_fusion.hpp"
#include "radreg/pipeline/asterix.hpp"
#include "radreg/pipeline/asterix_recording.hpp"
#include "radreg/pipeline/feed.hpp"
#include "radreg/pipeline/registration.hpp"

namespace radreg {
namespace {

constexpr int kRuns = 200;
constexpr std::uint64_t kSeed = 20261224;
constexpr int kScans = 90;
constexpr double kPeriod = 5.0;
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kFt = 0.3048;
constexpr double kQuantumM = 25.0 * kFt;
constexpr double kAltimetryM = 15.0;
const double kSigmaPa = std::sqrt(kQuantumM * kQuantumM / 12.0 + kAltimetryM * kAltimetryM);
constexpr double kQnh = 1030.0, kDeltaT = 15.0;

// ---- The independent generator ------------------------------------------------------------

struct Radar {
  const char* id;
  Eigen::Vector3d site;
  double sigma_range, sigma_azimuth;  // m, rad
  double bias_range, bias_azimuth;    // m, rad
};
const std::vector<Radar> kRadars = {
    {"S1", {0.0, 0.0, 60.0}, 40.0, 0.06 * kDeg, 120.0, 0.15 * kDeg},
    {"S2", {140e3, 30e3, 250.0}, 50.0, 0.05 * kDeg, -80.0, -0.12 * kDeg},
    {"S3", {60e3, 130e3, 20.0}, 40.0, 0.07 * kDeg, 60.0, 0.20 * kDeg}};

// Pressure altitude (m) as a function of height above sea level in an atmosphere (qnh hPa,
// dT K): integrated upwards from sea level by RK4 in steps of 5 m, tabulated.
class PressureAltitude {
 public:
  PressureAltitude(double qnh, double dT) {
    constexpr double R = 287.05287, g = 9.80665;
    auto dpdz = [&](double p) { return -g * p / (R * (isaTemperature(p) + dT)); };
    double p = qnh;
    table_.push_back(isaAltitude(p));
    for (int i = 0; i < kSteps; ++i) {
      const double k1 = dpdz(p), k2 = dpdz(p + 0.5 * kStep * k1), k3 = dpdz(p + 0.5 * kStep * k2),
                   k4 = dpdz(p + kStep * k3);
      p += kStep / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
      table_.push_back(isaAltitude(p));
    }
  }
  double operator()(double z) const {  // linear between the 5 m nodes (within 1 mm)
    const double x = z / kStep;
    const int i = std::clamp(static_cast<int>(x), 0, kSteps - 1);
    return table_[i] + (x - i) * (table_[i + 1] - table_[i]);
  }

 private:
  static constexpr double kStep = 5.0;
  static constexpr int kSteps = 3600;  // to 18 km
  static double isaTemperature(double p) {
    return std::max(288.15 * std::pow(p / 1013.25, 0.190263), 216.65);
  }
  static double isaAltitude(double p) {
    if (p > 226.32) return 288.15 / 0.0065 * (1.0 - std::pow(p / 1013.25, 0.190263));
    return 11000.0 + 287.05287 * 216.65 / 9.80665 * std::log(226.32 / p);
  }
  std::vector<double> table_;
};

// Range, azimuth and pressure altitude of an aircraft at x (flat frame, heights = z).
Eigen::Vector3d measure(const Radar& r, const Eigen::Vector3d& x, const PressureAltitude& pa) {
  const Eigen::Vector3d d = x - r.site;
  return {d.norm(), std::atan2(d.x(), d.y()), pa(x.z())};
}
bool sees(const Radar& r, const Eigen::Vector3d& x) {
  const Eigen::Vector3d d = x - r.site;
  return d.norm() < 250e3 && d.z() > 0.01 * d.norm();
}

struct Aircraft {
  Eigen::Vector3d x0, v;
  Eigen::Vector3d at(double t) const { return x0 + v * t; }
};

std::vector<Aircraft> drawAircraft(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Aircraft> out(16);
  for (Aircraft& a : out) {
    const double fl = 80.0 + 320.0 * u(rng);  // FL 80 to FL 400, roughly
    a.x0 = {-20e3 + 180e3 * u(rng), -20e3 + 170e3 * u(rng), fl * 100.0 * kFt * 1.05};
    const double speed = 150.0 + 100.0 * u(rng), course = 2.0 * 3.14159265358979 * u(rng);
    a.v = {speed * std::sin(course), speed * std::cos(course), 0.0};
  }
  return out;
}

std::vector<Scan> generate(const std::vector<Aircraft>& aircraft, const PressureAltitude& pa,
                           std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Scan> out;
  for (int k = 0; k < kScans; ++k) {
    Scan s;
    s.time_s = kPeriod * (k + 1);
    for (std::size_t a = 0; a < aircraft.size(); ++a) {
      const Eigen::Vector3d x = aircraft[a].at(s.time_s);
      // One transponder reading for every radar: altimetry error, then 25 ft steps.
      const double reported =
          std::round((pa(x.z()) + kAltimetryM * g(rng)) / kQuantumM) * kQuantumM;
      for (std::size_t r = 0; r < kRadars.size(); ++r) {
        const Radar& rad = kRadars[r];
        if (!sees(rad, x)) continue;
        Eigen::Vector3d z = measure(rad, x, pa);
        z[0] += rad.bias_range + rad.sigma_range * g(rng);
        z[1] += rad.bias_azimuth + rad.sigma_azimuth * g(rng);
        z[2] = reported;
        s.reports.push_back({static_cast<RadarIndex>(r), a, z});
      }
    }
    out.push_back(std::move(s));
  }
  return out;
}

// The static bound over [range, azimuth of S1..S3, QNH, dT]: per scan and aircraft the
// position is free, and the aircraft's one transponder reading is one measurement, however
// many radars receive it; Jacobians by central differences of measure(), the atmosphere's
// through tables of the shifted atmospheres.
Eigen::VectorXd bound(const std::vector<Aircraft>& aircraft) {
  constexpr int nb = 8;
  const PressureAltitude pa(kQnh, kDeltaT), pq_p(kQnh + 0.5, kDeltaT), pq_m(kQnh - 0.5, kDeltaT),
      pt_p(kQnh, kDeltaT + 0.5), pt_m(kQnh, kDeltaT - 0.5);
  Eigen::MatrixXd info = Eigen::MatrixXd::Zero(nb, nb);
  for (const Aircraft& a : aircraft)
    for (int k = 0; k < kScans; ++k) {
      const Eigen::Vector3d x = a.at(kPeriod * (k + 1));
      Eigen::MatrixXd G = Eigen::MatrixXd::Zero(0, 3 + nb);
      Eigen::VectorXd w(0);
      auto append = [&](const Eigen::RowVectorXd& row, double weight) {
        G.conservativeResize(G.rows() + 1, Eigen::NoChange);
        G.bottomRows<1>() = row;
        w.conservativeResize(w.size() + 1);
        w[w.size() - 1] = weight;
      };
      for (std::size_t r = 0; r < kRadars.size(); ++r) {
        const Radar& rad = kRadars[r];
        if (!sees(rad, x)) continue;
        Eigen::Matrix3d J;
        for (int i = 0; i < 3; ++i) {
          Eigen::Vector3d p = x, m = x;
          p[i] += 1.0;
          m[i] -= 1.0;
          J.col(i) = (measure(rad, p, pa) - measure(rad, m, pa)) / 2.0;
        }
        Eigen::RowVectorXd range = Eigen::RowVectorXd::Zero(3 + nb), az = range;
        range.head<3>() = J.row(0);
        range[3 + 2 * r] = 1.0;
        az.head<3>() = J.row(1);
        az[4 + 2 * r] = 1.0;
        append(range, 1.0 / (rad.sigma_range * rad.sigma_range));
        append(az, 1.0 / (rad.sigma_azimuth * rad.sigma_azimuth));
      }
      if (G.rows() < 4) continue;  // seen by fewer than two radars
      Eigen::RowVectorXd fl = Eigen::RowVectorXd::Zero(3 + nb);
      fl[2] = (pa(x.z() + 1.0) - pa(x.z() - 1.0)) / 2.0;
      fl[9] = pq_p(x.z()) - pq_m(x.z());
      fl[10] = pt_p(x.z()) - pt_m(x.z());
      append(fl, 1.0 / (kSigmaPa * kSigmaPa));
      const Eigen::MatrixXd A = G.transpose() * w.asDiagonal() * G;
      info += A.bottomRightCorner(nb, nb) -
              A.bottomLeftCorner(nb, 3) * A.topLeftCorner(3, 3).inverse() * A.topRightCorner(3, nb);
    }
  return info.inverse().diagonal().cwiseSqrt();
}

// ---- radreg -------------------------------------------------------------------------------

// The radars as radreg is told them, with the atmosphere block unless `atmosphere` is given.
std::vector<RadarSite> sitesFor(std::optional<Atmosphere> atmosphere) {
  std::vector<RadarSite> sites;
  for (const Radar& r : kRadars) {
    RadarSite s{r.id, r.site, Vec3(r.sigma_range, r.sigma_azimuth, kSigmaPa)};
    s.measures = Measures::kRangeAzimuthHeight;
    s.flight_level = true;
    if (atmosphere) s.atmosphere = *atmosphere;
    sites.push_back(s);
  }
  if (!atmosphere) {
    RadarSite atm{"atmosphere", Vec3::Zero(), Vec3::Ones()};
    atm.measures = Measures::kAtmosphere;
    sites.push_back(atm);
  }
  return sites;
}

NetworkOptions optionsFor(const std::vector<RadarSite>& sites) {
  NetworkOptions o;
  for (const RadarSite& s : sites) {
    RadarPrior p;
    p.estimate = defaultEstimate(s.measures);
    o.priors.push_back(p);
  }
  return o;
}

BiasEstimate registerScans(const std::vector<RadarSite>& sites, const std::vector<Scan>& scans,
                           bool graph) {
  std::shared_ptr<const ScanFusion> fusion =
      graph ? std::shared_ptr<const ScanFusion>(std::make_shared<graph::GraphFusion>(1))
            : std::make_shared<ExactFusion>();
  NetworkEstimator est(sites, std::make_shared<AdditivePolarBias>(), fusion, optionsFor(sites));
  for (const Scan& s : scans) est.addScan(s);
  return est.estimate();
}

struct Tally {
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(6), sq = Eigen::VectorXd::Zero(6),
                  err2 = Eigen::VectorXd::Zero(6), bound2 = Eigen::VectorXd::Zero(6);
};

// The true range and azimuth biases of S1..S3.
Eigen::VectorXd truth() {
  Eigen::VectorXd t(6);
  for (int r = 0; r < 3; ++r) t.segment<2>(2 * r) << kRadars[r].bias_range, kRadars[r].bias_azimuth;
  return t;
}

// The range and azimuth biases of S1..S3 out of radreg's bias vector.
Eigen::VectorXd components(const Eigen::VectorXd& v) {
  Eigen::VectorXd out(6);
  for (int r = 0; r < 3; ++r)
    out.segment<2>(2 * r) << v[biasOffset(r) + kRange], v[biasOffset(r) + kAzimuth];
  return out;
}

TEST(FlightLevelAcceptance, AtmosphereEstimatedWithTheBiases) {
  const PressureAltitude pa(kQnh, kDeltaT);
  const Eigen::VectorXd t = truth();
  for (const bool graph : {false, true}) {
    Tally tally, isa, given;
    double qnh_z2 = 0.0, temp_z2 = 0.0, bound_ratio_worst = 0.0;
    for (int run = 0; run < kRuns; ++run) {
      const std::uint64_t seed = kSeed + static_cast<std::uint64_t>(run);
      std::mt19937_64 rng(seed);
      const std::vector<Aircraft> aircraft = drawAircraft(rng);
      const std::vector<Scan> scans = generate(aircraft, pa, rng);
      const BiasEstimate e = registerScans(sitesFor(std::nullopt), scans, graph);
      ASSERT_EQ(e.status, SolveStatus::kObservable) << toString(e.status) << ", seed " << seed;
      const Eigen::VectorXd err = components(e.mean) - t;
      const Eigen::VectorXd sig = components(e.sigma);
      const Eigen::VectorXd z = err.cwiseQuotient(sig);
      tally.sum += z;
      tally.sq += z.cwiseAbs2();
      const Eigen::VectorXd b = bound(aircraft);
      tally.err2 += err.cwiseAbs2();
      tally.bound2 += b.head<6>().cwiseAbs2();
      const int oa = biasOffset(3);
      qnh_z2 +=
          std::pow((e.mean[oa + kQnhSlot] - (kQnh - kIsaPressureHpa)) / e.sigma[oa + kQnhSlot], 2);
      temp_z2 +=
          std::pow((e.mean[oa + kTemperatureSlot] - kDeltaT) / e.sigma[oa + kTemperatureSlot], 2);
      if (run == 0) {
        // radreg's own static bound for the same geometry, at the true atmosphere.
        std::vector<RadarSite> sites = sitesFor(std::nullopt);
        for (int r = 0; r < 3; ++r) sites[r].atmosphere = {kQnh, kDeltaT};
        std::vector<TruthTrack> tracks;
        for (const Aircraft& a : aircraft) {
          TruthTrack tr;
          for (int k = 0; k < kScans; ++k)
            for (std::size_t r = 0; r < kRadars.size(); ++r) {
              const Eigen::Vector3d x = a.at(kPeriod * (k + 1));
              if (sees(kRadars[r], x))
                tr.samples.push_back({static_cast<RadarIndex>(r), kPeriod * (k + 1), x});
            }
          tracks.push_back(tr);
        }
        const BiasInformation info = staticCrlbInformation(sites, tracks, AdditivePolarBias());
        const BiasEstimate crlb =
            solveBias(info, sites, referenceMask(optionsFor(sites).priors, info.dim()));
        const Eigen::VectorXd mine = components(crlb.sigma);
        for (int c = 0; c < 6; ++c)
          bound_ratio_worst = std::max(bound_ratio_worst, std::abs(mine[c] / b[c] - 1.0));
        EXPECT_NEAR(crlb.sigma[oa + kQnhSlot] / b[6], 1.0, 0.02);
        EXPECT_NEAR(crlb.sigma[oa + kTemperatureSlot] / b[7], 1.0, 0.02);
      }
      // The same reports with the true atmosphere given.
      const BiasEstimate known = registerScans(sitesFor(Atmosphere{kQnh, kDeltaT}), scans, graph);
      const Eigen::VectorXd kz =
          (components(known.mean) - t).cwiseQuotient(components(known.sigma));
      given.sq += kz.cwiseAbs2();
      // The same reports read in the ISA.
      const BiasEstimate wrong = registerScans(sitesFor(Atmosphere{}), scans, graph);
      const Eigen::VectorXd ez =
          (components(wrong.mean) - t).cwiseQuotient(components(wrong.sigma));
      isa.sum += ez;
      isa.sq += ez.cwiseAbs2();
    }
    EXPECT_LT(bound_ratio_worst, 0.02);
    const double n = kRuns;
    for (int c = 0; c < 6; ++c) {
      const double rms = std::sqrt(tally.sq[c] / n), mean = tally.sum[c] / n;
      const double eff = std::sqrt(tally.err2[c] / tally.bound2[c]);
      std::printf(
          "%s %s %s: RMS z %.3f, mean z %+.3f, RMS error / bound %.3f; ISA assumed: "
          "RMS z %.1f, mean z %+.1f\n",
          graph ? "graph" : "exact", kRadars[c / 2].id, c % 2 ? "azimuth" : "range", rms, mean, eff,
          std::sqrt(isa.sq[c] / n), isa.sum[c] / n);
      EXPECT_GT(rms, 0.7) << "component " << c << ", seeds " << kSeed << "+";
      EXPECT_LT(rms, 1.4) << "component " << c << ", seeds " << kSeed << "+";
      EXPECT_LT(std::abs(mean), 0.3) << "component " << c << ", seeds " << kSeed << "+";
      EXPECT_LT(eff, 1.3) << "component " << c << ", seeds " << kSeed << "+";
      const double rms_given = std::sqrt(given.sq[c] / n);
      std::printf("  atmosphere given: RMS z %.3f\n", rms_given);
      EXPECT_GT(rms_given, 0.7) << "component " << c << ", seeds " << kSeed << "+";
      EXPECT_LT(rms_given, 1.4) << "component " << c << ", seeds " << kSeed << "+";
    }
    std::printf("atmosphere: RMS z QNH %.3f, temperature %.3f\n", std::sqrt(qnh_z2 / n),
                std::sqrt(temp_z2 / n));
    // Ignored, the atmosphere's +15 K and 16.75 hPa are absorbed by the range biases.
    EXPECT_GT(std::sqrt(isa.sq.maxCoeff() / n), 5.0);
  }
}

// The same reports, unlabelled, each radar's plots of a scan one batch: the local trackers and
// the association front end find which are one aircraft while the biases and the atmosphere
// are still unknown (docs/model.md sec. 22, "Estimated association").
TEST(FlightLevelAcceptance, AtmosphereEstimatedWithTheAssociationEstimated) {
  const PressureAltitude pa(kQnh, kDeltaT);
  const Eigen::VectorXd t = truth();
  pipeline::Network net;
  net.sites = sitesFor(std::nullopt);
  net.priors = optionsFor(net.sites).priors;
  Tally tally;
  double qnh_z2 = 0.0, temp_z2 = 0.0;
  for (int run = 0; run < kRuns; ++run) {
    const std::uint64_t seed = kSeed + static_cast<std::uint64_t>(run);
    std::mt19937_64 rng(seed);
    const std::vector<Aircraft> aircraft = drawAircraft(rng);
    std::vector<pipeline::RadarScan> batches;
    for (const Scan& s : generate(aircraft, pa, rng))
      for (std::size_t r = 0; r < kRadars.size(); ++r) {
        pipeline::RadarScan b{s.time_s, static_cast<RadarIndex>(r), {}, {}};
        for (const Report& rep : s.reports)
          if (rep.radar == b.radar) b.reports.push_back({rep.radar, 0, rep.polar});
        batches.push_back(std::move(b));
      }
    pipeline::RecordedFeed feed(std::move(batches), {}, false);
    pipeline::Registration reg(net, std::make_shared<const AdditivePolarBias>(),
                               pipeline::RegistrationOptions{});
    reg.run(feed, true);
    reg.pipeline().finish();
    const BiasEstimate e = reg.pipeline().estimate();
    ASSERT_EQ(e.status, SolveStatus::kObservable) << toString(e.status) << ", seed " << seed;
    const Eigen::VectorXd err = components(e.mean) - t;
    const Eigen::VectorXd z = err.cwiseQuotient(components(e.sigma));
    tally.sum += z;
    tally.sq += z.cwiseAbs2();
    tally.err2 += err.cwiseAbs2();
    tally.bound2 += bound(aircraft).head<6>().cwiseAbs2();
    const int oa = biasOffset(3);
    qnh_z2 +=
        std::pow((e.mean[oa + kQnhSlot] - (kQnh - kIsaPressureHpa)) / e.sigma[oa + kQnhSlot], 2);
    temp_z2 +=
        std::pow((e.mean[oa + kTemperatureSlot] - kDeltaT) / e.sigma[oa + kTemperatureSlot], 2);
  }
  const double n = kRuns;
  for (int c = 0; c < 6; ++c) {
    const double rms = std::sqrt(tally.sq[c] / n), mean = tally.sum[c] / n;
    const double eff = std::sqrt(tally.err2[c] / tally.bound2[c]);
    std::printf("tracked %s %s: RMS z %.3f, mean z %+.3f, RMS error / bound %.3f\n",
                kRadars[c / 2].id, c % 2 ? "azimuth" : "range", rms, mean, eff);
    const std::string where = "component " + std::to_string(c) + ", seeds " +
                              std::to_string(kSeed) + " + 0.." + std::to_string(kRuns - 1);
    EXPECT_GT(rms, 0.7) << where;
    EXPECT_LT(rms, 1.4) << where;
    EXPECT_LT(std::abs(mean), 0.3) << where;
    EXPECT_LT(eff, 1.3) << where;
  }
  const double rms_qnh = std::sqrt(qnh_z2 / n), rms_temp = std::sqrt(temp_z2 / n);
  std::printf("tracked atmosphere: RMS z QNH %.3f, temperature %.3f\n", rms_qnh, rms_temp);
  EXPECT_GT(rms_qnh, 0.7);
  EXPECT_LT(rms_qnh, 1.4);
  EXPECT_GT(rms_temp, 0.7);
  EXPECT_LT(rms_temp, 1.4);
}

// One run's reports as the radars send them: CAT048 plots with a flight level (I048/090, 1/4 FL)
// and no Mode S address, so that nothing labels them. `register --asterix` on a network of 2-D
// radars with no atmosphere given takes them through the estimated association: every plot is
// used, and the estimate (atmosphere included) is observable and near the truth.
TEST(FlightLevelAcceptance, AnAsterixRecordingOfUnaddressedFlightLevelsRegisters) {
  const PressureAltitude pa(kQnh, kDeltaT);
  std::mt19937_64 rng(kSeed);
  const std::vector<Aircraft> aircraft = drawAircraft(rng);
  std::vector<pipeline::asterix::Cat048Plot> plots;
  for (const Scan& s : generate(aircraft, pa, rng))
    for (const Report& rep : s.reports) {
      pipeline::asterix::Cat048Plot a;
      a.sac = 25;
      a.sic = static_cast<std::uint8_t>(1 + rep.radar);
      a.time_of_day_s = 36000.0 + s.time_s;
      a.type = 2;  // single SSR detection
      a.range_m = rep.polar[kRange];
      a.azimuth_rad = std::fmod(rep.polar[kAzimuth] + 4.0 * kPi, 2.0 * kPi);
      a.flight_level = rep.polar[kElevation] / kFlightLevelM;
      plots.push_back(a);
    }
  const std::vector<std::uint8_t> bytes = pipeline::asterix::encodeCat048(plots);
  std::vector<pipeline::AsterixSource> sources;
  for (int r = 0; r < 3; ++r) sources.push_back({25, static_cast<std::uint8_t>(1 + r)});
  std::istringstream in(std::string(bytes.begin(), bytes.end()));
  pipeline::Network net;
  net.sites = sitesFor(std::nullopt);
  net.priors = optionsFor(net.sites).priors;
  pipeline::Recording rec = pipeline::readRecording(in, "ssr.ast", net.sites, sources, nullptr);
  EXPECT_EQ(rec.counts.plots_used, static_cast<std::int64_t>(plots.size()));
  EXPECT_FALSE(rec.labelled);
  pipeline::Registration reg(net, std::make_shared<const AdditivePolarBias>(),
                             pipeline::RegistrationOptions{});
  pipeline::RecordedFeed feed(std::move(rec.scans), {}, false, std::move(rec.north));
  reg.run(feed, false);
  reg.pipeline().finish();
  EXPECT_EQ(reg.pipeline().counts().received, static_cast<std::int64_t>(plots.size()));
  EXPECT_GT(reg.pipeline().frontEnd()->counts().used, static_cast<std::int64_t>(plots.size()) / 2);
  const BiasEstimate e = reg.pipeline().estimate();
  ASSERT_EQ(e.status, SolveStatus::kObservable) << "seed " << kSeed;
  const Eigen::VectorXd err = components(e.mean) - truth();
  for (int c = 0; c < 6; ++c)
    EXPECT_LT(std::abs(err[c]), 5.0 * components(e.sigma)[c]) << "component " << c;
  const int oa = biasOffset(3);
  EXPECT_LT(std::abs(e.mean[oa + kQnhSlot] - (kQnh - kIsaPressureHpa)),
            5.0 * e.sigma[oa + kQnhSlot]);
  EXPECT_LT(std::abs(e.mean[oa + kTemperatureSlot] - kDeltaT),
            5.0 * e.sigma[oa + kTemperatureSlot]);
}

}  // namespace
}  // namespace radreg
