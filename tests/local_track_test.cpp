#include "radreg/association/local_track.hpp"

#include <gtest/gtest.h>

#include "radreg/engine/error.hpp"

namespace radreg::association {
namespace {

LocalTrackReport track(RadarIndex r, std::uint64_t id) {
  LocalTrackReport t;
  t.radar = r;
  t.local_id = id;
  return t;
}

TEST(TrackLabels, KeepTheLatestLabelOfEachLiveTrack) {
  TrackLabels labels;
  labels.update(std::vector<LocalTrackReport>{track(0, 5), track(1, 5)},
                std::vector<std::uint64_t>{10, 11});
  EXPECT_EQ(labels.labelOf(0, 5), 10u);
  EXPECT_EQ(labels.labelOf(1, 5), 11u);  // local numbers mean nothing across radars
  EXPECT_EQ(labels.labelOf(2, 5), kNoLabel);
  labels.update(std::vector<LocalTrackReport>{track(0, 5)}, std::vector<std::uint64_t>{12});
  EXPECT_EQ(labels.labelOf(0, 5), 12u);
  labels.update(std::vector<LocalTrackReport>{track(0, 5)}, std::vector<std::uint64_t>{kNoLabel});
  EXPECT_EQ(labels.labelOf(0, 5), kNoLabel);
  EXPECT_EQ(labels.size(), 1u);
  labels.retain([](RadarIndex r, std::uint64_t) { return r != 1; });
  EXPECT_EQ(labels.size(), 0u);
  EXPECT_THROW(labels.update(std::vector<LocalTrackReport>{track(0, 1)}, {}), InputError);
}

TEST(TrackLabels, RestoreGivesBackTheEntriesAndRefusesATrackTwice) {
  TrackLabels a;
  a.update(std::vector<LocalTrackReport>{track(0, 1), track(2, 3)},
           std::vector<std::uint64_t>{4, 5});
  TrackLabels b;
  b.restore(a.entries());
  EXPECT_EQ(b.entries(), a.entries());
  auto twice = a.entries();
  twice.push_back(twice.front());
  try {
    b.restore(twice);
    ADD_FAILURE() << "a track labelled twice was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("track_labels[2]"), std::string::npos) << e.what();
  }
  EXPECT_EQ(b.entries(), a.entries());  // a refused restore changes nothing
}

}  // namespace
}  // namespace radreg::association
