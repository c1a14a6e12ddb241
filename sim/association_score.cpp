#include "radreg/sim/association_score.hpp"

#include <algorithm>
#include <set>

namespace radreg::sim {

using association::kNoLabel;

double PairScore::precision() const {
  const auto n = true_links + false_links;
  return n > 0 ? static_cast<double>(true_links) / static_cast<double>(n) : 1.0;
}

double PairScore::recall() const {
  const auto n = true_links + missed_links;
  return n > 0 ? static_cast<double>(true_links) / static_cast<double>(n) : 1.0;
}

void AssociationScorer::observe(const association::AssociationFrontEnd& fe,
                                std::span<const association::LocalTrackReport> batch,
                                const association::TrackIdentity& labels) {
  // The front end accepted exactly the reports it gave an aircraft label.
  const std::vector<std::uint64_t>& accepted = fe.batchLabels();
  std::map<RadarIndex, std::vector<std::uint64_t>> by_radar;
  for (std::size_t k = 0; k < batch.size() && k < accepted.size(); ++k)
    if (accepted[k] != kNoLabel) by_radar[batch[k].radar].push_back(batch[k].local_id);
  if (by_radar.empty()) return;
  const double t = batch.front().time_s;
  if (!cycles_.empty() && t <= cycles_.back().time_s) return;  // a batch already scored
  cycles_.push_back({t, 0, 0, 0});
  // The pairs the front end associated in this cycle: pairs of two reporting radars once, with
  // the higher index as the reporting side.
  for (const auto& [b, ids] : by_radar)
    for (RadarIndex a = 0; a < fe.numRadars(); ++a) {
      if (a == b || (by_radar.count(a) && a > b)) continue;
      scorePair(fe, a, b, t, ids, labels);
    }
}

void AssociationScorer::scorePair(const association::AssociationFrontEnd& fe, RadarIndex a,
                                  RadarIndex b, double time_s,
                                  const std::vector<std::uint64_t>& b_ids,
                                  const association::TrackIdentity& labels) {
  const std::vector<std::uint64_t> ida = fe.trackIds(a);
  if (ida.empty()) return;
  std::set<std::uint64_t> a_labels;  // the aircraft radar a holds
  for (std::uint64_t id : ida)
    if (const std::uint64_t l = labels.labelOf(a, id); l != kNoLabel) a_labels.insert(l);
  std::map<std::uint64_t, std::vector<std::uint64_t>> confirmed_of_b;  // b track -> a tracks
  for (const auto& [ia, ib] : fe.confirmedLinks(a, b)) confirmed_of_b[ib].push_back(ia);
  std::int64_t tp = 0, fp = 0, fn = 0;
  for (std::uint64_t ib : b_ids) {
    const std::uint64_t lb = labels.labelOf(b, ib);
    const bool held = lb != kNoLabel && a_labels.count(lb) > 0;
    bool correct = false;
    const auto cb = confirmed_of_b.find(ib);
    if (cb != confirmed_of_b.end())
      for (std::uint64_t ia : cb->second) {
        if (!fe.hasTrack(a, ia)) continue;
        if (lb != kNoLabel && lb == labels.labelOf(a, ia)) {
          correct = true;
          ++tp;
        } else {
          ++fp;
        }
      }
    if (!correct && held) ++fn;
  }
  CycleScore& cyc = cycles_.back();
  cyc.true_links += tp;
  cyc.false_links += fp;
  cyc.missed_links += fn;
  if (time_s < score_from_s_) return;
  const RadarIndex lo = std::min(a, b), hi = std::max(a, b);
  PairScore& sc = scores_[{lo, hi}];
  sc.a = lo;
  sc.b = hi;
  sc.true_links += tp;
  sc.false_links += fp;
  sc.missed_links += fn;
}

std::vector<PairScore> AssociationScorer::pairScores() const {
  std::vector<PairScore> out;
  for (const auto& [k, s] : scores_) out.push_back(s);
  return out;
}

std::uint64_t AssociationScorer::majority(const association::FusedTrack& track,
                                          const association::TrackIdentity& labels) {
  std::map<std::uint64_t, int> votes;
  for (const auto& [r, id] : track.members) ++votes[labels.labelOf(r, id)];
  std::uint64_t best_label = kNoLabel;
  int best = 0;
  for (const auto& [label, n] : votes)  // ascending labels: the smallest wins a tie
    if (n > best) {
      best = n;
      best_label = label;
    }
  return best_label;
}

}  // namespace radreg::sim
