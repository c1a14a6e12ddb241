#include "radreg/pipeline/datagram_feed.hpp"

#include <utility>

#include "radreg/engine/error.hpp"

namespace radreg::pipeline {

DatagramFeed::DatagramFeed(DatagramSource& source, std::string name, std::vector<RadarSite> sites,
                           const std::vector<AsterixSource>& sources, const GeodeticFrame* frame)
    : source_(source), name_(std::move(name)), convert_(std::move(sites), sources, frame) {}

bool DatagramFeed::nextBlock() {
  if (blocks_.empty()) return false;
  const std::span<const std::uint8_t> block = blocks_.front();
  blocks_.pop_front();
  ++counts_.blocks;
  try {
    convert_.add(
        asterix::decode(block, name_ + " (datagram " + std::to_string(counts_.datagrams) + ")"),
        unit_);
  } catch (const InputError& e) {
    ++counts_.malformed;
    counts_.last_malformed = e.what();
    blocks_.clear();
    return true;
  }
  items_ = unitFeed(unit_);
  return true;
}

bool DatagramFeed::next(FeedItem& item) {
  while (!items_.next(item)) {
    if (nextBlock()) continue;
    if (!source_.pop(current_)) return false;
    ++counts_.datagrams;
    counts_.octets += static_cast<std::int64_t>(current_.payload.size());
    const std::string where = name_ + " (datagram " + std::to_string(counts_.datagrams) + ")";
    try {
      unwrapped_ = asterix::datagramBlocks(current_.payload, where);
      const auto blocks = asterix::dataBlocks(unwrapped_, where);
      blocks_.assign(blocks.begin(), blocks.end());
    } catch (const InputError& e) {
      ++counts_.malformed;
      counts_.last_malformed = e.what();
      blocks_.clear();
    }
  }
  return true;
}

}  // namespace radreg::pipeline
