#include "radreg/association/local_track.hpp"

#include <string>

#include "radreg/engine/error.hpp"

namespace radreg::association {

void TrackLabels::update(std::span<const LocalTrackReport> batch,
                         std::span<const std::uint64_t> labels) {
  if (labels.size() != batch.size())
    throw InputError("labels", "must be one label per report (" + std::to_string(batch.size()) +
                                   "), got " + std::to_string(labels.size()));
  for (std::size_t i = 0; i < batch.size(); ++i) {
    const Key k{batch[i].radar, batch[i].local_id};
    if (labels[i] == kNoLabel)
      labels_.erase(k);
    else
      labels_[k] = labels[i];
  }
}

std::uint64_t TrackLabels::labelOf(RadarIndex radar, std::uint64_t local_id) const {
  const auto it = labels_.find({radar, local_id});
  return it == labels_.end() ? kNoLabel : it->second;
}

std::vector<std::pair<TrackLabels::Key, std::uint64_t>> TrackLabels::entries() const {
  return {labels_.begin(), labels_.end()};
}

void TrackLabels::restore(const std::vector<std::pair<Key, std::uint64_t>>& entries) {
  std::map<Key, std::uint64_t> labels;
  for (std::size_t i = 0; i < entries.size(); ++i)
    if (entries[i].second != kNoLabel && !labels.emplace(entries[i]).second)
      throw InputError("track_labels[" + std::to_string(i) + "]", "a track labelled twice");
  labels_ = std::move(labels);
}

}  // namespace radreg::association
