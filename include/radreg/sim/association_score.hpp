// Association quality against known labels (the simulator's truth): a scorer that reads what the
// front end decided after each of its cycles. It lives with the simulator because only a
// simulation knows which local tracks are the same aircraft.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <utility>
#include <vector>

#include "radreg/association/front_end.hpp"
#include "radreg/association/local_track.hpp"

namespace radreg::sim {

/// Association quality of one radar pair.
struct PairScore {
  RadarIndex a = 0, b = 0;
  std::int64_t true_links = 0;    ///< Confirmed links of the same real target.
  std::int64_t false_links = 0;   ///< Confirmed links of different targets (or clutter).
  std::int64_t missed_links = 0;  ///< Same target in both radars, not confirmed.
  double precision() const;       ///< 1 without links.
  double recall() const;          ///< 1 without real pairs.
};

/// One cycle's totals over all pairs, for the convergence time.
struct CycleScore {
  double time_s = 0.0;
  std::int64_t true_links = 0, false_links = 0, missed_links = 0;
};

class AssociationScorer {
 public:
  /// Pair totals count the cycles at or after `score_from_s`; every cycle is kept for the
  /// convergence time.
  explicit AssociationScorer(double score_from_s = 0.0) : score_from_s_(score_from_s) {}

  /// Scores the cycle `front_end` has just run on `batch` (what its process() was given),
  /// with `labels` the tracks' true labels as of that batch. Each radar pair that the front
  /// end associated is scored: for every track of the pair's reporting side, each confirmed
  /// partner is a true or a false link, and a track whose aircraft the other radar holds and
  /// that has no true link is a missed link.
  void observe(const association::AssociationFrontEnd& front_end,
               std::span<const association::LocalTrackReport> batch,
               const association::TrackIdentity& labels);

  std::vector<PairScore> pairScores() const;
  const std::vector<CycleScore>& cycles() const { return cycles_; }

  /// The label most members of `track` carry (ties: the smallest; kNoLabel for none).
  static std::uint64_t majority(const association::FusedTrack& track,
                                const association::TrackIdentity& labels);

 private:
  void scorePair(const association::AssociationFrontEnd& fe, RadarIndex a, RadarIndex b,
                 double time_s, const std::vector<std::uint64_t>& b_ids,
                 const association::TrackIdentity& labels);

  double score_from_s_;
  std::map<std::pair<RadarIndex, RadarIndex>, PairScore> scores_;
  std::vector<CycleScore> cycles_;
};

}  // namespace radreg::sim
