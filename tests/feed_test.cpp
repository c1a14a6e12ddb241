#include "radreg/pipeline/feed.hpp"
#include "radreg/pipeline/datagram_feed.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <utility>
#include <vector>

#include "radreg/engine/error.hpp"

namespace radreg::pipeline {
namespace {

// A feed of given items in the given order (a live source as it arrives).
class ListFeed final : public Feed {
 public:
  explicit ListFeed(std::vector<FeedItem> items) : items_(std::move(items)) {}
  bool next(FeedItem& item) override {
    if (at_ == items_.size()) return false;
    item = items_[at_++];
    return true;
  }
  bool labelled() const override { return true; }

 private:
  std::vector<FeedItem> items_;
  std::size_t at_ = 0;
};

FeedItem scanAt(double t, RadarIndex radar, double range_m = 1000.0) {
  FeedItem item;
  item.time_s = t;
  RadarScan s;
  s.time_s = t;
  s.radar = radar;
  Report rep;
  rep.radar = radar;
  rep.polar = Vec3(range_m, 0.0, 0.0);
  s.reports.push_back(rep);
  s.labels.push_back(1);
  item.scan = s;
  return item;
}

FeedItem referencesAt(double t) {
  FeedItem item;
  item.time_s = t;
  item.references.push_back(ReferenceReport{});
  return item;
}

std::vector<FeedItem> drain(Feed& f) {
  std::vector<FeedItem> out;
  FeedItem item;
  while (f.next(item)) out.push_back(item);
  return out;
}

std::vector<double> times(const std::vector<FeedItem>& items) {
  std::vector<double> t;
  for (const FeedItem& i : items) t.push_back(i.time_s);
  return t;
}

// Worked through by hand with a window of 2 s: an item is released once the newest item is
// 2 s past it; 1.0 arrives after 3 has been released, so it is late and passed on at once.
TEST(ReorderFeed, ReleasesInTimeOrderOnceTheNewestIsTheWindowPast) {
  ListFeed source({scanAt(0, 0), scanAt(1, 0), scanAt(0.5, 1), scanAt(3, 0), scanAt(2.5, 1),
                   scanAt(6, 0), scanAt(1.0, 1), scanAt(7, 0)});
  ReorderFeed feed(source, 2.0);
  const std::vector<FeedItem> out = drain(feed);
  EXPECT_EQ(times(out), (std::vector<double>{0, 0.5, 1, 2.5, 3, 1.0, 6, 7}));
  EXPECT_EQ(feed.counts().items, 8);
  EXPECT_EQ(feed.counts().reordered, 2);  // 0.5 and 2.5
  EXPECT_EQ(feed.counts().late, 1);       // the second 1.0
  EXPECT_EQ(feed.counts().forced, 0);
  EXPECT_TRUE(feed.labelled());
}

TEST(ReorderFeed, TiesGoReferencesFirstThenByRadarThenByArrival) {
  ListFeed source(
      {scanAt(5, 2, 1.0), scanAt(5, 1, 2.0), referencesAt(5), scanAt(5, 1, 3.0), scanAt(9, 0)});
  ReorderFeed feed(source, 1.0);
  const std::vector<FeedItem> out = drain(feed);
  ASSERT_EQ(out.size(), 5u);
  EXPECT_FALSE(out[0].scan);  // the references
  EXPECT_EQ(out[1].scan->radar, 1);
  EXPECT_EQ(out[1].scan->reports[0].polar[kRange], 2.0);
  EXPECT_EQ(out[2].scan->radar, 1);
  EXPECT_EQ(out[2].scan->reports[0].polar[kRange], 3.0);
  EXPECT_EQ(out[3].scan->radar, 2);
  EXPECT_EQ(out[4].time_s, 9.0);
}

TEST(ReorderFeed, NoWindowPassesThroughAndAFullWindowReleasesEarly) {
  ListFeed in_order({scanAt(0, 0), scanAt(1, 1), scanAt(0.5, 0), scanAt(2, 0)});
  ReorderFeed none(in_order, 0.0);
  EXPECT_EQ(times(drain(none)), (std::vector<double>{0, 1, 0.5, 2}));
  EXPECT_EQ(none.counts().late, 1);
  // At most two held: the third arrival forces the earliest out before the window is past.
  ListFeed source({scanAt(0, 0), scanAt(1, 0), scanAt(2, 0), scanAt(3, 0)});
  ReorderFeed small(source, 100.0, 2);
  EXPECT_EQ(times(drain(small)), (std::vector<double>{0, 1, 2, 3}));
  EXPECT_EQ(small.counts().forced, 3);  // 0, 1 and 2; 3 at the end
  EXPECT_EQ(small.counts().items, 4);
}

TEST(ReorderFeed, RefusesAWindowThatIsNotASpanOfTime) {
  ListFeed source({});
  for (const double bad :
       {-1.0, std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()}) {
    try {
      ReorderFeed feed(source, bad);
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "max_latency_s");
    }
  }
  EXPECT_THROW(ReorderFeed(source, 1.0, 0), InputError);
}

// ---- DatagramFeed ---------------------------------------------------------------------------

// Datagrams given in order (a socket's queue as it fills).
class ListSource final : public DatagramSource {
 public:
  explicit ListSource(std::vector<std::vector<std::uint8_t>> d) : d_(std::move(d)) {}
  bool pop(Datagram& out) override {
    if (at_ == d_.size()) return false;
    out = {static_cast<double>(at_), d_[at_++]};
    return true;
  }

 private:
  std::vector<std::vector<std::uint8_t>> d_;
  std::size_t at_ = 0;
};

// Two flat radars (SAC/SIC 1/1 and 1/2) and their plots over three scans, each radar's scan in
// a data block of its own.
std::vector<RadarSite> twoSites() {
  const Vec3 sigma(50.0, 1e-3, 1e-3);
  return {RadarSite{"A", Vec3(0.0, 0.0, 0.0), sigma}, RadarSite{"B", Vec3(30e3, 0.0, 0.0), sigma}};
}
const std::vector<AsterixSource> kTwoSources = {{1, 1}, {1, 2}};

std::vector<std::vector<std::uint8_t>> scanBlocks() {
  std::vector<std::vector<std::uint8_t>> out;
  for (int scan = 0; scan < 3; ++scan)
    for (std::uint8_t sic = 1; sic <= 2; ++sic) {
      std::vector<asterix::Cat048Plot> plots;
      for (std::uint32_t a = 1; a <= 3; ++a) {
        asterix::Cat048Plot p;
        p.sac = 1;
        p.sic = sic;
        p.time_of_day_s = 100.0 + 4.0 * scan + 0.5 * sic;
        p.type = 5;
        p.range_m = 20e3 + 5e3 * a;
        p.azimuth_rad = 0.3 * a;
        p.height_m = 3000.0 + 500.0 * a;
        p.aircraft_address = 0xABC000 + a;
        plots.push_back(p);
      }
      out.push_back(asterix::encodeCat048(plots));
    }
  return out;
}

// The same blocks give the same items whether they come as datagrams or in a stream.
TEST(DatagramFeed, GivesTheItemsOfTheStreamFeedOnTheSameBlocks) {
  const auto blocks = scanBlocks();
  std::string stream;
  for (const auto& b : blocks) stream.append(b.begin(), b.end());
  std::istringstream in(stream);
  AsterixStreamFeed reference(in, "s", twoSites(), kTwoSources, nullptr, asterix::Framing::kRaw);
  ListSource source(blocks);
  DatagramFeed feed(source, "udp", twoSites(), kTwoSources, nullptr);
  const std::vector<FeedItem> want = drain(reference), got = drain(feed);
  ASSERT_EQ(got.size(), want.size());
  ASSERT_EQ(got.size(), 6u);
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_TRUE(got[i].scan && want[i].scan);
    EXPECT_EQ(got[i].time_s, want[i].time_s);
    EXPECT_EQ(got[i].scan->radar, want[i].scan->radar);
    EXPECT_EQ(got[i].scan->labels, want[i].scan->labels);
    ASSERT_EQ(got[i].scan->reports.size(), want[i].scan->reports.size());
    for (std::size_t k = 0; k < got[i].scan->reports.size(); ++k)
      EXPECT_EQ(got[i].scan->reports[k].polar, want[i].scan->reports[k].polar);
  }
  EXPECT_EQ(feed.datagramCounts().datagrams, 6);
  EXPECT_EQ(feed.datagramCounts().blocks, 6);
  EXPECT_EQ(feed.counts().plots_used, 18);
}

// A datagram of two blocks is read block by block; a malformed one is counted with its reason
// and the feed goes on with the next.
TEST(DatagramFeed, AMalformedDatagramIsCountedAndTheFeedGoesOn) {
  auto blocks = scanBlocks();
  std::vector<std::uint8_t> two = blocks[0];
  two.insert(two.end(), blocks[1].begin(), blocks[1].end());
  std::vector<std::uint8_t> cut = blocks[2];
  cut.resize(cut.size() - 4);  // its length says 4 octets more than came
  ListSource source({two, cut, {0x30}, blocks[3]});
  DatagramFeed feed(source, "udp", twoSites(), kTwoSources, nullptr);
  const std::vector<FeedItem> got = drain(feed);
  EXPECT_EQ(got.size(), 3u);
  const DatagramCounts& c = feed.datagramCounts();
  EXPECT_EQ(c.datagrams, 4);
  EXPECT_EQ(c.malformed, 2);
  EXPECT_NE(c.last_malformed.find("udp (datagram 3)"), std::string::npos) << c.last_malformed;
  EXPECT_EQ(feed.counts().plots_used, 9);
}

}  // namespace
}  // namespace radreg::pipeline
