// The public pipeline (pipeline/pipeline.*): the direct path hands the estimator what it would
// get by hand, the tracked path owns trackers and front end, and no report is lost silently.
#include "radreg/pipeline/pipeline.hpp"

#include <gtest/gtest.h>

#include <random>

#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"

namespace radreg::pipeline {
namespace {

Network twoRadars() {
  Network n;
  n.sites = {{"R1", Vec3(-2500, 0, 0), Vec3(50, 0.1 * kDegToRad, 0.1 * kDegToRad)},
             {"R2", Vec3(2500, 0, 0), Vec3(50, 0.1 * kDegToRad, 0.1 * kDegToRad)}};
  return n;
}

// Synchronous scans of a few straight-flying targets, R2 biased, as the reports of each radar.
std::vector<Scan> scans(int count, std::uint64_t seed) {
  const Network n = twoRadars();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  const Vec3 bias(50.0, -0.3 * kDegToRad, 0.3 * kDegToRad);
  std::vector<Scan> out;
  for (int k = 0; k < count; ++k) {
    Scan s;
    s.time_s = 4.0 * (k + 1);
    for (RadarIndex r = 0; r < 2; ++r)
      for (int t = 0; t < 6; ++t) {
        const Vec3 p(-40000.0 + 15000.0 * t + 200.0 * s.time_s, 30000.0 + 8000.0 * t,
                     3000.0 + 1500.0 * t);
        Vec3 z = polarFromEnu(p - n.sites[r].position);
        if (r == 1) z += bias;
        for (int c = 0; c < 3; ++c) z[c] += n.sites[r].sigma[c] * g(rng);
        s.reports.push_back({r, static_cast<std::uint64_t>(t), z});
      }
    out.push_back(s);
  }
  return out;
}

std::vector<RadarScan> perRadar(const Scan& s) {
  std::vector<RadarScan> out(2);
  for (RadarIndex r = 0; r < 2; ++r) {
    out[r].time_s = s.time_s;
    out[r].radar = r;
  }
  for (const Report& rep : s.reports) {
    out[rep.radar].reports.push_back(rep);
    out[rep.radar].labels.push_back(rep.target);
  }
  return out;
}

PipelineOptions direct() {
  PipelineOptions o;
  o.association.mode = association::AssociationMode::kTruth;
  o.direct_labels = true;
  return o;
}

TEST(Pipeline, DirectPathGivesTheEstimatorTheScansItWouldGetByHand) {
  const auto model = std::make_shared<const AdditivePolarBias>();
  Pipeline p(twoRadars(), model, direct());
  EXPECT_EQ(p.fusion(), Fusion::kPairwise);
  auto by_hand = makeEstimator(twoRadars(), model, EstimatorChoice{});
  for (const Scan& s : scans(40, 3)) {
    for (const RadarScan& rs : perRadar(s)) p.addRadarScan(rs);
    by_hand->addScan(s);
  }
  p.finish();
  const BiasEstimate a = p.estimate(), b = by_hand->estimate();
  ASSERT_EQ(a.status, SolveStatus::kObservable);
  for (int i = 0; i < 2 * kBiasDim; ++i) EXPECT_EQ(a.mean[i], b.mean[i]) << i;
  EXPECT_EQ(p.counts().received, 40 * 12);
  EXPECT_EQ(p.counts().direct, 40 * 12);
  EXPECT_EQ(p.estimator().intake().used, 40 * 12);
  EXPECT_EQ(p.frontEnd(), nullptr);
}

TEST(Pipeline, ARadarsReportsOfOneTimeAreOneScanHoweverTheyArrive) {
  const auto model = std::make_shared<const AdditivePolarBias>();
  Pipeline whole(twoRadars(), model, direct()), split(twoRadars(), model, direct());
  for (const Scan& s : scans(20, 5)) {
    for (const RadarScan& rs : perRadar(s)) whole.addRadarScan(rs);
    for (const RadarScan& rs : perRadar(s))  // each report alone, radars interleaved
      for (std::size_t i = 0; i < rs.reports.size(); ++i)
        split.addRadarScan({rs.time_s, rs.radar, {rs.reports[i]}, {rs.labels[i]}});
  }
  whole.finish();
  split.finish();
  for (int i = 0; i < 2 * kBiasDim; ++i)
    EXPECT_EQ(whole.estimate().mean[i], split.estimate().mean[i]);
}

TEST(Pipeline, OldReportsAreCountedNotUsed) {
  Pipeline p(twoRadars(), std::make_shared<const AdditivePolarBias>(), direct());
  const auto data = scans(3, 7);
  for (const RadarScan& rs : perRadar(data[2])) p.addRadarScan(rs);
  p.flush();
  for (const RadarScan& rs : perRadar(data[0])) p.addRadarScan(rs);  // older: refused
  for (const RadarScan& rs : perRadar(data[2])) p.addRadarScan(rs);  // the same time again
  p.finish();
  EXPECT_EQ(p.counts().received, 36);
  EXPECT_EQ(p.counts().rejected_out_of_order, 24);
  EXPECT_EQ(p.estimator().intake().received, 12);
}

TEST(Pipeline, TrackedPathOwnsTrackersAndFrontEndAndCountsEveryReport) {
  PipelineOptions o;  // estimated association
  Pipeline p(twoRadars(), std::make_shared<const AdditivePolarBias>(), o);
  ASSERT_NE(p.frontEnd(), nullptr);
  for (const Scan& s : scans(60, 11))
    for (RadarScan rs : perRadar(s)) {
      rs.labels.clear();  // unlabelled, as a tracker without truth gives them
      p.addRadarScan(rs);
    }
  p.finish();
  const PipelineCounts& c = p.counts();
  EXPECT_EQ(c.received, 60 * 12);
  EXPECT_EQ(c.tracked + c.untracked, c.received);
  EXPECT_EQ(p.frontEnd()->counts().received, c.tracked);
  const BiasEstimate e = p.estimate();
  ASSERT_EQ(e.status, SolveStatus::kObservable);
  EXPECT_NEAR(e.mean[3] - e.mean[0], 50.0, 4.0 * std::hypot(e.sigma[0], e.sigma[3]));
}

TEST(Pipeline, RefusesWhatCannotWork) {
  const auto model = std::make_shared<const AdditivePolarBias>();
  PipelineOptions askf;
  askf.estimator.kind = EstimatorKind::kAskf;  // takes labelled reports only
  EXPECT_THROW(Pipeline(twoRadars(), model, askf), InputError);
  PipelineOptions bad = direct();
  bad.association.mode = association::AssociationMode::kEstimated;
  EXPECT_THROW(Pipeline(twoRadars(), model, bad), InputError);
  Network one = twoRadars();
  one.sites[1].id = "R1";
  EXPECT_THROW(Pipeline(one, model, direct()), InputError);
  EXPECT_THROW(Pipeline(twoRadars(), nullptr, direct()), InputError);
  // Sites on the WGS-84 ellipsoid (a curved height datum) without the frame's earth centre:
  // the motion model would fit straight lines to level flight.
  Network curved = twoRadars();
  for (RadarSite& s : curved.sites) {
    s.datum.meridian_radius_m = 6373293.0;
    s.datum.normal_radius_m = 6390702.0;
  }
  PipelineOptions dynamic = direct();
  dynamic.estimator.kind = EstimatorKind::kDynamic;
  try {
    Pipeline(curved, model, dynamic);
    ADD_FAILURE() << "WGS-84 sites without an earth centre were taken";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "earth_centre_m");
  }
  curved.earth_centre_m = Vec3(0.0, 0.0, -6381990.0);
  EXPECT_NO_THROW(Pipeline(curved, model, dynamic));
  Pipeline p(twoRadars(), model, direct());
  EXPECT_THROW(p.addRadarScan({1.0, 2, {}, {}}), InputError);
  EXPECT_THROW(p.addRadarScan({1.0, 0, {Report{}}, {1, 2}}), InputError);
  EXPECT_THROW(p.addRadarScan({std::nan(""), 0, {}, {}}), InputError);
  PipelineOptions pairwise = direct();
  pairwise.estimator.fusion = Fusion::kPairwise;
  Network three = twoRadars();
  three.sites.push_back({"R3", Vec3(0, 9000, 0), Vec3(50, 0.002, 0.002)});
  EXPECT_THROW(Pipeline(three, model, pairwise), InputError);
}

}  // namespace
}  // namespace radreg::pipeline

namespace radreg::pipeline {
namespace {

TEST(Pipeline, AWindowReplacesItsEstimatorAndCountsEveryReportOnce) {
  const auto model = std::make_shared<const AdditivePolarBias>();
  PipelineOptions o = direct();
  o.window_s = 40.0;  // scans every 4 s: a younger estimator every 20 s
  Pipeline win(twoRadars(), model, o), all(twoRadars(), model, direct());
  for (const Scan& s : scans(100, 13))
    for (const RadarScan& rs : perRadar(s)) {
      win.addRadarScan(rs);
      all.addRadarScan(rs);
    }
  win.finish();
  all.finish();
  EXPECT_GE(win.counts().window_replacements, 15);
  EXPECT_EQ(win.intake().received, 100 * 12);
  EXPECT_EQ(win.intake().used, 100 * 12);
  EXPECT_LT(win.estimator().intake().received, 11 * 12);  // at most 40 s of scans
  // Less data, a larger sigma, and still an estimate of the same biases.
  for (int i = 0; i < 2 * kBiasDim; ++i) {
    if (isOptionalComponent(i % kBiasDim)) continue;  // not estimated: zero
    EXPECT_GT(win.estimate().sigma[i], all.estimate().sigma[i]) << i;
  }
  o.window_s = -1.0;
  EXPECT_THROW(Pipeline(twoRadars(), model, o), InputError);
}

}  // namespace
}  // namespace radreg::pipeline
