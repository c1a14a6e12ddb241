// The pipeline on reports from a generator written apart from sim/ (its own geometry, motion,
// noise and Cramer-Rao bound, with central-difference Jacobians): an error shared by radreg's
// simulator and its estimators would cancel out in radreg's own Monte Carlo, not here.
//
// Over kRuns runs, with fixed seeds (printed on failure):
// - consistency: the sum over runs of each run's NEES is chi-square with kRuns x 6 degrees of
//   freedom if the reported covariance is right (kRuns x n with n components: 7 with a range
//   gain, 8 with a time offset too); it must lie in the two-sided 1 - 1e-3 interval;
// - efficiency: with an efficient estimator, the sum over runs of (error / the run's bound)^2 of
//   one component is chi-square with kRuns degrees of freedom; each of the n components must
//   lie within its two-sided 1 - 1e-3 / n interval (below it, the bound itself would be wrong).
#include <gtest/gtest.h>

#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <random>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "radreg/engine/statistics.hpp"
#include "radreg/pipeline/pipeline.hpp"

namespace radreg::pipeline {
namespace {

constexpr int kRuns = 100;
constexpr std::uint64_t kSeed = 20261217;
constexpr double kDeg = 3.14159265358979323846 / 180.0;

// ---- The independent generator -----------------------------------------------------------

struct Radar {
  Eigen::Vector3d site;
  Eigen::Vector3d sigma;  // m, rad, rad
  Eigen::Vector3d bias;   // m, rad, rad
  double phase_s;         // first scan time
};

struct Target {
  Eigen::Vector3d p0, v;
};

const std::vector<Radar> kRadars = {
    {{-2500.0, 0.0, 0.0}, {50.0, 0.1 * kDeg, 0.1 * kDeg}, {-30.0, 0.1 * kDeg, -0.05 * kDeg}, 4.0},
    {{2500.0, 0.0, 0.0}, {40.0, 0.12 * kDeg, 0.08 * kDeg}, {50.0, -0.3 * kDeg, 0.3 * kDeg}, 4.0}};
constexpr double kPeriod = 4.0;
constexpr int kScans = 150;
// Radar B's range gain in the studies that have one: its ranges 3e-4 too long (30 m at 100 km).
constexpr double kGainB = 3e-4;
// Radar B's time offset in the studies that have one: a report stamped t was measured 0.5 s
// earlier (A's clock is the reference: a common offset of both would move only the targets).
constexpr double kOffsetB = 0.5;

// What radar B has beyond the three offsets, in the data and in the estimate.
struct Extras {
  bool gain = false;    // range gain kGainB
  bool offset = false;  // time offset kOffsetB
  int count() const { return (gain ? 1 : 0) + (offset ? 1 : 0); }
};

// Range, azimuth from North clockwise, elevation from the horizontal: written out here, not
// taken from engine/geometry.
Eigen::Vector3d polar(const Eigen::Vector3d& d) {
  const double horizontal = std::sqrt(d.x() * d.x() + d.y() * d.y());
  return {d.norm(), std::atan2(d.x(), d.y()), std::atan2(d.z(), horizontal)};
}

std::vector<Target> drawTargets(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Target> out(12);
  for (Target& t : out) {
    const double r = 20000.0 + 80000.0 * u(rng), a = 2.0 * 3.14159265358979 * u(rng);
    t.p0 = {r * std::sin(a), r * std::cos(a), 2000.0 + 9000.0 * u(rng)};
    const double speed = 100.0 + 150.0 * u(rng), course = 2.0 * 3.14159265358979 * u(rng);
    t.v = {speed * std::sin(course), speed * std::cos(course), 0.0};
  }
  return out;
}

double wrap(double a) {
  while (a > 3.14159265358979323846) a -= 2.0 * 3.14159265358979323846;
  while (a <= -3.14159265358979323846) a += 2.0 * 3.14159265358979323846;
  return a;
}

// One run's radar scans, time-ordered; `phase2` moves radar 2's scans (asynchronous radars).
// `extras`: radar B's range gain (reported range = (1 + gain) range + bias) and time offset
// (it saw the target where it was kOffsetB before the stamp).
std::vector<RadarScan> generate(const std::vector<Target>& targets, double phase2,
                                std::mt19937_64& rng, bool labels, Extras extras = {}) {
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<RadarScan> out;
  for (int k = 0; k < kScans; ++k)
    for (int r = 0; r < 2; ++r) {
      const Radar& rad = kRadars[static_cast<std::size_t>(r)];
      RadarScan s;
      s.time_s = rad.phase_s + (r == 1 ? phase2 : 0.0) + kPeriod * k;
      s.radar = r;
      for (std::size_t t = 0; t < targets.size(); ++t) {
        const double seen = s.time_s - (r == 1 && extras.offset ? kOffsetB : 0.0);
        const Eigen::Vector3d p = targets[t].p0 + seen * targets[t].v;
        const Eigen::Vector3d truth = polar(p - rad.site);
        Eigen::Vector3d z = truth + rad.bias;
        if (r == 1 && extras.gain) z[0] += kGainB * truth[0];
        for (int c = 0; c < 3; ++c) z[c] += rad.sigma[c] * g(rng);
        z[1] = wrap(z[1]);
        Report rep;
        rep.radar = r;
        rep.polar = z;
        s.reports.push_back(rep);
        if (labels) s.labels.push_back(t);
      }
      out.push_back(s);
    }
  std::stable_sort(out.begin(), out.end(),
                   [](const RadarScan& a, const RadarScan& b) { return a.time_s < b.time_s; });
  return out;
}

// ---- Its own Cramer-Rao bounds ------------------------------------------------------------

Eigen::Matrix3d jacobian(const Eigen::Vector3d& d) {  // d polar / d position, central differences
  Eigen::Matrix3d J;
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d a = d, b = d;
    const double h = 1e-3;
    a[i] += h;
    b[i] -= h;
    Eigen::Vector3d diff = polar(a) - polar(b);
    diff[1] = wrap(diff[1]);
    J.col(i) = diff / (2.0 * h);
  }
  return J;
}

// Static: each synchronous scan's target position unknown; dynamic: each target's (p0, v)
// unknown. The biases' information is what is left once the nuisance parameters are taken out
// (Schur complement); the bound is the square root of the inverse's diagonal.
// `phase2` moves radar 2's scans as in generate() (dynamic only: the static bound needs the
// radars' reports at one time).
// `extras`: radar B's range gain is a further unknown, d(range)/d(gain) = the true range, and
// its time offset, d(polar)/d(offset) = -J v, seen only with the motion (dynamic).
Eigen::VectorXd bound(const std::vector<Target>& targets, bool dynamic, double phase2 = 0.0,
                      Extras extras = {}) {
  const int nb = 6 + extras.count();
  Eigen::MatrixXd info = Eigen::MatrixXd::Zero(nb, nb);
  for (const Target& t : targets) {
    const int nx = dynamic ? 6 : 3;
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(nx + nb, nx + nb);
    for (int k = 0; k < kScans; ++k) {
      if (!dynamic) A.setZero();
      for (int r = 0; r < 2; ++r) {
        const Radar& rad = kRadars[static_cast<std::size_t>(r)];
        const double stamp = rad.phase_s + (r == 1 ? phase2 : 0.0) + kPeriod * k;
        const double time = stamp - (r == 1 && extras.offset ? kOffsetB : 0.0);
        const Eigen::Vector3d d = t.p0 + time * t.v - rad.site;
        const Eigen::Matrix3d J = jacobian(d);
        Eigen::MatrixXd G = Eigen::MatrixXd::Zero(3, nx + nb);
        G.leftCols(3) = J;
        if (dynamic) G.middleCols(3, 3) = time * J;
        G.block(0, nx + 3 * r, 3, 3) = Eigen::Matrix3d::Identity();
        if (extras.gain && r == 1) G(0, nx + 6) = d.norm();
        if (extras.offset && r == 1 && dynamic) G.col(nx + nb - 1) = -J * t.v;
        const Eigen::Matrix3d W = rad.sigma.cwiseAbs2().cwiseInverse().asDiagonal();
        A += G.transpose() * W * G;
      }
      if (!dynamic) {
        info += A.bottomRightCorner(nb, nb) - A.bottomLeftCorner(nb, 3) *
                                                  A.topLeftCorner(3, 3).inverse() *
                                                  A.topRightCorner(3, nb);
      }
    }
    if (dynamic)
      info += A.bottomRightCorner(nb, nb) -
              A.bottomLeftCorner(nb, nx) *
                  A.topLeftCorner(nx, nx).ldlt().solve(A.topRightCorner(nx, nb));
  }
  return info.inverse().diagonal().cwiseSqrt();
}

// ---- The study ----------------------------------------------------------------------------

// The estimate in this generator's layout: range, azimuth, elevation of A, then of B, then B's
// range gain and time offset where `extras` has them. A's are not estimated.
BiasEstimate offsetsOf(const BiasEstimate& e, Extras extras = {}) {
  std::vector<int> idx = {0, 1, 2, kBiasDim, kBiasDim + 1, kBiasDim + 2};
  if (extras.gain) idx.push_back(kBiasDim + kRangeGain);
  if (extras.offset) idx.push_back(kBiasDim + kTimeOffset);
  const int n = static_cast<int>(idx.size());
  BiasEstimate out = e;
  out.mean.resize(n);
  out.sigma.resize(n);
  out.covariance.resize(n, n);
  out.observable.resize(static_cast<std::size_t>(n));
  out.applied.resize(static_cast<std::size_t>(n));
  for (int a = 0; a < n; ++a) {
    out.mean[a] = e.mean[idx[a]];
    out.sigma[a] = e.sigma[idx[a]];
    out.observable[a] = e.observable[idx[a]];
    out.applied[a] = e.applied[idx[a]];
    for (int b = 0; b < n; ++b) out.covariance(a, b) = e.covariance(idx[a], idx[b]);
  }
  return out;
}

struct Study {
  double nees_sum = 0.0;
  int nees_runs = 0;
  // Sum over runs of (error / that run's bound)^2: chi-square with kRuns degrees of freedom
  // for an efficient estimator, whatever each run's geometry.
  Eigen::VectorXd sq_normalised;
};

// `extras`: radar B's reports carry kGainB and kOffsetB, and B estimates them.
Study run(EstimatorKind kind, association::AssociationMode mode, bool direct, double phase2,
          bool dynamic_bound, Extras extras = {}) {
  Network net;
  net.sites = {{"A", kRadars[0].site, kRadars[0].sigma}, {"B", kRadars[1].site, kRadars[1].sigma}};
  if (extras.count() > 0) {
    net.priors.resize(2);
    net.priors[1].estimate[kRangeGain] = extras.gain;
    net.priors[1].estimate[kTimeOffset] = extras.offset;
  }
  net.process_noise.default_mps2 = 0.0;  // the targets fly straight lines
  PipelineOptions o;
  o.estimator.kind = kind;
  o.association.mode = mode;
  o.direct_labels = direct;
  const auto model = std::make_shared<const AdditivePolarBias>();
  const int n = 6 + extras.count();
  Eigen::VectorXd truth(n);
  truth.head<6>() << kRadars[0].bias, kRadars[1].bias;
  if (extras.gain) truth[6] = kGainB;
  if (extras.offset) truth[n - 1] = kOffsetB;
  Study st;
  st.sq_normalised = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < kRuns; ++k) {
    std::mt19937_64 rng(kSeed + static_cast<std::uint64_t>(k));
    const auto targets = drawTargets(rng);
    Pipeline p(net, model, o);
    for (const RadarScan& s :
         generate(targets, phase2, rng, mode == association::AssociationMode::kTruth, extras))
      p.addRadarScan(s);
    p.finish();
    const BiasEstimate e = offsetsOf(p.estimate(), extras);
    EXPECT_EQ(e.status, SolveStatus::kObservable) << "run " << k << " seed " << kSeed + k;
    if (e.status != SolveStatus::kObservable) continue;
    Eigen::VectorXd err = e.mean - truth;
    err[1] = wrap(err[1]);
    err[4] = wrap(err[4]);
    st.nees_sum += nees(err, e.covariance);
    ++st.nees_runs;
    st.sq_normalised +=
        err.cwiseQuotient(bound(targets, dynamic_bound, dynamic_bound ? phase2 : 0.0, extras))
            .cwiseAbs2();
  }
  return st;
}

void expectConsistentAndEfficient(const Study& st, const char* what) {
  SCOPED_TRACE(std::string(what) + ", seeds " + std::to_string(kSeed) + "..+" +
               std::to_string(kRuns - 1));
  ASSERT_EQ(st.nees_runs, kRuns);
  const int n = static_cast<int>(st.sq_normalised.size());
  const double dof = static_cast<double>(n) * kRuns;
  const boost::math::chi_squared nees_dist(dof);
  const double lo = boost::math::quantile(nees_dist, 5e-4);
  const double hi = boost::math::quantile(boost::math::complement(nees_dist, 5e-4));
  EXPECT_GT(st.nees_sum, lo) << "mean NEES " << st.nees_sum / kRuns;
  EXPECT_LT(st.nees_sum, hi) << "mean NEES " << st.nees_sum / kRuns;
  const boost::math::chi_squared rms_dist(kRuns);
  // Two-sided 1 - 1e-3 / n for each of the n components.
  const double tail = 1e-3 / (2.0 * n);
  const double q = boost::math::quantile(boost::math::complement(rms_dist, tail));
  const double q_lo = boost::math::quantile(rms_dist, tail);
  const double limit = std::sqrt(q / kRuns);
  const double floor = std::sqrt(q_lo / kRuns);
  std::printf("%s: mean NEES %.3f (interval [%.3f, %.3f]); RMS / bound", what, st.nees_sum / kRuns,
              lo / kRuns, hi / kRuns);
  for (int i = 0; i < n; ++i) std::printf(" %.3f", std::sqrt(st.sq_normalised[i] / kRuns));
  std::printf(" (limits %.3f, %.3f)\n", floor, limit);
  for (int i = 0; i < n; ++i) {
    const double ratio = std::sqrt(st.sq_normalised[i] / kRuns);
    EXPECT_LT(ratio, limit) << "component " << i << ": RMS / bound " << ratio;
    // An estimator below the bound is unbiased only if the bound is wrong: a check of the bound.
    EXPECT_GT(ratio, floor) << "component " << i << ": RMS / bound " << ratio;
  }
}

// Radar B's ranges 3e-4 too long as well as offset: its gain is told from its offset by the
// targets' spread in range (20 to 100 km), and both reach the generator's own bound.
TEST(PipelineAcceptance, ARangeGainReachesTheStaticBound) {
  expectConsistentAndEfficient(run(EstimatorKind::kPseudo, association::AssociationMode::kTruth,
                                   true, 0.0, false, {true, false}),
                               "pseudo, labels, direct, range gain");
}

TEST(PipelineAcceptance, ARangeGainReachesTheDynamicBound) {
  expectConsistentAndEfficient(run(EstimatorKind::kDynamic, association::AssociationMode::kTruth,
                                   true, 0.0, true, {true, false}),
                               "dynamic, labels, direct, range gain");
}

// Radar B's clock 0.5 s behind as well: the time offset is seen through the targets' motion
// (-J v, eq. 4c), which only the dynamic estimator carries; with the gain and the offsets it
// reaches the generator's own dynamic bound.
TEST(PipelineAcceptance, ATimeOffsetAndARangeGainReachTheDynamicBound) {
  expectConsistentAndEfficient(run(EstimatorKind::kDynamic, association::AssociationMode::kTruth,
                                   true, 0.0, true, {true, true}),
                               "dynamic, labels, direct, range gain, time offset");
}

// The same with B's scans 2 s after A's (asynchronous radars): no two reports share a time.
TEST(PipelineAcceptance, ATimeOffsetOfAsynchronousRadarsReachesTheDynamicBound) {
  expectConsistentAndEfficient(run(EstimatorKind::kDynamic, association::AssociationMode::kTruth,
                                   true, 2.0, true, {false, true}),
                               "dynamic, labels, direct, asynchronous, time offset");
}

TEST(PipelineAcceptance, LabelledReportsReachTheStaticBound) {
  expectConsistentAndEfficient(
      run(EstimatorKind::kPseudo, association::AssociationMode::kTruth, true, 0.0, false),
      "pseudo, labels, direct");
}

TEST(PipelineAcceptance, UnlabelledReportsAssociatedByTheFrontEndReachTheStaticBound) {
  // Local trackers and the front end decide the association; they miss a track's first
  // cycles (a few percent of the reports), which the bound's tolerance has room for.
  expectConsistentAndEfficient(
      run(EstimatorKind::kPseudo, association::AssociationMode::kEstimated, false, 0.0, false),
      "pseudo, estimated association");
}

TEST(PipelineAcceptance, AsynchronousUnlabelledRadarsGiveAnHonestSigma) {
  // Radar B scans 2 s after A: the front end aligns each pair of reports by predicting the
  // older one, whose uncertainty the estimator must carry. No bound of this generator's applies
  // to that (its static bound needs reports at one time), so only the sigma is checked.
  const Study st =
      run(EstimatorKind::kPseudo, association::AssociationMode::kEstimated, false, 2.0, false);
  SCOPED_TRACE("seeds " + std::to_string(kSeed) + "..+" + std::to_string(kRuns - 1));
  ASSERT_EQ(st.nees_runs, kRuns);
  const boost::math::chi_squared nees_dist(6.0 * kRuns);
  std::printf("pseudo, estimated association, asynchronous: mean NEES %.3f\n", st.nees_sum / kRuns);
  EXPECT_GT(st.nees_sum, boost::math::quantile(nees_dist, 5e-4));
  EXPECT_LT(st.nees_sum, boost::math::quantile(boost::math::complement(nees_dist, 5e-4)));
}

// Each radar's scan alone at its own time, two radars, no prior: the dynamic estimator starts
// from information that is round-off in some directions. From the first scan on, every
// component it reports must lie within 4 sigma of the truth, angles wrapped, and nothing may be
// applied that is not observable.
TEST(PipelineAcceptance, DynamicEstimatorOnAsynchronousScansReportsOnlyWhatItKnows) {
  Network net;
  net.sites = {{"A", kRadars[0].site, kRadars[0].sigma}, {"B", kRadars[1].site, kRadars[1].sigma}};
  net.process_noise.default_mps2 = 0.0;
  PipelineOptions o;
  o.estimator.kind = EstimatorKind::kDynamic;
  o.association.mode = association::AssociationMode::kTruth;
  o.direct_labels = true;  // labels; each radar's scan its own batch
  Eigen::VectorXd truth(6);
  truth << kRadars[0].bias, kRadars[1].bias;
  int checked = 0, worst_run = -1;
  double worst = 0.0;
  for (int k = 0; k < 20; ++k) {
    std::mt19937_64 rng(kSeed + 1000 + static_cast<std::uint64_t>(k));
    const auto targets = drawTargets(rng);
    Pipeline p(net, std::make_shared<const AdditivePolarBias>(), o);
    for (const RadarScan& s : generate(targets, 2.0, rng, true)) {
      p.addRadarScan(s);
      p.flush();
      const BiasEstimate e = offsetsOf(p.estimate());
      for (int i = 0; i < 6; ++i) {
        if (!e.observable[i]) {
          EXPECT_FALSE(e.applied[i]) << "run " << k << " t " << s.time_s << " component " << i;
          continue;
        }
        if (i % 3 == kAzimuth) {
          EXPECT_TRUE(e.mean[i] > -kPi && e.mean[i] <= kPi) << "run " << k << " " << e.mean[i];
        }
        const double z = std::abs(wrap(e.mean[i] - truth[i])) / e.sigma[i];
        if (z > worst) {
          worst = z;
          worst_run = k;
        }
        ++checked;
      }
    }
  }
  std::printf("dynamic, labels, each radar's scan alone: %d checks, worst |error| / sigma %.2f\n",
              checked, worst);
  // 20 runs x 300 batches x 6 components, strongly correlated in time: a 4-sigma excursion of a
  // consistent estimate has probability 6e-5 per check.
  EXPECT_LT(worst, 4.0) << "run " << worst_run << " (seed " << kSeed + 1000 + worst_run << ")";
  EXPECT_GT(checked, 20 * 250 * 6);
}

TEST(PipelineAcceptance, DynamicEstimatorOnLabelledReportsReachesTheDynamicBound) {
  expectConsistentAndEfficient(
      run(EstimatorKind::kDynamic, association::AssociationMode::kTruth, true, 0.0, true),
      "dynamic, labels, direct");
}

// Without labels: the front end's aircraft labels on the radars' own plots (docs/model.md sec.
// 12.8). The local trackers miss each track's first scans, which the tolerance has room for.
TEST(PipelineAcceptance, DynamicEstimatorOnUnlabelledReportsReachesTheDynamicBound) {
  expectConsistentAndEfficient(
      run(EstimatorKind::kDynamic, association::AssociationMode::kEstimated, false, 0.0, true),
      "dynamic, estimated association");
}

TEST(PipelineAcceptance, DynamicEstimatorOnUnlabelledAsynchronousRadarsReachesTheDynamicBound) {
  expectConsistentAndEfficient(
      run(EstimatorKind::kDynamic, association::AssociationMode::kEstimated, false, 2.0, true),
      "dynamic, estimated association, asynchronous");
}

}  // namespace
}  // namespace radreg::pipeline
