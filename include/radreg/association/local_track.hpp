// What a radar's own tracker reports, and what may be known about who each local track is.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <utility>
#include <vector>

#include "radreg/engine/network.hpp"

namespace radreg::association {

/// The label of a report or track whose target is unknown or no real aircraft (clutter).
inline constexpr std::uint64_t kNoLabel = ~std::uint64_t{0};

/// One update of one local track, as a radar's own tracker reports it.
struct LocalTrackReport {
  double time_s = 0.0;
  RadarIndex radar = 0;
  std::uint64_t local_id = 0;  ///< Meaningful only within its radar.
  /// ENU position (m, common frame, as the radar measures it: biased) and velocity (m/s).
  Vec6 state = Vec6::Zero();
  Mat6 covariance = Mat6::Identity();
  Vec3 polar = Vec3::Zero();  ///< The report that updated the track: range m, az rad, el rad.
};

/// Who a local track is, when something besides the radars knows it: a simulator's truth, or an
/// identity the reports carry (a Mode S address). The front end's labels mode associates by
/// it; a scorer compares the front end's decisions with it.
class TrackIdentity {
 public:
  virtual ~TrackIdentity() = default;
  /// The label of `radar`'s track `local_id` as of its latest report, kNoLabel if unknown.
  virtual std::uint64_t labelOf(RadarIndex radar, std::uint64_t local_id) const = 0;
};

/// Each local track's label: that of the latest report that updated it (kNoLabel is not kept).
class TrackLabels final : public TrackIdentity {
 public:
  using Key = std::pair<RadarIndex, std::uint64_t>;  ///< (radar, local id)
  /// `labels[i]` is the label of the report behind `batch[i]` (same length).
  void update(std::span<const LocalTrackReport> batch, std::span<const std::uint64_t> labels);
  std::uint64_t labelOf(RadarIndex radar, std::uint64_t local_id) const override;
  /// Forgets the tracks for which `keep(radar, local_id)` is false (tracks that ended), so that
  /// a long run holds only its live tracks.
  template <class Keep>
  void retain(Keep keep) {
    for (auto it = labels_.begin(); it != labels_.end();)
      it = keep(it->first.first, it->first.second) ? std::next(it) : labels_.erase(it);
  }
  /// Every track's label, by radar and local id (a saved state), and back.
  std::vector<std::pair<Key, std::uint64_t>> entries() const;
  /// Throws InputError naming the field for a track given twice.
  void restore(const std::vector<std::pair<Key, std::uint64_t>>& entries);
  std::size_t size() const { return labels_.size(); }

 private:
  std::map<Key, std::uint64_t> labels_;
};

}  // namespace radreg::association
