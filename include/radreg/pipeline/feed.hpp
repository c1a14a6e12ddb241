// Feeds: the sources a registration reads (a reports CSV, an ASTERIX recording or stream, a
// list of scans and cooperative references), each giving time-stamped items in its own time
// order, and their k-way merge by time (as Stone Soup's MultiDataFeeder merges readers).
// A Registration (pipeline/registration.hpp) takes one.
#pragma once

#include <istream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "radreg/pipeline/asterix_recording.hpp"
#include "radreg/pipeline/pipeline.hpp"
#include "radreg/pipeline/reports_csv.hpp"

namespace radreg::pipeline {

/// One item of a feed at `time_s`: a radar's scan, cooperative targets' own positions, or a
/// radar's north marker.
struct FeedItem {
  double time_s = 0.0;
  std::optional<RadarScan> scan;
  std::vector<ReferenceReport> references;  ///< When there is no scan.
  std::optional<RadarIndex> north;          ///< When there is neither: this radar passed north.
};

class Feed {
 public:
  virtual ~Feed() = default;
  /// The next item in this feed's time order; false at its end. Throws InputError naming the
  /// source and the place of bad input.
  virtual bool next(FeedItem& item) = 0;
  /// Whether the reports carry target labels (a CSV's target column, ASTERIX Mode S
  /// addresses).
  virtual bool labelled() const = 0;
};

/// Scans, references and north markers held in memory (a file read whole), each list in time
/// order, merged by time: of one time, the references come first, then the north markers, then
/// the scans.
class RecordedFeed final : public Feed {
 public:
  RecordedFeed(std::vector<RadarScan> scans, std::vector<TimedReference> references, bool labelled,
               std::vector<NorthMarker> north = {});
  bool next(FeedItem& item) override;
  bool labelled() const override { return labelled_; }
  const std::vector<RadarScan>& scans() const { return scans_; }

 private:
  std::vector<RadarScan> scans_;
  std::vector<TimedReference> references_;
  bool labelled_;
  std::vector<NorthMarker> north_;
  std::size_t scan_ = 0, reference_ = 0, north_next_ = 0;
};

/// A unit of a recording (its scans, references and north markers) as a feed, leaving `unit`
/// empty for the next.
RecordedFeed unitFeed(Recording& unit);

/// A reports CSV read row by row as it arrives (a live feed): one scan of one report per row.
class CsvFeed final : public Feed {
 public:
  /// Reads the header (throws InputError naming the source if it is not the format's).
  CsvFeed(std::istream& in, std::string source, const std::vector<RadarSite>& sites);
  bool next(FeedItem& item) override;
  bool labelled() const override { return reader_.labelled(); }

 private:
  ReportsCsvReader reader_;
};

/// An ASTERIX stream read one data block (or envelope) at a time as it arrives, its plots
/// labelled by their Mode S addresses. `in` and `frame` (null for flat sites) must outlive it.
class AsterixStreamFeed final : public Feed {
 public:
  AsterixStreamFeed(std::istream& in, std::string source, std::vector<RadarSite> sites,
                    const std::vector<AsterixSource>& sources, const GeodeticFrame* frame,
                    asterix::Framing framing);
  bool next(FeedItem& item) override;
  bool labelled() const override { return true; }
  /// What became of every record so far.
  const RecordingCounts& counts() const { return unit_.counts; }

 private:
  AsterixFeed feed_;
  Recording unit_;  // the unit being handed out, item by item
  RecordedFeed items_{{}, {}, true};
};

/// A live feed's items held for up to `max_latency_s` of feed time and released in time order
/// (then references before scans, then radar, then arrival): an item comes out once the newest
/// item seen is `max_latency_s` past it, or when the source ends. An item older than one already
/// released is late: it is passed on at once, counted, and the pipeline refuses it as out of
/// time order. At most `max_held` items are held (bounded memory under any traffic); past that
/// the earliest is released early, counted as `forced`. `source` must outlive it.
class ReorderFeed final : public Feed {
 public:
  static constexpr std::size_t kMaxHeld = 1'000'000;
  struct Counts {
    std::int64_t items = 0;      ///< taken from the source
    std::int64_t reordered = 0;  ///< came after a later item and were put back in order
    std::int64_t late = 0;       ///< came after a later item had been released
    std::int64_t forced = 0;     ///< released before their time by the kMaxHeld bound
  };
  /// Throws InputError naming "max_latency_s" unless it is finite and >= 0, "max_held" unless
  /// it is at least 1.
  ReorderFeed(Feed& source, double max_latency_s, std::size_t max_held = kMaxHeld);
  bool next(FeedItem& item) override;
  bool labelled() const override { return source_.labelled(); }
  const Counts& counts() const { return counts_; }
  double maxLatency() const { return max_latency_s_; }

 private:
  // (time, 0 for references, 1 for a north marker and 2 for a scan, radar, arrival)
  using Key = std::tuple<double, int, RadarIndex, std::int64_t>;
  Feed& source_;
  double max_latency_s_;
  std::size_t max_held_;
  std::map<Key, FeedItem> held_;
  double newest_s_ = -std::numeric_limits<double>::infinity();
  double released_s_ = -std::numeric_limits<double>::infinity();
  bool ended_ = false;
  Counts counts_;
};

/// Several feeds merged by time: the next item is the earliest of the feeds' next items, ties
/// going to the feed given first. Labelled when every feed is.
class MergedFeed final : public Feed {
 public:
  explicit MergedFeed(std::vector<std::unique_ptr<Feed>> feeds);
  bool next(FeedItem& item) override;
  bool labelled() const override;

 private:
  std::vector<std::unique_ptr<Feed>> feeds_;
  std::vector<std::optional<FeedItem>> heads_;
  bool started_ = false;
};

}  // namespace radreg::pipeline
