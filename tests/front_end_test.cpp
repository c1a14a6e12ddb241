#include "radreg/association/front_end.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <set>

#include <functional>

#include "radreg/association/tracker.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/engine/network_estimator.hpp"
#include "radreg/graph/graph_fusion.hpp"
#include "radreg/sim/association_score.hpp"
#include "radreg/sim/monte_carlo.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "radreg/sim/simulator.hpp"
#include "test_util.hpp"

namespace radreg::association {
namespace {

const auto kModel = std::make_shared<const AdditivePolarBias>();

void expectBalanced(const FrontEndCounts& c) {
  EXPECT_EQ(c.received, c.used + c.unassociated + c.not_aligned + c.rejected());
  EXPECT_EQ(c.pending, 0);
}

// The chain of sim::runMonteCarlo's association path, with a hook before each batch.
struct Pipeline {
  sim::Scenario sc;
  std::shared_ptr<TrackLabels> truth = std::make_shared<TrackLabels>();
  AssociationFrontEnd fe;
  NetworkEstimator est;
  std::vector<association::LocalTracker> trackers;
  sim::AssociationScorer scorer;
  Pipeline(const sim::Scenario& s, AssociationOptions o, double score_from_s = 0.0)
      : sc(s),
        fe(s.sites(), kModel, o, truth),
        est(s.sites(), kModel, std::make_shared<const graph::GraphFusion>()),
        scorer(score_from_s) {
    for (std::size_t r = 0; r < s.radars.size(); ++r)
      trackers.emplace_back(s.sites()[r], association::TrackerOptions{}, 1000 * (r + 7));
  }
  /// `after_batch` sees each batch and its reports' truth labels once the front end has it.
  using AfterBatch =
      std::function<void(const std::vector<LocalTrackReport>&, const std::vector<std::uint64_t>&)>;
  void run(std::uint64_t seed, const std::function<void(double)>& before_batch = {},
           const AfterBatch& after_batch = {}) {
    const auto scans = sim::simulateRadarScans(sc, *kModel, seed);
    std::vector<LocalTrackReport> batch;
    std::vector<std::uint64_t> labels;
    std::vector<std::size_t> idx;
    for (std::size_t k = 0; k < scans.size();) {
      const double t = scans[k].time_s;
      if (before_batch) before_batch(t);
      batch.clear();
      labels.clear();
      for (; k < scans.size() && scans[k].time_s == t; ++k) {
        const auto tr =
            trackers[static_cast<std::size_t>(scans[k].radar)].scan(t, scans[k].reports, &idx);
        for (std::size_t i = 0; i < tr.size(); ++i) {
          batch.push_back(tr[i]);
          labels.push_back(scans[k].labels[idx[i]]);
        }
      }
      truth->update(batch, labels);
      const Scan aligned = fe.process(batch, est.information());
      scorer.observe(fe, batch, *truth);
      if (after_batch) after_batch(batch, labels);
      if (!aligned.reports.empty()) est.addScan(aligned);
    }
    fe.finish();
  }
};

TEST(FrontEnd, AssociatesAsynchronousBiasedRadarsAndBeatsNearestNeighbour) {
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("association-small.yaml"));
  sim::MonteCarloOptions mc;
  mc.runs = 3;
  mc.seed = 5;
  mc.time_series = false;
  mc.consistency = false;
  mc.association.mode = AssociationMode::kEstimated;
  const auto est = sim::runMonteCarlo(sc, mc);
  mc.association.mode = AssociationMode::kNearest;
  const auto nn = sim::runMonteCarlo(sc, mc);
  ASSERT_TRUE(est.association.enabled);
  ASSERT_EQ(est.association.pairs.size(), 6u);
  double nn_worst = 1.0;
  for (std::size_t p = 0; p < est.association.pairs.size(); ++p) {
    const sim::PairScore& s = est.association.pairs[p];
    // Measured: precision 100 %, recall 94-98 % (new links wait for confirmation).
    EXPECT_GE(s.precision(), 0.99) << "pair " << p << ", seed 5";
    EXPECT_GE(s.recall(), 0.90) << "pair " << p << ", seed 5";
    nn_worst = std::min(
        nn_worst, std::min(nn.association.pairs[p].precision(), nn.association.pairs[p].recall()));
  }
  EXPECT_LT(nn_worst, 0.8) << "1.5 deg of bias should defeat bias-unaware association";
  EXPECT_LT(est.association.duplicates_after, 0.2 * est.association.duplicates_before);
  EXPECT_LT(est.association.gospa_after, est.association.gospa_before);
  expectBalanced(est.association.counts);
  const auto& c = est.association.counts;
  EXPECT_EQ(c.rejected() - c.rejected_inconsistent, 0);  // the simulator sends valid reports
  EXPECT_LT(c.rejected_inconsistent, c.used / 1000);     // measured: 3 of 16000
  // The registration works from the estimated association: every component near truth.
  for (const auto& r : est.radars)
    for (const auto& comp : r.components) EXPECT_LT(comp.rms_over_sigma, 0.5) << r.id;
}

TEST(FrontEnd, CountsBadAndOutOfOrderReports) {
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("association-small.yaml"));
  AssociationFrontEnd fe(sc.sites(), kModel);
  const BiasInformation info(static_cast<int>(sc.radars.size()));
  LocalTrackReport good;
  good.time_s = 10.0;
  good.radar = 0;
  good.local_id = 1;
  good.state << 10000, 20000, 5000, 100, 0, 0;
  good.polar = Vec3(50000, 0.5, 0.1);
  std::vector<LocalTrackReport> batch = {good, good};  // the same track twice: a duplicate
  batch.push_back(good);
  batch.back().radar = 9;  // unknown radar
  batch.push_back(good);
  batch.back().local_id = 2;
  batch.back().polar[kRange] = -1.0;  // invalid
  fe.process(batch, info);
  std::vector<LocalTrackReport> late = {good};
  late[0].time_s = 5.0;  // older than what was processed
  fe.process(late, info);
  std::vector<LocalTrackReport> mixed = {good, good};
  mixed[1].time_s = 11.0;
  EXPECT_THROW(fe.process(mixed, info), InputError);
  fe.finish();
  const FrontEndCounts& c = fe.counts();
  EXPECT_EQ(c.received, 5);
  EXPECT_EQ(c.rejected_duplicate, 1);
  EXPECT_EQ(c.rejected_unknown_radar, 1);
  EXPECT_EQ(c.rejected_invalid, 1);
  EXPECT_EQ(c.rejected_out_of_order, 1);
  EXPECT_EQ(c.unassociated, 1);  // the one good report: a track seen by one radar only
  expectBalanced(c);
  AssociationOptions truth_mode;
  truth_mode.mode = AssociationMode::kTruth;
  EXPECT_THROW(AssociationFrontEnd(sc.sites(), kModel, truth_mode), InputError);  // no labels
}

TEST(FrontEnd, RecoversFromARadarOutage) {
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("association-silent.yaml"));
  Pipeline p(sc, {}, 200.0);  // R2 silent from 100 s to 160 s
  p.run(3);
  ASSERT_FALSE(p.scorer.pairScores().empty());
  for (const sim::PairScore& s : p.scorer.pairScores()) {
    EXPECT_GE(s.precision(), 0.99) << s.a << "-" << s.b;
    EXPECT_GE(s.recall(), 0.85) << s.a << "-" << s.b;
  }
  expectBalanced(p.fe.counts());
}

TEST(FrontEnd, KeepsASlowRadarsLinkThroughTwoMissedDetections) {
  // One aircraft, radar 0 every 4 s, radar 1 every 12 s; radar 1 misses it at 38 s and 50 s.
  // A track lives for 5 of its radar's learned periods, so the confirmed link survives the
  // 36 s gap (a fixed 30 s age would drop it, and the pair would be two tracks at 62 s).
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("association-small.yaml"));
  const auto sites = sc.sites();
  AssociationFrontEnd fe(sites, kModel);
  const BiasInformation info(static_cast<int>(sites.size()));
  const Vec3 p0(10000.0, 20000.0, 8000.0), v(150.0, 50.0, 0.0);
  auto report = [&](RadarIndex r, double t) {
    LocalTrackReport rep;
    rep.time_s = t;
    rep.radar = r;
    rep.local_id = 100 + static_cast<std::uint64_t>(r);
    const Vec3 p = p0 + v * t;
    rep.state << p, v;
    rep.covariance = Vec6(100, 100, 100, 5, 5, 5).cwiseAbs2().asDiagonal();
    rep.polar = polarFromEnu(p - sites[static_cast<std::size_t>(r)].position);
    return rep;
  };
  for (double t = 0.0; t <= 62.0; t += 2.0) {
    const bool r0 = static_cast<int>(t) % 4 == 0;
    const bool r1 = static_cast<int>(t) % 12 == 2 && t != 38.0 && t != 50.0;
    std::vector<LocalTrackReport> batch;
    if (r0) batch.push_back(report(0, t));
    if (r1) batch.push_back(report(1, t));
    if (!batch.empty()) fe.process(batch, info);
  }
  // At 62 s radar 1 reports again; the two tracks are one fused track (with
  // max_missed_scans = 2, i.e. 30 s, this fails: measured, two single-radar tracks).
  const auto picture = fe.picture(62.0, true);
  ASSERT_EQ(picture.size(), 1u);
  EXPECT_EQ(picture[0].members.size(), 2u);
}

TEST(FrontEnd, ReleasesLinksAfterALocalTrackerSwapsTwoIds) {
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("association-small.yaml"));
  Pipeline p(sc, {}, 170.0);
  bool swapped = false;
  p.run(4, [&](double t) {
    if (swapped || t < 120.0) return;
    // Two confirmed tracks of R1 exchange their numbers (a tracker fault).
    std::vector<std::uint64_t> ids;
    for (const auto& tr : p.trackers[0].tracks())
      if (tr.confirmed) ids.push_back(tr.id);
    ASSERT_GE(ids.size(), 2u);
    p.trackers[0].swapIds(ids[0], ids[1]);
    swapped = true;
  });
  ASSERT_TRUE(swapped);
  // 50 s later every pair is clean again: the swapped links were released and re-formed.
  ASSERT_FALSE(p.scorer.pairScores().empty());
  for (const sim::PairScore& s : p.scorer.pairScores())
    EXPECT_GE(s.precision(), 0.99) << s.a << "-" << s.b;
  expectBalanced(p.fe.counts());
}

// The aircraft labels the dynamic estimator takes: one label is never two tracks of one radar
// in a batch, and never two aircraft (each label's reports are one aircraft's, but for the
// few a misassociation gives before it is caught), also through a tracker fault that splits
// and re-forms clusters; and they persist: a handful of labels per aircraft, not one per cycle.
TEST(FrontEnd, AircraftLabelsAreStableAndNeverNameTwoAircraftAtOnce) {
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("association-small.yaml"));
  Pipeline p(sc, {});
  bool swapped = false;
  std::map<std::uint64_t, std::map<std::uint64_t, int>> truths;  // label -> truth -> reports
  std::int64_t labelled = 0, duplicates = 0;
  p.run(
      4,
      [&](double t) {
        if (swapped || t < 120.0) return;
        std::vector<std::uint64_t> ids;
        for (const auto& tr : p.trackers[0].tracks())
          if (tr.confirmed) ids.push_back(tr.id);
        ASSERT_GE(ids.size(), 2u);
        p.trackers[0].swapIds(ids[0], ids[1]);
        swapped = true;
      },
      [&](const std::vector<LocalTrackReport>& batch, const std::vector<std::uint64_t>& truth) {
        const std::vector<std::uint64_t>& labels = p.fe.batchLabels();
        ASSERT_EQ(labels.size(), batch.size());
        std::set<std::pair<RadarIndex, std::uint64_t>> seen;
        for (std::size_t k = 0; k < batch.size(); ++k) {
          if (labels[k] == kNoLabel) continue;
          ++labelled;
          if (!seen.insert({batch[k].radar, labels[k]}).second) ++duplicates;
          ++truths[labels[k]][truth[k]];
        }
      });
  ASSERT_TRUE(swapped);
  EXPECT_EQ(duplicates, 0);
  std::int64_t majority = 0;
  for (const auto& [label, by_truth] : truths) {
    int best = 0;
    for (const auto& [t, n] : by_truth) best = std::max(best, n);
    majority += best;
  }
  // Persistence: a track's first confirmed scans, before its cluster forms, carry a label of
  // their own; the labels that carry an aircraft for long are few per aircraft.
  std::set<std::uint64_t> aircraft;
  std::size_t long_lived = 0;
  for (const auto& [label, by_truth] : truths) {
    int n_label = 0;
    for (const auto& [t, n] : by_truth) {
      aircraft.insert(t);
      n_label += n;
    }
    if (n_label >= 20) ++long_lived;
  }
  std::printf(
      "%zu labels (%zu with 20 reports or more) for %zu aircraft (and clutter); %.4f of "
      "%lld labelled reports are their label's aircraft\n",
      truths.size(), long_lived, aircraft.size(), double(majority) / double(labelled),
      static_cast<long long>(labelled));
  EXPECT_GE(double(majority) / double(labelled), 0.999);
  EXPECT_LE(long_lived, 2 * aircraft.size());
}

TEST(FrontEnd, OptionsAreValidated) {
  AssociationOptions o;
  o.gate = -1.0;
  EXPECT_THROW(o.validate(), InputError);
  o = {};
  o.confirm_scans = 0;
  EXPECT_THROW(o.validate(), InputError);
  EXPECT_THROW(associationModeFromString("best"), InputError);
  EXPECT_EQ(associationModeFromString("nearest"), AssociationMode::kNearest);
}

TEST(FrontEnd, NoticesASolutionFarOutsideItsPriorAndRestartsFromIt) {
  // Precise information that puts R1's three biases 5 prior sigmas from the prior mean (a
  // diverged or locked solution): the statistic is 3 x 25 = 75, over the 1 - 1e-6 quantile of
  // chi-square(3), 30.66. One sigma on each (3) passes.
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("association-small.yaml"));
  const auto sites = sc.sites();
  const AssociationOptions o;
  auto infoAt = [&](double sigmas) {
    BiasInformation info(static_cast<int>(sites.size()));
    for (int i = 0; i < info.dim(); ++i)
      info.Y(i, i) =
          1e6 / (o.initial_bias_sigma[i % kBiasDim] * o.initial_bias_sigma[i % kBiasDim]);
    VecX b = VecX::Zero(info.dim());
    b.head<kPolarDim>() = sigmas * o.initial_bias_sigma.head<kPolarDim>();
    info.y = info.Y * b;
    return info;
  };
  LocalTrackReport r;
  r.time_s = 10.0;
  r.polar = Vec3(60e3, 0.5, 0.1);
  r.state.head<3>() = sites[0].position + enuFromPolar(r.polar);
  const std::vector<LocalTrackReport> batch = {r};
  AssociationFrontEnd calm(sites, kModel, o);
  calm.process(batch, infoAt(1.0));
  EXPECT_TRUE(calm.divergences().empty());
  EXPECT_FALSE(calm.restartPending());

  AssociationFrontEnd fe(sites, kModel, o);
  fe.process(batch, infoAt(5.0));
  ASSERT_EQ(fe.divergences().size(), 1u);
  EXPECT_EQ(fe.divergences()[0].radar, 0);
  EXPECT_NEAR(fe.divergences()[0].statistic, 75.0, 0.1);
  EXPECT_NEAR(fe.divergences()[0].threshold, 30.66, 0.01);
  EXPECT_DOUBLE_EQ(fe.divergences()[0].time_s, 10.0);
  EXPECT_TRUE(fe.restartPending());
  // Until the caller restarts its estimator the diverged information is ignored: no second
  // alarm, the gates stay at the prior.
  r.time_s = 14.0;
  fe.process(std::vector<LocalTrackReport>{r}, infoAt(5.0));
  EXPECT_EQ(fe.divergences().size(), 1u);
  fe.restarted();
  r.time_s = 18.0;
  fe.process(std::vector<LocalTrackReport>{r}, infoAt(0.5));
  EXPECT_EQ(fe.divergences().size(), 1u);
  EXPECT_FALSE(fe.restartPending());
}

TEST(FrontEnd, AForcedLockIsCaughtAndTheLoopRestarts) {
  // The joint loop started from a prior centred 5 sigma away from the true biases: the data
  // pull the solution back towards the truth and out of that prior, which the divergence test
  // notices; each run restarts (from the same prior, so it may diverge again: it is reported,
  // never applied silently).
  const sim::Scenario sc = sim::loadScenario(test::scenarioPath("association-small.yaml"));
  sim::MonteCarloOptions o;
  o.runs = 2;
  o.time_series = false;
  o.association.mode = AssociationMode::kEstimated;
  o.association.prior_mean = sc.trueBias();
  for (int i = 0; i < o.association.prior_mean.size(); ++i) {
    const int r = i / kBiasDim, k = i % kBiasDim;
    if (isOptionalComponent(k)) continue;  // not estimated
    o.association.prior_mean[i] +=
        ((3 * r + k) % 2 ? -5.0 : 5.0) * o.association.initial_bias_sigma[k];
  }
  const sim::MonteCarloSummary s = sim::runMonteCarlo(sc, o);
  EXPECT_EQ(s.association.runs_diverged, 2) << "seed " << sc.seed;
  ASSERT_FALSE(s.association.divergences_run0.empty());
  EXPECT_GT(s.association.divergences_run0[0].statistic,
            s.association.divergences_run0[0].threshold);
  // The same scenario from the right prior never alarms.
  o.association.prior_mean = VecX();
  EXPECT_EQ(sim::runMonteCarlo(sc, o).association.runs_diverged, 0);
}

// A network of 2-D radars with the atmosphere to estimate (docs/model.md sec. 22): the front
// end's prior on the atmosphere block is initial_atmosphere_sigma, the components no site
// estimates are fixed, and a track's registered position reads its flight level in the
// atmosphere the information gives, not in the sites' ISA.
TEST(FrontEnd, ReadsFlightLevelsInTheAtmosphereTheInformationGives) {
  std::vector<RadarSite> sites;
  for (int r = 0; r < 2; ++r) {
    RadarSite s{"S" + std::to_string(r), Vec3(50e3 * r, 0.0, 30.0), Vec3(40.0, 1e-3, 15.2)};
    s.measures = Measures::kRangeAzimuthHeight;
    s.flight_level = true;
    sites.push_back(s);
  }
  RadarSite atm{"atmosphere", Vec3::Zero(), Vec3::Ones()};
  atm.measures = Measures::kAtmosphere;
  sites.push_back(atm);
  const AssociationOptions o;
  const int oa = biasOffset(2);
  AssociationFrontEnd fe(sites, kModel, o);
  const MatX P0 = fe.state().P_b;
  EXPECT_DOUBLE_EQ(P0(oa + kQnhSlot, oa + kQnhSlot), 20.0 * 20.0);
  EXPECT_DOUBLE_EQ(P0(oa + kTemperatureSlot, oa + kTemperatureSlot), 15.0 * 15.0);
  EXPECT_EQ(P0(oa + kAzimuth, oa + kAzimuth), 0.0);
  EXPECT_EQ(P0(biasOffset(0) + kElevation, biasOffset(0) + kElevation), 0.0);  // the height
  EXPECT_GT(P0(biasOffset(0) + kRange, biasOffset(0) + kRange), 0.0);

  // Information that pins the atmosphere at QNH +10 hPa and +15 K, and nothing else.
  BiasInformation info(3);
  const double w = 1e6;
  info.Y(oa + kQnhSlot, oa + kQnhSlot) = info.Y(oa + kTemperatureSlot, oa + kTemperatureSlot) = w;
  info.y[oa + kQnhSlot] = w * 10.0;
  info.y[oa + kTemperatureSlot] = w * 15.0;
  LocalTrackReport r;
  r.time_s = 10.0;
  r.polar = Vec3(80e3, 0.7, 10000.0);  // pressure altitude 10 km (FL 328)
  r.state.head<3>() = commonFromPolar(sites[0], r.polar);
  fe.process(std::vector<LocalTrackReport>{r}, info);
  RadarSite warm = sites[0];
  warm.atmosphere = warm.atmosphere.shifted(AtmosphereVec(10.0, 15.0));
  const Vec3 expected = commonFromPolar(warm, r.polar);
  ASSERT_GT(expected.z() - r.state.z(), 500.0);  // what the ISA would miss
  const std::vector<FusedTrack> registered = fe.picture(10.0, true), raw = fe.picture(10.0, false);
  ASSERT_EQ(registered.size(), 1u);
  ASSERT_EQ(raw.size(), 1u);
  EXPECT_LT((registered[0].position - expected).norm(), 1e-3);
  EXPECT_LT((raw[0].position - r.state.head<3>()).norm(), 1e-6);
  const MatX P = fe.state().P_b;
  EXPECT_NEAR(P(oa + kTemperatureSlot, oa + kTemperatureSlot), 1.0 / (w + 1.0 / 225.0), 1e-12);
}

}  // namespace
}  // namespace radreg::association
