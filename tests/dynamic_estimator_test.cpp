#include "radreg/engine/dynamic_estimator.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <boost/math/distributions/chi_squared.hpp>
#include <random>

#include "radreg/engine/bounds.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/graph/graph_fusion.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "radreg/sim/simulator.hpp"
#include "test_util.hpp"

namespace radreg {
namespace {

const auto kModel = std::make_shared<const AdditivePolarBias>();

sim::Scenario paper(const char* name = "paper-4.2-L1km.yaml") {
  return sim::loadScenario(test::scenarioPath(name));
}

// Reports without noise: exactly distort(h(p), b) at the true paths.
std::vector<Scan> noiseFreeScans(const sim::Scenario& sc) {
  std::vector<Scan> out;
  for (int k = 0; k < sc.numScans(); ++k) {
    Scan s;
    s.time_s = sc.scanTime(k);
    for (std::size_t r = 0; r < sc.radars.size(); ++r)
      for (std::size_t t = 0; t < sc.targets.size(); ++t) {
        // Measured time_offset_s before the stamp (eq. 4c).
        const BiasVec b = sc.radars[r].biasAt(s.time_s);
        const Vec3 p = sc.targets[t].positionAt(s.time_s - b[kTimeOffset]);
        Vec3 y = kModel->distort(polarFromEnu(p - sc.radars[r].truePosition()), b);
        y[kAzimuth] = wrapAngle(y[kAzimuth]);
        s.reports.push_back({static_cast<RadarIndex>(r), t, y});
      }
    out.push_back(std::move(s));
  }
  return out;
}

// Re-linearised until the estimate stops moving: the noise-free fixed point is the truth.
DynamicOptions tight() {
  DynamicOptions o;
  o.relinearize_step = 1e-3;
  o.max_iterations = 10;
  return o;
}

bool loewnerGe(const MatX& A, const MatX& B, double tol) {
  const Eigen::SelfAdjointEigenSolver<MatX> eig(A - B);
  return eig.eigenvalues().minCoeff() >= -tol * B.norm();
}

TEST(StateBlockInverse, InverseWhenFullRankAndAGeneralisedInverseOtherwise) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  Mat6 L;
  for (int i = 0; i < 36; ++i) L.data()[i] = g(rng);
  const Mat6 Y = L * L.transpose() + Mat6::Identity();
  int rank = 0;
  EXPECT_LT((stateBlockInverse(Y, &rank) * Y - Mat6::Identity()).norm(), 1e-9);
  EXPECT_EQ(rank, 6);
  // Position information only (a target seen once): rank 3, and Y G Y = Y.
  Mat6 Z = Mat6::Zero();
  Z.topLeftCorner<3, 3>() = Y.topLeftCorner<3, 3>() * 1e-4;  // m^-2 scale
  const Mat6 G = stateBlockInverse(Z, &rank);
  EXPECT_EQ(rank, 3);
  EXPECT_LT((Z * G * Z - Z).norm(), 1e-9 * Z.norm());
}

TEST(TargetInformation, OneScanGivesTheStaticInformation) {
  // Velocity free and unobserved: the Schur complement must equal the position-only one.
  const sim::Scenario sc = paper("paper-4.2-L3km.yaml");
  const auto sites = sc.sites();
  const Vec3 p = sc.targets[0].positionAt(40.0);
  TruthTrack track;
  for (RadarIndex r = 0; r < 2; ++r) track.samples.push_back({r, 40.0, p});
  const BiasInformation expected = staticCrlbInformation(sites, {track}, *kModel);
  TargetInformation f(40.0);
  BiasInformation got(2);
  for (RadarIndex r = 0; r < 2; ++r) {
    Mat3 J;
    polarFromEnu(p - sites[r].position, &J);
    Mat3B Jb;
    kModel->distort(polarFromEnu(p - sites[r].position), BiasVec::Zero(), &Jb);
    const Mat3 W = sites[r].sigma.cwiseAbs2().cwiseInverse().asDiagonal();
    f.addRadarObservation(f.slot(r), J, Jb, W, Vec3::Zero());
  }
  const LocalInformation local = f.marginal();
  EXPECT_LT((local.Y - expected.Y).norm(), 1e-9 * expected.Y.norm());
}

TEST(TargetInformation, ProcessNoiseBoundLiesBetweenTheStaticAndTheStraightLineBounds) {
  const sim::Scenario sc = paper();
  const auto sites = sc.sites();
  std::vector<TruthTrack> tracks = sc.truthTracks();
  const BiasInformation st = staticCrlbInformation(sites, tracks, *kModel);
  const BiasInformation line = dynamicCrlbInformation(sites, tracks, *kModel);
  // A vanishing process noise runs the filter path (eqs. 17-20) and must give the batch
  // straight-line bound (eq. 11).
  for (TruthTrack& t : tracks) t.process_noise.base_mps2 = 1e-7;
  const BiasInformation tiny = dynamicCrlbInformation(sites, tracks, *kModel);
  EXPECT_LT((tiny.Y - line.Y).norm(), 1e-5 * line.Y.norm());
  for (TruthTrack& t : tracks) t.process_noise.base_mps2 = 0.5;
  const BiasInformation noisy = dynamicCrlbInformation(sites, tracks, *kModel);
  // The rows of the components for which `keep` holds.
  auto rows = [](const MatX& Y, bool (*keep)(int)) {
    std::vector<int> o;
    for (int i = 0; i < Y.rows(); ++i)
      if (keep(i % kBiasDim)) o.push_back(i);
    MatX out(o.size(), o.size());
    for (std::size_t a = 0; a < o.size(); ++a)
      for (std::size_t b = 0; b < o.size(); ++b) out(a, b) = Y(o[a], o[b]);
    return out;
  };
  EXPECT_TRUE(loewnerGe(line.Y, noisy.Y, 1e-9));
  // The static bound sees no time offset (eq. 4c): compared with the time offsets known.
  auto no_offset = [](int k) { return k != kTimeOffset; };
  EXPECT_TRUE(loewnerGe(rows(noisy.Y, no_offset), rows(st.Y, no_offset), 1e-9));
  // It does lose information, on the offsets (the range gains' rows, of order range^2, and
  // the time offsets', of order speed^2, would hide them in the norm).
  auto offsets = [&](const MatX& Y) { return rows(Y, [](int k) { return k < kPolarDim; }); };
  EXPECT_GT((offsets(line.Y) - offsets(noisy.Y)).norm(), 1e-3 * offsets(line.Y).norm());
}

TEST(DynamicEstimator, NoiseFreeReportsGiveTheTrueBiasesAndTheBound) {
  const sim::Scenario sc = paper();
  DynamicEstimator est(sc.sites(), kModel, tight());
  DynamicEstimator by_default(sc.sites(), kModel);
  for (const Scan& s : noiseFreeScans(sc)) {
    est.addScan(s);
    by_default.addScan(s);
  }
  const BiasEstimate e = est.estimate();
  ASSERT_EQ(e.status, SolveStatus::kObservable);
  // The default re-linearises only on moves of a sensor sigma: its leftover linearisation
  // error is a small fraction of the bound.
  const BiasEstimate d = by_default.estimate();
  for (int i = 0; i < 2 * kBiasDim; ++i)
    EXPECT_NEAR(d.mean[i], sc.trueBias()[i], 0.05 * d.sigma[i]) << i;
  const VecX truth = sc.trueBias();
  // Linearised at the truth in the end: the information is the dynamic bound's.
  const BiasEstimate bound =
      solveBias(dynamicCrlbInformation(sc.sites(), sc.truthTracks(), *kModel), sc.sites());
  for (int i = 0; i < 2 * kBiasDim; ++i) {
    EXPECT_NEAR(e.mean[i], truth[i], 1e-3 * e.sigma[i]) << i;
    EXPECT_NEAR(e.sigma[i], bound.sigma[i], 1e-3 * bound.sigma[i]) << i;
  }
  const MotionConsistency c = est.consistency();
  EXPECT_LT(c.chi2, 1e-3 * c.dof);
  EXPECT_FALSE(c.flagged) << c.briefReport();
  EXPECT_EQ(est.numTargets(), sc.targets.size());
  EXPECT_GT(est.replays(), 0);  // the first scans were linearised at zero bias
}

TEST(LinearizeReport, JacobiansMatchCentralDifferencesWithATimeOffset) {
  // Eq. 4c: the prediction distort(h(p - tau v), b); its derivatives in p, v and b.
  const RadarSite site{"R", Vec3(1000.0, -2000.0, 30.0), Vec3(50.0, 1e-3, 1e-3)};
  Vec6 x0;
  x0 << 40000.0, 60000.0, 9000.0, -180.0, 120.0, 5.0;
  const BiasVec b0 = test::bias(20.0, 2e-3, -1e-3, 2e-4, 0.4);
  const Vec3 measured(72000.0, 0.6, 0.12);
  const LinearizedReport l = linearizeReport(site, *kModel, measured, 0.0, x0, b0);
  auto predicted = [&](const Vec6& x, const BiasVec& b) {
    return kModel->distort(
        polarFromCommon(site, x.segment<3>(kPos) - b[kTimeOffset] * x.segment<3>(kVel)), b);
  };
  const Vec6 xs = (Vec6() << 1.0, 1.0, 1.0, 0.01, 0.01, 0.01).finished();
  const Mat36 num_x =
      test::numericJacobian<3, 6>([&](const Vec6& x) { return predicted(x, b0); }, x0, xs);
  const Mat3B num_b =
      test::numericJacobian<3, kBiasDim>([&](const BiasVec& b) { return predicted(x0, b); }, b0,
                                         test::bias(0.01, 1e-7, 1e-7, 1e-9, 1e-4));
  EXPECT_DOUBLE_EQ(l.tau, 0.4);
  EXPECT_LT((l.J_y_p - num_x.leftCols<3>()).norm(), 1e-6 * l.J_y_p.norm());
  EXPECT_LT((-l.tau * l.J_y_p - num_x.rightCols<3>()).norm(), 1e-6 * l.J_y_p.norm());
  for (int k = 0; k < kBiasDim; ++k)
    EXPECT_LT((l.J_y_b - num_b).col(k).norm(), 1e-6 * (1.0 + l.J_y_b.col(k).norm())) << k;
  // Absolute form (eq. 19): y~ - H x0 - H_b b0 is the residual at the linearisation point.
  const Vec3 res =
      l.y - l.J_y_p * (x0.segment<3>(kPos) - l.tau * x0.segment<3>(kVel)) - l.J_y_b * b0;
  Vec3 expected = measured - predicted(x0, b0);
  expected[kAzimuth] = wrapAngle(expected[kAzimuth]);
  EXPECT_LT((res - expected).norm(), 1e-9 * (1.0 + l.y.norm()));
}

TEST(DynamicEstimator, NoiseFreeReportsGiveTheTrueTimeOffsetAndItsBound) {
  // Radar 1's clock 0.5 s behind, with a range gain: noise-free reports pin both, and the
  // information at the truth is the dynamic bound's (eq. 4c in the estimator and the bound).
  sim::Scenario sc = paper();
  sc.radars[1].bias[kTimeOffset] = 0.5;
  sc.radars[1].bias[kRangeGain] = 2e-4;
  sc.radars[1].estimate[kTimeOffset] = sc.radars[1].estimate[kRangeGain] = true;
  DynamicOptions o = tight();
  o.priors = sc.priors();
  DynamicEstimator est(sc.sites(), kModel, o);
  for (const Scan& s : noiseFreeScans(sc)) est.addScan(s);
  const BiasEstimate e = est.estimate();
  ASSERT_EQ(e.status, SolveStatus::kObservable) << e.briefReport();
  const VecX truth = sc.trueBias();
  const BiasEstimate bound =
      solveBias(dynamicCrlbInformation(sc.sites(), sc.truthTracks(), *kModel), sc.sites(),
                referenceMask(o.priors, 2 * kBiasDim));
  for (int i = 0; i < 2 * kBiasDim; ++i) {
    EXPECT_NEAR(e.mean[i], truth[i], 1e-3 * e.sigma[i] + 1e-12) << i;
    EXPECT_NEAR(e.sigma[i], bound.sigma[i], 1e-3 * bound.sigma[i]) << i;
  }
  EXPECT_TRUE(e.applied[kBiasDim + kTimeOffset]);
  EXPECT_GT(e.sigma[kBiasDim + kTimeOffset], 0.0);
}

TEST(DynamicEstimator, ATimeOffsetIsUnobservableOnStationaryTargets) {
  // A target at rest is where it was tau ago (eq. 4c: -J v = 0): the offset is reported
  // unobservable and not applied, the other components as before.
  sim::Scenario sc = paper();
  for (sim::TargetSpec& t : sc.targets) t.velocity.setZero();
  sc.radars[1].estimate[kTimeOffset] = true;
  DynamicOptions o = tight();
  o.priors = sc.priors();
  DynamicEstimator est(sc.sites(), kModel, o);
  for (const Scan& s : noiseFreeScans(sc)) est.addScan(s);
  const BiasEstimate e = est.estimate();
  EXPECT_EQ(e.status, SolveStatus::kPartiallyObservable) << e.briefReport();
  EXPECT_FALSE(e.observable[kBiasDim + kTimeOffset]);
  EXPECT_FALSE(e.applied[kBiasDim + kTimeOffset]);
  for (const int i : {0, 1, 2, kBiasDim, kBiasDim + 1, kBiasDim + 2})
    EXPECT_TRUE(e.observable[i]) << i;
}

TEST(DynamicEstimator, TargetsThatEnterAndLeaveAreExact) {
  // Target 0 only in the first half, target 1 only in the second; one radar misses target 2
  // at every other scan (a single-radar scan still carries motion information).
  const sim::Scenario sc = paper();
  std::vector<Scan> scans = noiseFreeScans(sc);
  const std::size_t half = scans.size() / 2;
  for (std::size_t k = 0; k < scans.size(); ++k) {
    auto& reps = scans[k].reports;
    std::erase_if(reps, [&](const Report& r) {
      return (r.target == 0 && k >= half) || (r.target == 1 && k < half) ||
             (r.target == 2 && r.radar == 1 && k % 2 == 1);
    });
  }
  DynamicEstimator est(sc.sites(), kModel, tight());
  for (const Scan& s : scans) est.addScan(s);
  const BiasEstimate e = est.estimate();
  const VecX truth = sc.trueBias();
  for (int i = 0; i < 2 * kBiasDim; ++i) EXPECT_NEAR(e.mean[i], truth[i], 1e-3 * e.sigma[i]) << i;
  EXPECT_EQ(est.intake().used, est.intake().received);
}

TEST(DynamicEstimator, AReusedLabelAfterASilenceIsANewTarget) {
  // Target 0 flies until 200 s; from 400 s on, target 5 reports under label 0 (a tracker that
  // reuses its track numbers). Joined into one straight line, the two would be nonsense.
  const sim::Scenario sc = paper();
  std::vector<Scan> scans = noiseFreeScans(sc);
  for (Scan& s : scans) {
    std::erase_if(s.reports, [&](const Report& r) {
      return (r.target == 0 && s.time_s > 200.0) || (r.target == 5 && s.time_s < 400.0);
    });
    for (Report& r : s.reports)
      if (r.target == 5) r.target = 0;
  }
  DynamicOptions keep_all = tight();
  keep_all.retire_after_s = std::numeric_limits<double>::infinity();
  DynamicEstimator est(sc.sites(), kModel, tight()), joined(sc.sites(), kModel, keep_all);
  for (const Scan& s : scans) {
    est.addScan(s);
    joined.addScan(s);
  }
  EXPECT_EQ(est.retiredTargets(), 1);
  EXPECT_EQ(est.numTargets(), sc.targets.size() - 1);
  const BiasEstimate e = est.estimate();
  const VecX truth = sc.trueBias();
  for (int i = 0; i < 2 * kBiasDim; ++i) EXPECT_NEAR(e.mean[i], truth[i], 1e-2 * e.sigma[i]) << i;
  EXPECT_FALSE(est.consistency().flagged) << est.consistency().briefReport();
  // Kept as one target, the label's two aircraft do not fit one motion.
  EXPECT_EQ(joined.retiredTargets(), 0);
  EXPECT_TRUE(joined.consistency().flagged) << joined.consistency().briefReport();
}

TEST(DynamicEstimator, SameNumbersOnOneAndTwoThreads) {
  const sim::Scenario sc = paper("paper-4.2-L5km.yaml");
  std::mt19937_64 rng(11);
  const auto run = sim::simulateRun(sc, *kModel, rng);
  const auto two = graph::makeExecutor(2);
  DynamicEstimator a(sc.sites(), kModel), b(sc.sites(), kModel, {}, *two);
  for (const Scan& s : run.scans) {
    a.addScan(s);
    b.addScan(s);
  }
  const BiasEstimate ea = a.estimate(), eb = b.estimate();
  for (int i = 0; i < 2 * kBiasDim; ++i) {
    EXPECT_EQ(ea.mean[i], eb.mean[i]) << i;
    EXPECT_EQ(ea.sigma[i], eb.sigma[i]) << i;
  }
  EXPECT_EQ(a.consistency().chi2, b.consistency().chi2);
}

TEST(DynamicEstimator, EveryReportIsUsedOrCountedWithItsReason) {
  const sim::Scenario sc = paper();
  DynamicEstimator est(sc.sites(), kModel);
  Scan s;
  s.time_s = 4.0;
  s.reports = {{0, 1, Vec3(50e3, 0.1, 0.05)}, {1, 1, Vec3(50e3, 0.1, 0.05)},
               {1, 1, Vec3(50e3, 0.1, 0.05)},   // a second report of radar 1 for target 1
               {5, 1, Vec3(50e3, 0.1, 0.05)},   // no such radar
               {0, 2, Vec3(-3.0, 0.1, 0.05)},   // negative range
               {0, 3, Vec3(60e3, 0.2, 0.05)}};  // one radar only: used (motion information)
  s.references = {{1, Vec3(5000, 49000, 2500), 20.0},
                  {1, Vec3(5000, 49000, 2500), 20.0},  // a second for target 1: duplicate
                  {7, Vec3(1000, 2000, 3000), 20.0},   // alone: a target of its own, used
                  {3, Vec3(0, 0, 0), -1.0}};           // invalid sigma
  est.addScan(s);
  const IntakeCounts& c = est.intake();
  EXPECT_EQ(c.references_received, 4);
  EXPECT_EQ(c.references_used, 2);
  EXPECT_EQ(c.references_rejected_duplicate, 1);
  EXPECT_EQ(c.references_rejected_invalid, 1);
  EXPECT_NO_THROW(c.validate("intake"));
  EXPECT_EQ(c.received, 6);
  EXPECT_EQ(c.used, 3);
  EXPECT_EQ(c.rejected_duplicate, 1);
  EXPECT_EQ(c.rejected_unknown_radar, 1);
  EXPECT_EQ(c.rejected_invalid, 1);
  EXPECT_EQ(c.used + c.rejected(), c.received);
}

TEST(DynamicEstimator, BadInputNamesTheField) {
  const sim::Scenario sc = paper();
  DynamicEstimator est(sc.sites(), kModel);
  Scan s;
  s.time_s = 8.0;
  est.addScan(s);
  s.time_s = 4.0;
  try {
    est.addScan(s);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "scan.time_s");
    EXPECT_NE(std::string(e.what()).find("time order"), std::string::npos) << e.what();
  }
  DynamicOptions o;
  o.relinearize_step = 0.0;
  EXPECT_THROW(DynamicEstimator(sc.sites(), kModel, o), InputError);
}

TEST(DynamicEstimator, ConsistencyTestFlagsATurnTheModelDoesNotKnow) {
  // Noise-free data with one target turning at 3 deg/s: a straight-line model cannot fit it
  // (the residuals are the turn's, far above the noise); told about the turn, it does.
  sim::Scenario sc = paper();
  sc.targets[0].turns = {{100.0, 160.0, 3.0 * kDegToRad}};
  const std::vector<Scan> scans = noiseFreeScans(sc);
  DynamicEstimator blind(sc.sites(), kModel);
  DynamicOptions o = tight();
  o.process_noise = sc.matchedProcessNoise();
  DynamicEstimator told(sc.sites(), kModel, o);
  for (const Scan& s : scans) {
    blind.addScan(s);
    told.addScan(s);
  }
  EXPECT_TRUE(blind.consistency().flagged) << blind.consistency().briefReport();
  EXPECT_GE(blind.consistency().targets_flagged, 1);
  EXPECT_FALSE(told.consistency().flagged) << told.consistency().briefReport();
  const VecX truth = sc.trueBias();
  const BiasEstimate e = told.estimate();
  for (int i = 0; i < 2 * kBiasDim; ++i) EXPECT_NEAR(e.mean[i], truth[i], 1e-2 * e.sigma[i]) << i;
}

TEST(DynamicEstimator, AChiSquareAtItsMeanIsNeverInTheUpperTail) {
  // The consistency test counts a target's cost beyond its upper alpha-tail; it skips the
  // incomplete gamma function for a cost at or below its dof, whose tail is at least the one
  // of dof 1 (erfc(sqrt(1/2)) = 0.3173), taken as 0.3 there.
  double last = 0.0;
  for (int dof = 1; dof <= 20000; dof += dof < 100 ? 1 : 37) {
    const boost::math::chi_squared d(dof);
    const double tail = boost::math::cdf(boost::math::complement(d, static_cast<double>(dof)));
    EXPECT_GE(tail, 0.3173) << "dof " << dof;
    EXPECT_GE(tail, last) << "dof " << dof;  // and it grows with the dof, towards 1/2
    last = tail;
  }
}

}  // namespace
}  // namespace radreg
