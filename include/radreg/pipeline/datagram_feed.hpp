// ASTERIX over UDP as a feed: datagrams taken from a source (a live socket's queue, or a
// capture), each split into its data blocks, and every block decoded and converted on its own,
// as `register --asterix` reads a recording block by block (one data path,
// docs/architecture.md). A datagram that is malformed is counted with its reason and the feed
// goes on: a live service must not stop for one bad datagram.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "radreg/pipeline/asterix_recording.hpp"
#include "radreg/pipeline/capture.hpp"
#include "radreg/pipeline/feed.hpp"

namespace radreg::pipeline {

/// Where a DatagramFeed takes its datagrams. pop() waits for the next one and returns false
/// once the source is closed and has none left.
class DatagramSource {
 public:
  virtual ~DatagramSource() = default;
  virtual bool pop(Datagram& datagram) = 0;
};

/// What became of every datagram (the records inside are counted in RecordingCounts).
struct DatagramCounts {
  std::int64_t datagrams = 0;
  std::int64_t octets = 0;
  std::int64_t blocks = 0;
  /// Datagrams with a malformed framing or block: the blocks before it in the datagram are
  /// used, the rest of it is not.
  std::int64_t malformed = 0;
  std::string last_malformed;  ///< The last one's reason (empty: none yet).
};

class DatagramFeed final : public Feed {
 public:
  /// `source` and `frame` (null for flat sites) must outlive the feed; `name` is how errors
  /// and counts name it ("udp").
  DatagramFeed(DatagramSource& source, std::string name, std::vector<RadarSite> sites,
               const std::vector<AsterixSource>& sources, const GeodeticFrame* frame);
  bool next(FeedItem& item) override;
  bool labelled() const override { return true; }
  const RecordingCounts& counts() const { return convert_.counts(); }
  const DatagramCounts& datagramCounts() const { return counts_; }

 private:
  // Decodes and converts the next block of the current datagram into items_; false when the
  // datagram has none left.
  bool nextBlock();

  DatagramSource& source_;
  std::string name_;
  RecordingConverter convert_;
  Datagram current_;
  std::vector<std::uint8_t> unwrapped_;               // its data blocks (ORADIS unwrapped)
  std::deque<std::span<const std::uint8_t>> blocks_;  // those not yet read, in unwrapped_
  Recording unit_;
  RecordedFeed items_{{}, {}, true};
  DatagramCounts counts_;
};

}  // namespace radreg::pipeline
