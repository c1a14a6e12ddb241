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
// - the same reports with the sites in one flat frame (no earth curvature) are far off;
// - the same network with radars that report the aircraft's ellipsoidal height instead of
//   elevation (computed here by its own iteration, not GeographicLib's): the range and azimuth
//   biases (6 free), consistent and at their bound (docs/model.md sec. 17).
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
constexpr int kBiases = 9;         // R2..R4
constexpr double kSigmaH = 120.0;  // m, of the radars that report height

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

// The ellipsoidal height of earth-centred x, by the fixed-point iteration on latitude.
double heightOf(const Eigen::Vector3d& x) {
  const double p = std::hypot(x.x(), x.y());
  double lat = std::atan2(x.z(), p * (1.0 - kE2)), h = 0.0;
  for (int i = 0; i < 20; ++i) {
    const double n = kA / std::sqrt(1.0 - kE2 * std::sin(lat) * std::sin(lat));
    h = p / std::cos(lat) - n;
    lat = std::atan2(x.z(), p * (1.0 - kE2 * n / (n + h)));
  }
  return h;
}

// What radar r measures of an aircraft at earth-centred x (noise-free, unbiased): range,
// azimuth and elevation, or its height with `heights`; and whether it sees it (inside 300 km,
// above 0.5 deg).
// With `k` != 1 the rays bend as over an earth k times as large: the aircraft, at its central
// angle t and height H over the sphere of mean radius sqrt(M N) at the site, is seen along the
// straight ray to the point at angle t / k and the same height over the sphere k times larger.
Eigen::Vector3d measure(const Radar& r, const Eigen::Vector3d& x, bool heights = false,
                        double k = 1.0) {
  const Eigen::Vector3d d = toLocal(r.lat, r.lon) * (x - ecef(r.lat, r.lon, r.h));
  const double az = std::atan2(d.x(), d.y());
  const double third = heights ? heightOf(x) : std::asin(d.z() / d.norm());
  if (k == 1.0) return {d.norm(), az, third};
  const double sl = std::sin(r.lat * kDeg), w2 = 1.0 - kE2 * sl * sl;
  const double R = std::sqrt(kA * (1.0 - kE2) / (w2 * std::sqrt(w2)) * kA / std::sqrt(w2));
  const Eigen::Vector2d c(std::hypot(d.x(), d.y()), d.z() + R + r.h);  // from the centre
  const double t = std::atan2(c.x(), c.y()), H = c.norm() - R;
  const double Re = k * R;
  const Eigen::Vector2d e((Re + H) * std::sin(t / k), (Re + H) * std::cos(t / k) - Re - r.h);
  return {e.norm(), az, heights ? third : std::atan2(e.y(), e.x())};
}
Eigen::Vector3d sigmaOf(const Radar& r, bool heights) {
  return heights ? Eigen::Vector3d(r.sigma[0], r.sigma[1], kSigmaH) : r.sigma;
}
// The free biases: 3 per radar R2..R4, or range and azimuth only when heights are reported.
int perRadar(bool heights) { return heights ? 2 : 3; }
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

std::vector<RadarScan> generate(const std::vector<Aircraft>& aircraft, std::mt19937_64& rng,
                                bool heights, double bend) {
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
        const Eigen::Vector3d sigma = sigmaOf(rad, heights);
        for (int c = 0; c < 3; ++c) noise[c] = sigma[c] * g(rng);
        if (!sees(rad, x)) continue;
        Eigen::Vector3d bias = rad.bias;
        if (heights) bias[2] = 0.0;
        Eigen::Vector3d z = measure(rad, x, heights, bend) + bias + noise;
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
Eigen::VectorXd bound(const std::vector<Aircraft>& aircraft, bool heights, double bend) {
  const int nr = perRadar(heights), nb = 3 * nr;
  Eigen::MatrixXd info = Eigen::MatrixXd::Zero(nb, nb);
  for (const Aircraft& a : aircraft)
    for (int k = 0; k < kScans; ++k) {
      const Eigen::Vector3d x = a.at(kPeriod * (k + 1));
      Eigen::MatrixXd A = Eigen::MatrixXd::Zero(3 + nb, 3 + nb);
      for (int r = 0; r < 4; ++r) {
        const Radar& rad = kRadars[static_cast<std::size_t>(r)];
        if (!sees(rad, x)) continue;
        Eigen::Matrix3d J;
        for (int i = 0; i < 3; ++i) {
          Eigen::Vector3d p = x, m = x;
          p[i] += 1.0;
          m[i] -= 1.0;
          Eigen::Vector3d d = measure(rad, p, heights, bend) - measure(rad, m, heights, bend);
          d[1] = wrap(d[1]);
          J.col(i) = d / 2.0;
        }
        Eigen::MatrixXd G = Eigen::MatrixXd::Zero(3, 3 + nb);
        G.leftCols(3) = J;
        if (r > 0) G.block(0, 3 + nr * (r - 1), nr, nr).setIdentity();
        const Eigen::Matrix3d W = sigmaOf(rad, heights).cwiseAbs2().cwiseInverse().asDiagonal();
        A += G.transpose() * W * G;
      }
      if (A.topLeftCorner(3, 3).determinant() <= 0.0) continue;  // seen by no radar
      info += A.bottomRightCorner(nb, nb) -
              A.bottomLeftCorner(nb, 3) * A.topLeftCorner(3, 3).inverse() * A.topRightCorner(3, nb);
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
  int diverged = 0;  ///< Runs reported diverged (docs/model.md sec. 21), nothing applied.
};

// `flat`: the sites where the frame puts them, but with the origin's axes (one flat frame).
// `heights`: the radars report height; their free biases are range and azimuth.
// `bend`: the rays bend as over a `bend` times larger earth; the library is told `told_k`.
Study run(bool flat, bool heights = false, double bend = 1.0, double told_k = 1.0) {
  const int nr = perRadar(heights), nb = 3 * nr;
  const GeodeticFrame frame({kRadars[0].lat, kRadars[0].lon, kRadars[0].h});
  Network net;
  for (const Radar& r : kRadars) {
    RadarSite s = frame.site(r.id, {r.lat, r.lon, r.h}, sigmaOf(r, heights));
    if (flat) s.axes = Mat3::Identity();
    if (heights) s.measures = Measures::kRangeAzimuthHeight;
    s.refraction_k = told_k;
    net.sites.push_back(s);
  }
  net.priors.resize(4);
  net.priors[0].reference = true;
  if (heights)
    for (RadarPrior& pr : net.priors) pr.estimate = {true, true, false};
  PipelineOptions o;
  o.direct_labels = true;
  o.association.mode = association::AssociationMode::kTruth;
  const auto model = std::make_shared<const AdditivePolarBias>();
  // The free components' indices in the network's bias vector, and their truth.
  std::vector<int> free;
  Eigen::VectorXd truth(nb);
  for (int r = 1; r < 4; ++r)
    for (int c = 0; c < nr; ++c) {
      truth[static_cast<int>(free.size())] = kRadars[static_cast<std::size_t>(r)].bias[c];
      free.push_back(kBiasDim * r + c);
    }
  Study st;
  st.sq_normalised = Eigen::VectorXd::Zero(nb);
  st.error_sum = Eigen::VectorXd::Zero(nb);
  for (int k = 0; k < kRuns; ++k) {
    std::mt19937_64 rng(kSeed + static_cast<std::uint64_t>(k));
    const auto aircraft = drawAircraft(rng);
    Pipeline p(net, model, o);
    for (const RadarScan& s : generate(aircraft, rng, heights, bend)) p.addRadarScan(s);
    p.finish();
    const BiasEstimate e = p.estimate();
    if (e.status == SolveStatus::kDiverged) {
      ++st.diverged;
      for (bool a : e.applied) EXPECT_FALSE(a) << "run " << k << " seed " << kSeed + k;
    } else {
      EXPECT_EQ(e.status, SolveStatus::kObservable) << "run " << k << " seed " << kSeed + k;
      if (e.status != SolveStatus::kObservable) continue;
    }
    Eigen::VectorXd err(nb);
    Eigen::MatrixXd P(nb, nb);
    for (int a = 0; a < nb; ++a) {
      err[a] = e.mean[free[static_cast<std::size_t>(a)]] - truth[a];
      if (free[static_cast<std::size_t>(a)] % 3 == 1) err[a] = wrap(err[a]);
      for (int b = 0; b < nb; ++b)
        P(a, b) =
            e.covariance(free[static_cast<std::size_t>(a)], free[static_cast<std::size_t>(b)]);
    }
    st.nees_sum += nees(err, P);
    ++st.runs;
    st.error_sum += err;
    const Eigen::VectorXd b = bound(aircraft, heights, bend);
    st.sq_normalised += err.cwiseQuotient(b).cwiseAbs2();
    st.worst_error_sigmas =
        std::max(st.worst_error_sigmas, err.cwiseQuotient(b).cwiseAbs().maxCoeff());
  }
  return st;
}

// Consistency (NEES) and efficiency (RMS / bound per component) of a study of kRuns runs with
// nb free biases, each tested at 1e-3 overall.
void expectAtTheBound(const Study& st, int nb, const char* what) {
  ASSERT_EQ(st.runs, kRuns);
  EXPECT_EQ(st.diverged, 0) << what;
  const boost::math::chi_squared nees_dist(static_cast<double>(nb * kRuns));
  const double lo = boost::math::quantile(nees_dist, 5e-4);
  const double hi = boost::math::quantile(boost::math::complement(nees_dist, 5e-4));
  const boost::math::chi_squared rms_dist(kRuns);
  const double tail = 1e-3 / (2.0 * nb);
  const double limit =
      std::sqrt(boost::math::quantile(boost::math::complement(rms_dist, tail)) / kRuns);
  const double floor = std::sqrt(boost::math::quantile(rms_dist, tail) / kRuns);
  std::printf("%s: mean NEES %.3f for %d dof (interval [%.3f, %.3f]); RMS / bound", what,
              st.nees_sum / kRuns, nb, lo / kRuns, hi / kRuns);
  for (int i = 0; i < nb; ++i) std::printf(" %.3f", std::sqrt(st.sq_normalised[i] / kRuns));
  std::printf(" (limits %.3f, %.3f)\n", floor, limit);
  EXPECT_GT(st.nees_sum, lo);
  EXPECT_LT(st.nees_sum, hi);
  for (int i = 0; i < nb; ++i) {
    const double ratio = std::sqrt(st.sq_normalised[i] / kRuns);
    EXPECT_LT(ratio, limit) << "component " << i;
    EXPECT_GT(ratio, floor) << "component " << i;
  }
}

TEST(GeodesyAcceptance, RadarsOnACurvedEarthReachTheBoundFromAnIndependentGenerator) {
  SCOPED_TRACE("seeds " + std::to_string(kSeed) + "..+" + std::to_string(kRuns - 1));
  expectAtTheBound(run(false), kBiases, "WGS-84 network");
}

TEST(GeodesyAcceptance, RadarsThatReportHeightReachTheBoundFromAnIndependentGenerator) {
  SCOPED_TRACE("seeds " + std::to_string(kSeed) + "..+" + std::to_string(kRuns - 1));
  expectAtTheBound(run(false, true), 3 * perRadar(true), "WGS-84 network reporting height");
}

TEST(GeodesyAcceptance, RaysBentAsOverAFourThirdsEarthReachTheBoundWhenModelled) {
  SCOPED_TRACE("seeds " + std::to_string(kSeed) + "..+" + std::to_string(kRuns - 1));
  expectAtTheBound(run(false, false, 4.0 / 3.0, 4.0 / 3.0), kBiases,
                   "WGS-84 network, 4/3 earth refraction");
}

TEST(GeodesyAcceptance, RefractionIgnoredBiasesTheElevations) {
  // The same bent rays registered as straight: the elevation biases absorb the bending (about
  // d / 8R, 0.1 deg at 200 km) and the estimate is far from its bound.
  const Study st = run(false, false, 4.0 / 3.0, 1.0);
  ASSERT_GT(st.runs, 0);
  std::printf(
      "4/3-earth reports registered with straight rays: mean NEES %.0f, worst error %.0f "
      "bounds\nmean estimate (truth in brackets):\n",
      st.nees_sum / st.runs, st.worst_error_sigmas);
  for (int r = 0; r < 3; ++r) {
    const Eigen::Vector3d e = st.error_sum.segment<3>(3 * r) / st.runs;
    const Eigen::Vector3d t = kRadars[static_cast<std::size_t>(r + 1)].bias;
    std::printf(
        "  %s  range %8.1f m (%5.1f)  azimuth %7.3f deg (%6.3f)  elevation %7.3f deg (%6.3f)\n",
        kRadars[static_cast<std::size_t>(r + 1)].id, e[0] + t[0], t[0], (e[1] + t[1]) / kDeg,
        t[1] / kDeg, (e[2] + t[2]) / kDeg, t[2] / kDeg);
  }
  EXPECT_GT(st.nees_sum / st.runs, 10.0 * kBiases);
  // Such an estimate is inconsistent with its own residuals: reported, never applied.
  std::printf("%d of %d runs reported diverged\n", st.diverged, st.runs);
  EXPECT_EQ(st.diverged, st.runs);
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
  std::printf("%d of %d runs reported diverged\n", st.diverged, st.runs);
  EXPECT_EQ(st.diverged, st.runs);
}

}  // namespace
}  // namespace radreg::pipeline
