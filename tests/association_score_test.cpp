#include "radreg/sim/association_score.hpp"

#include <gtest/gtest.h>

#include <set>

#include "radreg/association/front_end.hpp"
#include "radreg/association/local_track.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"

namespace radreg::sim {
namespace {

using association::AssociationFrontEnd;
using association::LocalTrackReport;
using association::TrackLabels;

const auto kModel = std::make_shared<const AdditivePolarBias>();

std::vector<RadarSite> twoSites() {
  return {{"R1", Vec3(0.0, 0.0, 0.0), Vec3(30.0, 0.05 * kDegToRad, 0.05 * kDegToRad)},
          {"R2", Vec3(20000.0, 0.0, 0.0), Vec3(30.0, 0.05 * kDegToRad, 0.05 * kDegToRad)}};
}

// Two aircraft 40 km apart, each held by one local track of each radar, both radars reporting
// every 4 s without noise: the front end confirms each pair after confirm_scans cycles (its
// gates are wide at first, so the pairs are not "isolated" yet) and keeps it.
struct TwoAircraft {
  std::vector<RadarSite> sites = twoSites();
  AssociationFrontEnd fe{sites, kModel};
  std::vector<LocalTrackReport> batchAt(double t) const {
    std::vector<LocalTrackReport> batch;
    for (RadarIndex r = 0; r < 2; ++r)
      for (int a = 0; a < 2; ++a) {
        const Vec3 v(150.0, 0.0, 0.0);
        const Vec3 p = Vec3(-10000.0 + 40000.0 * a, 50000.0, 8000.0) + v * t;
        LocalTrackReport rep;
        rep.time_s = t;
        rep.radar = r;
        rep.local_id = 100 * static_cast<std::uint64_t>(r + 1) + static_cast<std::uint64_t>(a);
        rep.state << p, v;
        rep.covariance = Vec6(50, 50, 50, 5, 5, 5).cwiseAbs2().asDiagonal();
        rep.polar = polarFromEnu(p - sites[static_cast<std::size_t>(r)].position);
        batch.push_back(rep);
      }
    return batch;
  }
};

// Known answers: N cycles, two aircraft, links confirmed from the third cycle on (confirm_scans
// 3). True labels: 2 true links per cycle from the third, 2 missed in each of the first two.
// Radar 2's labels exchanged: the same decisions are 2 false links per cycle, and both of
// radar 2's tracks miss their real partner in every cycle.
TEST(AssociationScorer, CountsTrueFalseAndMissedLinksOfTheFrontEndsDecisions) {
  constexpr int kCycles = 10;
  TwoAircraft right, swapped;
  TrackLabels truth, wrong;
  AssociationScorer s_right, s_wrong(20.0);
  const BiasInformation info(2);
  for (int k = 0; k < kCycles; ++k) {
    const double t = 4.0 * k;
    const auto batch = right.batchAt(t);
    truth.update(batch, std::vector<std::uint64_t>{7, 8, 7, 8});
    wrong.update(batch, std::vector<std::uint64_t>{7, 8, 8, 7});
    right.fe.process(batch, info);
    swapped.fe.process(batch, info);
    s_right.observe(right.fe, batch, truth);
    s_right.observe(right.fe, batch, truth);  // the same batch again is not a new cycle
    s_wrong.observe(swapped.fe, batch, wrong);
  }
  ASSERT_EQ(s_right.cycles().size(), static_cast<std::size_t>(kCycles));
  ASSERT_EQ(s_right.pairScores().size(), 1u);
  const PairScore p = s_right.pairScores()[0];
  EXPECT_EQ(p.a, 0);
  EXPECT_EQ(p.b, 1);
  EXPECT_EQ(p.true_links, 2 * (kCycles - 2));
  EXPECT_EQ(p.false_links, 0);
  EXPECT_EQ(p.missed_links, 4);
  EXPECT_DOUBLE_EQ(p.precision(), 1.0);
  EXPECT_DOUBLE_EQ(p.recall(), 16.0 / 20.0);
  EXPECT_EQ(s_right.cycles()[0].missed_links, 2);
  EXPECT_EQ(s_right.cycles()[2].true_links, 2);
  // Scored from 20 s: cycles at 20..36 s, five of them.
  const PairScore q = s_wrong.pairScores()[0];
  EXPECT_EQ(q.true_links, 0);
  EXPECT_EQ(q.false_links, 2 * 5);
  EXPECT_EQ(q.missed_links, 2 * 5);
  EXPECT_DOUBLE_EQ(q.precision(), 0.0);
  EXPECT_EQ(s_wrong.cycles().size(), static_cast<std::size_t>(kCycles));
  // The fused picture: one track per aircraft, each of the aircraft's label.
  const auto picture = right.fe.picture(4.0 * (kCycles - 1), true);
  ASSERT_EQ(picture.size(), 2u);
  std::set<std::uint64_t> labels;
  for (const auto& f : picture) labels.insert(AssociationScorer::majority(f, truth));
  EXPECT_EQ(labels, (std::set<std::uint64_t>{7, 8}));
}

TEST(AssociationScorer, AFusedTracksMajorityTakesTheSmallestLabelOnATie) {
  TrackLabels labels;
  LocalTrackReport a, b, c;
  a.radar = 0;
  a.local_id = 1;
  b.radar = 1;
  b.local_id = 2;
  c.radar = 2;
  c.local_id = 3;
  labels.update(std::vector<LocalTrackReport>{a, b, c}, std::vector<std::uint64_t>{9, 4, 4});
  association::FusedTrack f;
  f.members = {{0, 1}, {1, 2}, {2, 3}};
  EXPECT_EQ(AssociationScorer::majority(f, labels), 4u);
  f.members = {{0, 1}, {1, 2}};
  EXPECT_EQ(AssociationScorer::majority(f, labels), 4u);
  f.members = {{0, 1}, {5, 5}};  // an unlabelled member is no vote for a label
  EXPECT_EQ(AssociationScorer::majority(f, labels), 9u);
  f.members = {};
  EXPECT_EQ(AssociationScorer::majority(f, labels), association::kNoLabel);
}

}  // namespace
}  // namespace radreg::sim
