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
      forget(k);
    else
      assign(k, labels[i]);
  }
}

void TrackLabels::forget(const Key& track) {
  const auto it = labels_.find(track);
  if (it == labels_.end()) return;
  owner_.erase({track.first, it->second});
  labels_.erase(it);
}

void TrackLabels::assign(const Key& track, std::uint64_t label) {
  forget(track);
  const auto [it, fresh] = owner_.try_emplace({track.first, label}, track.second);
  if (!fresh) {  // the label moves on from the radar's older track
    labels_.erase({track.first, it->second});
    it->second = track.second;
  }
  labels_[track] = label;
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
  labels_.clear();
  owner_.clear();
  for (const auto& [track, label] : entries)
    if (label != kNoLabel) assign(track, label);
}

}  // namespace radreg::association
