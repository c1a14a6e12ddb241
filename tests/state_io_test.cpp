// A pipeline's saved state (pipeline/state_io.*): a run resumed from it gives what the
// uninterrupted run gives on every path and estimator, the file reads back bit for bit, and a
// state that is not one, or not this network's, is refused naming the field.
#include "radreg/pipeline/state_io.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <functional>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"

namespace radreg::pipeline {
namespace {

Network network(int radars, bool reference) {
  Network n;
  const char* ids[] = {"R1", "R2", "R3", "R4"};
  for (int r = 0; r < radars; ++r)
    n.sites.push_back({ids[r], Vec3(-2500.0 + 5000.0 * (r % 2), 4000.0 * (r / 2), 10.0 * r),
                       Vec3(50, 0.1 * kDegToRad, 0.1 * kDegToRad)});
  if (reference) {
    n.priors.resize(static_cast<std::size_t>(radars));
    n.priors[0].reference = true;
  }
  return n;
}

// Each radar's scans of straight-flying targets, every radar but the first biased; `stagger`
// gives each radar its own scan times (the asynchronous case); `per_plot` stamps each report
// when a beam turning in 4 s from north at the scan time passes it, one scan per report.
std::vector<RadarScan> radarScans(const Network& n, int scans, bool stagger, std::uint64_t seed,
                                  bool per_plot = false) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<RadarScan> out;
  for (int k = 0; k < scans; ++k)
    for (RadarIndex r = 0; r < static_cast<RadarIndex>(n.sites.size()); ++r) {
      RadarScan s;
      s.time_s = 4.0 * (k + 1) + (stagger ? 0.7 * r : 0.0);
      s.radar = r;
      const Vec3 bias =
          r == 0 ? Vec3::Zero() : Vec3(30.0 + 10 * r, -0.2 * kDegToRad, 0.2 * kDegToRad);
      std::vector<RadarScan> plots;
      for (int t = 0; t < 6; ++t) {
        auto at = [&](double time_s) {
          return Vec3(-40000.0 + 15000.0 * t + 200.0 * time_s, 30000.0 + 8000.0 * t,
                      3000.0 + 1500.0 * t);
        };
        const double north = polarFromEnu(at(s.time_s) - n.sites[r].position)[kAzimuth];
        const double time_s =
            per_plot ? s.time_s + 4.0 * (north < 0 ? north + 2 * kPi : north) / (2 * kPi)
                     : s.time_s;
        Vec3 z = polarFromEnu(at(time_s) - n.sites[r].position) + bias;
        for (int c = 0; c < 3; ++c) z[c] += n.sites[r].sigma[c] * g(rng);
        s.reports.push_back({r, static_cast<std::uint64_t>(t), z});
        s.labels.push_back(static_cast<std::uint64_t>(t));
        if (per_plot) plots.push_back({time_s, r, {s.reports.back()}, {s.labels.back()}});
      }
      if (!per_plot) out.push_back(s);
      out.insert(out.end(), plots.begin(), plots.end());
    }
  if (per_plot)
    std::stable_sort(out.begin(), out.end(),
                     [](const RadarScan& a, const RadarScan& b) { return a.time_s < b.time_s; });
  return out;
}

struct Case {
  const char* name;
  int radars;
  bool reference, direct, stagger;
  EstimatorKind kind;
  double window_s;
  bool labelled_tracks = false;  ///< The tracked path given labels, associating by them.
  bool per_plot = false;         ///< Each report at its own time (radarScans).
};

PipelineOptions optionsOf(const Case& c) {
  PipelineOptions o;
  o.estimator.kind = c.kind;
  o.direct_labels = c.direct;
  o.association.mode = c.direct || c.labelled_tracks ? association::AssociationMode::kTruth
                                                     : association::AssociationMode::kEstimated;
  o.window_s = c.window_s;
  return o;
}

void feed(Pipeline& p, const std::vector<RadarScan>& scans, std::size_t begin, std::size_t end,
          bool labels) {
  for (std::size_t i = begin; i < end; ++i) {
    RadarScan s = scans[i];
    if (!labels) s.labels.clear();
    p.addRadarScan(s);
  }
}

class Resume : public testing::TestWithParam<Case> {};

TEST_P(Resume, AResumedRunGivesTheUninterruptedRunsEstimate) {
  const Case& c = GetParam();
  const auto model = std::make_shared<const AdditivePolarBias>();
  const Network n = network(c.radars, c.reference);
  const auto scans = radarScans(n, 80, c.stagger, 11, c.per_plot);
  const std::size_t half = scans.size() / 2;

  Pipeline whole(n, model, optionsOf(c));
  const bool labels = c.direct || c.labelled_tracks;
  feed(whole, scans, 0, scans.size(), labels);
  whole.finish();

  Pipeline first(n, model, optionsOf(c));
  feed(first, scans, 0, half, labels);
  const std::string text = stateToJson(first.state());
  const PipelineState read = stateFromJson(text, "state.json");
  if (c.per_plot) {  // the state holds a revolution in progress
    ASSERT_EQ(read.revolutions.size(), n.sites.size());
    EXPECT_GT(first.counts().in_open_revolutions, 0);
    EXPECT_EQ(read.revolutions[0].stamps, association::TimeStamps::kUnknown);
  }
  EXPECT_EQ(read.track_labels.empty(), !c.labelled_tracks);
  EXPECT_EQ(stateToJson(read), text) << "the file must read back bit for bit";
  Pipeline second(n, model, optionsOf(c));
  second.restore(read);
  feed(second, scans, half, scans.size(), labels);
  second.finish();

  const BiasEstimate a = whole.estimate(), b = second.estimate();
  ASSERT_EQ(a.status, b.status);
  ASSERT_NE(a.status, SolveStatus::kNoData);
  for (int i = 0; i < a.mean.size(); ++i) {
    EXPECT_EQ(a.observable[i], b.observable[i]) << i;
    EXPECT_EQ(a.applied[i], b.applied[i]) << i;
    if (!a.observable[i] || a.sigma[i] == 0.0) continue;
    EXPECT_LE(std::abs(a.mean[i] - b.mean[i]), 1e-9 * a.sigma[i]) << c.name << " component " << i;
    EXPECT_NEAR(a.sigma[i], b.sigma[i], 1e-9 * a.sigma[i]) << i;
  }
  const IntakeCounts ia = whole.intake(), ib = second.intake();
  EXPECT_EQ(ia.received, ib.received);
  EXPECT_EQ(ia.used, ib.used);
  EXPECT_EQ(ia.rejected(), ib.rejected());
  EXPECT_EQ(whole.counts().received, second.counts().received);
  EXPECT_EQ(whole.counts().tracked, second.counts().tracked);
  EXPECT_EQ(whole.counts().window_replacements, second.counts().window_replacements);
  if (!c.direct) {
    EXPECT_GT(whole.counts().tracked, 0);
    EXPECT_EQ(whole.frontEnd()->counts().used, second.frontEnd()->counts().used);
    if (c.labelled_tracks) {
      EXPECT_GT(whole.frontEnd()->counts().used, 0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    EveryPath, Resume,
    testing::Values(
        Case{"pairwise", 2, false, true, false, EstimatorKind::kPseudo, 0.0},
        Case{"network", 4, true, true, false, EstimatorKind::kPseudo, 0.0},
        Case{"dynamic", 3, true, true, false, EstimatorKind::kDynamic, 0.0},
        Case{"dynamic_async", 3, true, true, true, EstimatorKind::kDynamic, 0.0},
        Case{"askf", 3, true, true, false, EstimatorKind::kAskf, 0.0},
        Case{"window", 2, false, true, false, EstimatorKind::kPseudo, 100.0},
        Case{"tracked", 2, false, false, false, EstimatorKind::kPseudo, 0.0},
        Case{"tracked_network", 4, true, false, true, EstimatorKind::kPseudo, 0.0},
        Case{"tracked_dynamic", 3, true, false, true, EstimatorKind::kDynamic, 0.0},
        Case{"tracked_labels", 3, false, false, true, EstimatorKind::kPseudo, 0.0, true},
        Case{"tracked_plots", 3, true, false, true, EstimatorKind::kPseudo, 0.0, false, true},
        Case{"tracked_dynamic_plots", 3, true, false, true, EstimatorKind::kDynamic, 0.0, false,
             true}),
    [](const testing::TestParamInfo<Case>& i) { return std::string(i.param.name); });

// A state of the two-radar direct run after 20 scans, as JSON.
nlohmann::json savedState(const Case& c) {
  const auto model = std::make_shared<const AdditivePolarBias>();
  Pipeline p(network(c.radars, c.reference), model, optionsOf(c));
  feed(p, radarScans(network(c.radars, c.reference), 20, false, 3), 0, 40, c.direct);
  return nlohmann::json::parse(stateToJson(p.state()));
}

void expectRefused(const std::string& text, std::initializer_list<const char*> parts) {
  try {
    (void)stateFromJson(text, "s.json");
    ADD_FAILURE() << "accepted: " << text.substr(0, 200);
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("s.json"), std::string::npos) << what;
    for (const char* p : parts) EXPECT_NE(what.find(p), std::string::npos) << what << " / " << p;
  }
}

TEST(StateIo, ARadarThatMeasuresHeightKeepsItsKindAndDatum) {
  Network n = network(2, false);
  n.sites[1].measures = Measures::kRangeAzimuthHeight;
  n.sites[1].sigma[kHeight] = 150.0;
  n.sites[1].datum = {120.0, 6373293.0, 6390702.0};
  n.priors.resize(2);
  n.priors[1].estimate = {true, true, false};
  const auto model = std::make_shared<const AdditivePolarBias>();
  PipelineOptions o;
  o.direct_labels = true;
  o.association.mode = association::AssociationMode::kTruth;
  Pipeline p(n, model, o);
  const std::string text = stateToJson(p.state());
  const PipelineState read = stateFromJson(text, "s.json");
  ASSERT_EQ(read.sites.size(), 2u);
  EXPECT_EQ(read.sites[0].measures, Measures::kRangeAzimuthElevation);
  EXPECT_TRUE(read.sites[0].datum.flat());
  EXPECT_EQ(read.sites[1].measures, Measures::kRangeAzimuthHeight);
  EXPECT_EQ(read.sites[1].datum.normal_radius_m, 6390702.0);
  EXPECT_EQ(stateToJson(read), text);
  Pipeline q(n, model, o);
  EXPECT_NO_THROW(q.restore(read));
  // The same radar measuring elevation is another network.
  Network other = n;
  other.sites[1].measures = Measures::kRangeAzimuthElevation;
  other.sites[1].sigma[kElevation] = 0.1 * kDegToRad;  // an elevation's sigma, in radians
  other.sites[1].datum = {};
  other.priors.clear();
  Pipeline r(other, model, o);
  EXPECT_THROW(r.restore(read), InputError);
}

TEST(StateIo, WhatIsNotAStateIsRefusedNamingTheField) {
  const Case c{"pairwise", 2, false, true, false, EstimatorKind::kPseudo, 0.0};
  const nlohmann::json good = savedState(c);
  EXPECT_NO_THROW((void)stateFromJson(good.dump(), "s.json"));
  expectRefused("", {"not a radreg state"});
  expectRefused("[1, 2]", {"format"});
  expectRefused(good.dump() + " {}", {"not a radreg state"});
  auto with = [&](const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json j = good;
    edit(j);
    return j.dump();
  };
  expectRefused(with([](auto& j) { j["format"] = "other"; }), {"format"});
  expectRefused(with([](auto& j) { j["version"] = 1; }), {"version", "1"});
  expectRefused(with([](auto& j) { j["extra"] = 1; }), {"extra", "not a field"});
  expectRefused(with([](auto& j) { j.erase("counts"); }), {"counts", "missing"});
  // The estimator's part is the estimator's own (RegistrationEstimator::saveState): read by it
  // when the state is restored.
  auto refusedOnRestore = [&](const std::string& text, std::initializer_list<const char*> parts) {
    Pipeline p(network(c.radars, c.reference), std::make_shared<const AdditivePolarBias>(),
               optionsOf(c));
    try {
      p.restore(stateFromJson(text, "s.json"));
      ADD_FAILURE() << "accepted: " << text.substr(0, 200);
    } catch (const InputError& e) {
      const std::string what = e.what();
      for (const char* part : parts)
        EXPECT_NE(what.find(part), std::string::npos) << what << " / " << part;
    }
  };
  refusedOnRestore(with([](auto& j) { j["estimator"]["type"] = "kalman"; }),
                   {"state.estimator.type", "kalman"});
  refusedOnRestore(with([](auto& j) { j["estimator"]["Y"][0][0] = "x"; }),
                   {"state.estimator.Y[0][0]", "must be a number"});
  refusedOnRestore(with([](auto& j) {
                     j["estimator"]["Y"][1] = {1, 2};
                   }),
                   {"state.estimator.Y[1]"});
  refusedOnRestore(with([](auto& j) { j["estimator"]["measurements"] = 1.5; }),
                   {"state.estimator.measurements", "integer"});
  refusedOnRestore(with([](auto& j) { j["estimator"].erase("y"); }),
                   {"state.estimator.y", "missing"});
  expectRefused(with([](auto& j) {
                  j["sites"][0]["position_m"] = {1, 2};
                }),
                {"sites[0].position_m", "3 values"});
  // A duplicate key and a bomb of nesting.
  const std::string body = good.dump();
  expectRefused("{\"window_s\": 5, " + body.substr(1), {"window_s", "twice"});
  expectRefused(std::string(100000, '[') + std::string(100000, ']'), {"nested deeper"});
}

// An information no data could give (a negative diagonal, an indefinite matrix) or a negative
// count: an edited or corrupted state, refused on restore by every estimator, naming the field.
TEST(StateIo, AnInformationThatIsNotOneOrANegativeCountIsRefused) {
  const auto model = std::make_shared<const AdditivePolarBias>();
  auto refusedOn = [&](const Case& c, const std::function<void(nlohmann::json&)>& edit,
                       const char* part) {
    nlohmann::json j = savedState(c);
    edit(j);
    Pipeline p(network(c.radars, c.reference), model, optionsOf(c));
    try {
      p.restore(stateFromJson(j.dump(), "s.json"));
      ADD_FAILURE() << c.name << ": accepted, expected " << part;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << c.name << ": " << e.what();
    }
  };
  const Case pair{"pairwise", 2, false, true, false, EstimatorKind::kPseudo, 0.0};
  const Case net{"network", 4, true, true, false, EstimatorKind::kPseudo, 0.0};
  const Case dyn{"dynamic", 3, true, true, false, EstimatorKind::kDynamic, 0.0};
  // R2's range (component 5 of the pair) with a negative information.
  refusedOn(
      pair, [](nlohmann::json& j) { j["estimator"]["Y"][5][5] = -1.0; },
      "estimator.Y: is not an information");
  // A symmetric pair of off-diagonal entries far beyond what its diagonal allows: indefinite.
  refusedOn(
      pair,
      [](nlohmann::json& j) {
        const double v = 100.0 * std::sqrt(j["estimator"]["Y"][5][5].get<double>() *
                                           j["estimator"]["Y"][6][6].get<double>());
        j["estimator"]["Y"][5][6] = v;
        j["estimator"]["Y"][6][5] = v;
      },
      "indefinite");
  refusedOn(
      net,
      [](nlohmann::json& j) {
        auto& Y = j["estimator"]["units"][0]["Y"];
        Y[0][0] = -Y[0][0].get<double>();
      },
      "is not an information");
  refusedOn(
      dyn,
      [](nlohmann::json& j) {
        auto& Y = j["estimator"]["targets"][0]["local"]["Y"];
        Y[0][0] = -1.0;
      },
      "is not an information");
  refusedOn(
      pair, [](nlohmann::json& j) { j["counts"]["received"] = -7; },
      "state.counts.received: must be >= 0");
  refusedOn(
      pair,
      [](nlohmann::json& j) { j["counts"]["direct"] = j["counts"]["received"].get<int>() + 1; },
      "state.counts.received: is less than");
}

TEST(StateIo, AStateOfAnotherNetworkOrSetupIsRefusedAndChangesNothing) {
  const Case c{"network", 4, true, true, false, EstimatorKind::kPseudo, 0.0};
  const auto model = std::make_shared<const AdditivePolarBias>();
  const nlohmann::json good = savedState(c);
  auto restoreInto = [&](const Network& n, const PipelineOptions& o, const nlohmann::json& j) {
    Pipeline p(n, model, o);
    p.restore(stateFromJson(j.dump(), "s.json"));
  };
  const Network n = network(4, true);
  EXPECT_NO_THROW(restoreInto(n, optionsOf(c), good));
  auto refused = [&](const Network& net, const PipelineOptions& o, const nlohmann::json& j,
                     const char* part) {
    try {
      restoreInto(net, o, j);
      ADD_FAILURE() << "accepted, expected " << part;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  Network renamed = n;
  renamed.sites[2].id = "X";
  refused(renamed, optionsOf(c), good, "state.sites[2].id");
  Network moved = n;
  moved.sites[1].position.x() += 1.0;
  refused(moved, optionsOf(c), good, "another position");
  refused(network(3, true), optionsOf(c), good, "4 radars");
  PipelineOptions dyn = optionsOf(c);
  dyn.estimator.kind = EstimatorKind::kDynamic;
  refused(n, dyn, good, "state.estimator");
  PipelineOptions tracked = optionsOf(c);
  tracked.direct_labels = false;
  tracked.association.mode = association::AssociationMode::kEstimated;
  refused(n, tracked, good, "direct path");
  PipelineOptions window = optionsOf(c);
  window.window_s = 60.0;
  refused(n, window, good, "window");
  nlohmann::json bad = good;
  bad["estimator"]["units"][0]["radars"] = {0, 9};
  refused(n, optionsOf(c), bad, "state.estimator.units[0].radars");
  bad = good;
  bad["estimator"]["units"][0]["Y"][0][1] = 12345.0;
  refused(n, optionsOf(c), bad, "symmetric");
  bad = good;
  bad["estimator"]["intake"]["used"] = 1;
  refused(n, optionsOf(c), bad, "add up");

  // Only into a fresh pipeline, and a refused state leaves it as it was.
  Pipeline used(n, model, optionsOf(c));
  feed(used, radarScans(n, 2, false, 5), 0, 8, true);
  used.flush();
  EXPECT_THROW(used.restore(stateFromJson(good.dump(), "s.json")), InputError);
  Pipeline fresh(n, model, optionsOf(c));
  bad = good;
  bad["estimator"]["units"][0]["radars"] = {0, 9};
  EXPECT_THROW(fresh.restore(stateFromJson(bad.dump(), "s.json")), InputError);
  EXPECT_EQ(fresh.estimate().status, SolveStatus::kNoData);
}

TEST(StateIo, ASavedEstimateSeedsANewRunAsItsPrior) {
  // Data of the first half as a prior, then the second half: the estimate of all the data,
  // up to the linearisation (each half is linearised at its own estimates).
  const Case c{"network", 4, true, true, false, EstimatorKind::kPseudo, 0.0};
  const auto model = std::make_shared<const AdditivePolarBias>();
  const Network n = network(4, true);
  const auto scans = radarScans(n, 80, false, 17);
  const std::size_t half = scans.size() / 2;
  Pipeline whole(n, model, optionsOf(c)), first(n, model, optionsOf(c));
  feed(whole, scans, 0, scans.size(), true);
  whole.finish();
  feed(first, scans, 0, half, true);
  first.finish();
  Network seeded = n;
  seeded.prior = posteriorPrior(first);
  EXPECT_NO_THROW(seeded.prior.validate(4 * kBiasDim));
  Pipeline second(seeded, model, optionsOf(c));
  feed(second, scans, half, scans.size(), true);
  second.finish();
  const BiasEstimate a = whole.estimate(), b = second.estimate();
  ASSERT_EQ(a.status, b.status);
  for (int i = 0; i < a.mean.size(); ++i) {
    if (a.sigma[i] == 0.0) continue;
    EXPECT_NEAR(a.mean[i], b.mean[i], 1e-3 * a.sigma[i]) << i;
    EXPECT_NEAR(a.sigma[i], b.sigma[i], 1e-3 * a.sigma[i]) << i;
  }
}

}  // namespace
}  // namespace radreg::pipeline
