#include "radreg/pipeline/feed.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace radreg::pipeline
