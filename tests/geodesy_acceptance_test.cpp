// Radars on WGS-84 sites 150-250 km apart, registered from reports of a generator written apart
// from sim/ and from the engine's geometry: earth-centred coordinates, each radar's own
// east-north-up axes, range, azimuth and elevation, and the Cramer-Rao bound, all by hand here.
// The library is told only the sites (GeodeticFrame) and gets the reports.
//
// Over kRuns runs, with fixed seeds (printed on failure):
// - consistency: the sum over runs of the NEES is chi-square with kRuns x 9 degrees of freedom
//   (R1 is the reference; R2-R4 have three biases each); it must lie in the two-sided
//   1 - 1e-3 interval;
// - efficiency: the sum over runs of (error / the run's bound)^2 of one component is
//   chi-square with kRuns degrees of freedom, inside its two-sided 1 - 1e-3 / 9 interval;
// - the same reports with the sites in one flat frame (no earth curvature) are far off.
#include <gtest/gtest.h>

#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>

#include <Eigen/LU>

#include "radreg/engine/statistics.hpp"
#include "radreg/pipeline/geodesy.hpp"
#include "radreg/pipeline/pipeline.hpp"

namespace radreg::pipeline {
namespace {

constexpr int kRuns = 100;
constexpr std::uint64_t kSeed = 20261218;
constexpr double kPi = 3.14159265358979323846, kDeg = kPi / 180.0;
constexpr int kScans = 100;
constexpr double kPeriod = 5.0;
constexpr int kBiases = 9;  // R2..R4

// ---- The independent generator -----------------------------------------------------------

constexpr double kA = 6378137.0, kF = 1.0 / 298.257223563, kE2 = kF * (2.0 - kF);

Eigen::Vector3d ecef(double lat_deg, double lon_deg, double h) {
  const double lat = lat_deg * kDeg, lon = lon_deg * kDeg;
  const double n = kA / std::sqrt(1.0 - kE2 * std::sin(lat) * std::sin(lat));
  return {(n + h) * std::cos(lat) * std::cos(lon), (n + h) * std::cos(lat) * std::sin(lon),
          (n * (1.0 - kE2) + h) * std::sin(lat)};
}

// Rows: east, north, up at (lat, lon): turns an earth-centred vector into local components.
Eigen::Matrix3d toLocal(double lat_deg, double lon_deg) {
  const double lat = lat_deg * kDeg, lon = lon_deg * kDeg;
  Eigen::Matrix3d m;
  m << -std::sin(lon), std::cos(lon), 0.0,  //
      -std::sin(lat) * std::cos(lon), -std::sin(lat) * std::sin(lon), std::cos(lat),
      std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat);
  return m;
}

struct Radar {
  const char* id;
  double lat, lon, h;
  Eigen::Vector3d sigma, bias;  // m, rad, rad
};

const std::vector<Radar> kRadars = {
    {"R1", 48.354, 11.786, 520.0, {40.0, 0.06 * kDeg, 0.08 * kDeg}, {0.0, 0.0, 0.0}},
    {"R2",
     50.033,
     8.571,
     140.0,
     {40.0, 0.06 * kDeg, 0.08 * kDeg},
     {60.0, 0.15 * kDeg, -0.05 * kDeg}},
    {"R3",
     49.499,
     11.078,
     380.0,
     {40.0, 0.06 * kDeg, 0.08 * kDeg},
     {-45.0, -0.2 * kDeg, 0.07 * kDeg}},
    {"R4",
     48.690,
     9.222,
     420.0,
     {40.0, 0.06 * kDeg, 0.08 * kDeg},
     {30.0, 0.1 * kDeg, 0.04 * kDeg}}};

// What radar r measures of an aircraft at earth-centred x (noise-free, unbiased), and whether
// it sees it (inside 300 km, above 0.5 deg).
Eigen::Vector3d measure(const Radar& r, const Eigen::Vector3d& x) {
  const Eigen::Vector3d d = toLocal(r.lat, r.lon) * (x - ecef(r.lat, r.lon, r.h));
  return {d.norm(), std::atan2(d.x(), d.y()), std::asin(d.z() / d.norm())};
}
bool sees(const Radar& r, const Eigen::Vector3d& x) {
  const Eigen::Vector3d z = measure(r, x);
  return z[0] < 300e3 && z[2] > 0.5 * kDeg;
}

struct Aircraft {
  double lat0, lon0, h, dlat, dlon;  // deg, deg, m, deg/s, deg/s
  Eigen::Vector3d at(double t) const { return ecef(lat0 + dlat * t, lon0 + dlon * t, h); }
};

std::vector<Aircraft> drawAircraft(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Aircraft> out(10);
  for (Aircraft& a : out) {
    a.lat0 = 48.0 + 2.2 * u(rng);
    a.lon0 = 8.5 + 3.5 * u(rng);
    a.h = 4000.0 + 7000.0 * u(rng);
    const double speed = 150.0 + 100.0 * u(rng), course = 2.0 * kPi * u(rng);
    a.dlat = speed * std::cos(course) / 111e3;
    a.dlon = speed * std::sin(course) / (111e3 * std::cos(a.lat0 * kDeg));
  }
  return out;
}

double wrap(double a) {
  while (a > kPi) a -= 2.0 * kPi;
  while (a <= -kPi) a += 2.0 * kPi;
  return a;
}

std::vector<RadarScan> generate(const std::vector<Aircraft>& aircraft, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<RadarScan> out;
  for (int k = 0; k < kScans; ++k)
    for (int r = 0; r < 4; ++r) {
      const Radar& rad = kRadars[static_cast<std::size_t>(r)];
      RadarScan s;
      s.time_s = kPeriod * (k + 1);
      s.radar = r;
      for (std::size_t a = 0; a < aircraft.size(); ++a) {
        const Eigen::Vector3d x = aircraft[a].at(s.time_s);
        Eigen::Vector3d noise;
        for (int c = 0; c < 3; ++c) noise[c] = rad.sigma[c] * g(rng);
        if (!sees(rad, x)) continue;
        Eigen::Vector3d z = measure(rad, x) + rad.bias + noise;
        z[1] = wrap(z[1]);
        s.reports.push_back({r, 0, z});
        s.labels.push_back(a);
      }
      out.push_back(s);
    }
  return out;
}

// The static bound: per scan, each aircraft's position unknown (3 parameters, earth-centred),
// the biases of R2..R4 (R1 is the reference); Jacobians by central differences of measure().
Eigen::VectorXd bound(const std::vector<Aircraft>& aircraft) {
  Eigen::MatrixXd info = Eigen::MatrixXd::Zero(kBiases, kBiases);
  for (const Aircraft& a : aircraft)
    for (int k = 0; k < kScans; ++k) {
      const Eigen::Vector3d x = a.at(kPeriod * (k + 1));
      Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3 + kBiases, 3 + kBiases);
      for (int r = 0; r < 4; ++r) {
        const Radar& rad = kRadars[static_cast<std::size_t>(r)];
        if (!sees(rad, x)) continue;
        Eigen::Matrix3d J;
        for (int i = 0; i < 3; ++i) {
          Eigen::Vector3d p = x, m = x;
          p[i] += 1.0;
          m[i] -= 1.0;
          Eigen::Vector3d d = measure(rad, p) - measure(rad, m);
          d[1] = wrap(d[1]);
          J.col(i) = d / 2.0;
        }
        Eigen::MatrixXd G = Eigen::MatrixXd::Zero(3, 3 + kBiases);
        G.leftCols(3) = J;
        if (r > 0) G.block(0, 3 + 3 * (r - 1), 3, 3) = Eigen::Matrix3d::Identity();
        const Eigen::Matrix3d W = rad.sigma.cwiseAbs2().cwiseInverse().asDiagonal();
        A += G.transpose() * W * G;
      }
      if (A.topLeftCorner(3, 3).determinant() <= 0.0) continue;  // seen by no radar
      info += A.bottomRightCorner(kBiases, kBiases) - A.bottomLeftCorner(kBiases, 3) *
                                                          A.topLeftCorner(3, 3).inverse() *
                                                          A.topRightCorner(3, kBiases);
    }
  return info.inverse().diagonal().cwiseSqrt();
}

// ---- The study ----------------------------------------------------------------------------

struct Study {
  double nees_sum = 0.0;
  int runs = 0;
  Eigen::VectorXd sq_normalised = Eigen::VectorXd::Zero(kBiases);
  Eigen::VectorXd error_sum = Eigen::VectorXd::Zero(kBiases);  // m, rad, rad
  double worst_error_sigmas = 0.0;
};

// `flat`: the sites where the frame puts them, but with the origin's axes (one flat frame).
Study run(bool flat) {
  const GeodeticFrame frame({kRadars[0].lat, kRadars[0].lon, kRadars[0].h});
  Network net;
  for (const Radar& r : kRadars) {
    RadarSite s = frame.site(r.id, {r.lat, r.lon, r.h}, r.sigma);
    if (flat) s.axes = Mat3::Identity();
    net.sites.push_back(s);
  }
  net.priors.resize(4);
  net.priors[0].reference = true;
  PipelineOptions o;
  o.direct_labels = true;
  o.association.mode = association::AssociationMode::kTruth;
  const auto model = std::make_shared<const AdditivePolarBias>();
  Eigen::VectorXd truth(kBiases);
  truth << kRadars[1].bias, kRadars[2].bias, kRadars[3].bias;
  Study st;
  for (int k = 0; k < kRuns; ++k) {
    std::mt19937_64 rng(kSeed + static_cast<std::uint64_t>(k));
    const auto aircraft = drawAircraft(rng);
    Pipeline p(net, model, o);
    for (const RadarScan& s : generate(aircraft, rng)) p.addRadarScan(s);
    p.finish();
    const BiasEstimate e = p.estimate();
    EXPECT_EQ(e.status, SolveStatus::kObservable) << "run " << k << " seed " << kSeed + k;
    if (e.status != SolveStatus::kObservable) continue;
    Eigen::VectorXd err = e.mean.tail(kBiases) - truth;
    for (int i = 1; i < kBiases; i += 3) err[i] = wrap(err[i]);
    st.nees_sum += nees(err, e.covariance.bottomRightCorner(kBiases, kBiases));
    ++st.runs;
    st.error_sum += err;
    const Eigen::VectorXd b = bound(aircraft);
    st.sq_normalised += err.cwiseQuotient(b).cwiseAbs2();
    st.worst_error_sigmas =
        std::max(st.worst_error_sigmas, err.cwiseQuotient(b).cwiseAbs().maxCoeff());
  }
  return st;
}

TEST(GeodesyAcceptance, RadarsOnACurvedEarthReachTheBoundFromAnIndependentGenerator) {
  SCOPED_TRACE("seeds " + std::to_string(kSeed) + "..+" + std::to_string(kRuns - 1));
  const Study st = run(false);
  ASSERT_EQ(st.runs, kRuns);
  const boost::math::chi_squared nees_dist(static_cast<double>(kBiases * kRuns));
  const double lo = boost::math::quantile(nees_dist, 5e-4);
  const double hi = boost::math::quantile(boost::math::complement(nees_dist, 5e-4));
  const boost::math::chi_squared rms_dist(kRuns);
  const double limit =
      std::sqrt(boost::math::quantile(boost::math::complement(rms_dist, 1e-3 / 18.0)) / kRuns);
  const double floor = std::sqrt(boost::math::quantile(rms_dist, 1e-3 / 18.0) / kRuns);
  std::printf("WGS-84 network: mean NEES %.3f (interval [%.3f, %.3f]); RMS / bound",
              st.nees_sum / kRuns, lo / kRuns, hi / kRuns);
  for (int i = 0; i < kBiases; ++i) std::printf(" %.3f", std::sqrt(st.sq_normalised[i] / kRuns));
  std::printf(" (limits %.3f, %.3f)\n", floor, limit);
  EXPECT_GT(st.nees_sum, lo);
  EXPECT_LT(st.nees_sum, hi);
  for (int i = 0; i < kBiases; ++i) {
    const double ratio = std::sqrt(st.sq_normalised[i] / kRuns);
    EXPECT_LT(ratio, limit) << "component " << i;
    EXPECT_GT(ratio, floor) << "component " << i;
  }
}

TEST(GeodesyAcceptance, OneFlatFrameForTheSameReportsIsFarOff) {
  const Study st = run(true);
  ASSERT_GT(st.runs, 0);
  std::printf("the same reports in one flat frame: mean NEES %.0f, worst error %.0f bounds\n",
              st.nees_sum / st.runs, st.worst_error_sigmas);
  std::printf("mean error of the flat frame (truth in brackets):\n");
  for (int r = 0; r < 3; ++r) {
    const Eigen::Vector3d e = st.error_sum.segment<3>(3 * r) / st.runs;
    const Eigen::Vector3d t = kRadars[static_cast<std::size_t>(r + 1)].bias;
    std::printf(
        "  %s  range %8.1f m (%5.1f)  azimuth %7.3f deg (%6.3f)  elevation %7.3f deg (%6.3f)\n",
        kRadars[static_cast<std::size_t>(r + 1)].id, e[0], t[0], e[1] / kDeg, t[1] / kDeg,
        e[2] / kDeg, t[2] / kDeg);
  }
  EXPECT_GT(st.nees_sum / st.runs, 100.0 * kBiases);
}

}  // namespace
}  // namespace radreg::pipeline
