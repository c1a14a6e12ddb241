// One association cycle of a radar pair (docs/model.md sec. 7): the pairs of tracks assigned by
// label, by nearest neighbour or by a 2-D assignment within the gate, their multi-scan
// confirmation, and the confirmed links merged into clusters.
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <set>

#include "detail/track_groups.hpp"
#include "radreg/association/assignment.hpp"
#include "radreg/association/front_end.hpp"

namespace radreg::association {

using detail::findRoot;
using detail::joinWithoutConflict;
using detail::largestEigenvalueBound;

void AssociationFrontEnd::associatePair(RadarIndex a, RadarIndex b, double time_s,
                                        const std::vector<std::uint64_t>& b_ids) {
  const PairAssignment pa = options_.mode == AssociationMode::kTruth
                                ? assignByLabel(a, b, b_ids)
                                : assignByGate(a, b, time_s, b_ids);
  confirmLinks(a, b, b_ids, pa);
}

AssociationFrontEnd::PairAssignment AssociationFrontEnd::assignByLabel(
    RadarIndex a, RadarIndex b, const std::vector<std::uint64_t>& b_ids) const {
  // A label on several of radar a's tracks (a track that broke and started again, a label
  // reused, a recording replayed): its latest-updated track is the one that is the target
  // now; an older one, left where the target was, would pair b's track with a stale state.
  PairAssignment out;
  std::map<std::uint64_t, std::pair<std::uint64_t, double>> by_label;  // label -> (id, time)
  for (const auto& [id, t] : tracks_[a]) {
    const std::uint64_t l = labelOf(a, id);
    if (l == kNoLabel) continue;
    const auto [it, fresh] = by_label.try_emplace(l, id, t.latest.time_s);
    if (!fresh && t.latest.time_s >= it->second.second) it->second = {id, t.latest.time_s};
  }
  for (const std::uint64_t id : b_ids) {
    const std::uint64_t l = labelOf(b, id);
    const auto it = by_label.find(l);
    if (l != kNoLabel && it != by_label.end()) out.assigned.emplace_back(it->second.first, id);
  }
  return out;
}

std::vector<AssociationFrontEnd::GateCandidate> AssociationFrontEnd::gatedCandidates(
    double time_s, const std::vector<const Track*>& ta, const std::vector<const Track*>& tb) const {
  const bool registered = options_.mode == AssociationMode::kEstimated;
  std::vector<Vec3> pa(ta.size()), pb(tb.size());
  std::vector<Mat3> Pa(ta.size()), Pb(tb.size());
  std::vector<Sensitivity> Da(ta.size()), Db(tb.size());
  // Each track's reach: |d_xy|^2 <= gate * lambda_max(S_xy), and sqrt(lambda_max(S_xy)) is
  // at most the sum of the two sides' sqrt(lambda_max); each side's bound is its own reach.
  std::vector<double> reach_a(ta.size()), reach_b(tb.size());
  const double g = std::sqrt(options_.gate);
  for (std::size_t i = 0; i < ta.size(); ++i) {
    predict(*ta[i], time_s, registered, pa[i], Pa[i], Da[i]);
    reach_a[i] = g * std::sqrt(largestEigenvalueBound(Pa[i] + biasSpread(Da[i])));
  }
  for (std::size_t j = 0; j < tb.size(); ++j) {
    predict(*tb[j], time_s, registered, pb[j], Pb[j], Db[j]);
    reach_b[j] = g * std::sqrt(largestEigenvalueBound(Pb[j] + biasSpread(Db[j])));
  }
  std::vector<GateCandidate> edges;
  for (const auto& [i, j] : nearbyPairs(pa, reach_a, pb, reach_b)) {
    const Vec3 d = pa[i] - pb[j];
    const Mat3 S_tracks = Pa[i] + Pb[j];
    Mat3 S = S_tracks;
    if (registered) S += biasSpread(Da[i], &Db[j]);  // through both compensations
    const double d2 = d.dot(S.ldlt().solve(d));
    if (d2 <= options_.gate) edges.push_back({i, j, d2, S.trace() <= 2.0 * S_tracks.trace()});
  }
  return edges;
}

AssociationFrontEnd::PairAssignment AssociationFrontEnd::assignByGate(
    RadarIndex a, RadarIndex b, double time_s, const std::vector<std::uint64_t>& b_ids) const {
  // A side: every live track of radar a, predicted to time_s; B side: b's tracks of this batch.
  std::vector<const Track*> ta, tb;
  std::vector<std::uint64_t> ida;
  for (const auto& [id, t] : tracks_[a]) {
    ta.push_back(&t);
    ida.push_back(id);
  }
  for (std::uint64_t id : b_ids) tb.push_back(&tracks_[b].at(id));
  const std::vector<GateCandidate> edges = gatedCandidates(time_s, ta, tb);
  PairAssignment out;
  if (options_.mode == AssociationMode::kNearest) {
    std::vector<GateCandidate> by_distance = edges;
    std::stable_sort(by_distance.begin(), by_distance.end(),
                     [](const GateCandidate& x, const GateCandidate& y) { return x.d2 < y.d2; });
    std::vector<char> used_a(ta.size(), 0), used_b(tb.size(), 0);
    for (const GateCandidate& e : by_distance)
      if (!used_a[e.i] && !used_b[e.j]) {
        used_a[e.i] = used_b[e.j] = 1;
        out.assigned.emplace_back(ida[e.i], b_ids[e.j]);
      }
    return out;
  }
  // A 2-D assignment with a no-match option (two misses cost one full gate: a pair is taken
  // only inside it), solved per component of the gating graph.
  std::vector<GatedPair> gp;
  for (const GateCandidate& e : edges) gp.push_back({e.i, e.j, e.d2});
  const Assignment sol = solveSparseAssignment(
      static_cast<int>(ta.size()), static_cast<int>(tb.size()), gp, 0.5 * options_.gate);
  const auto row = [&](const GateCandidate& e) { return static_cast<std::size_t>(e.i); };
  const auto col = [&](const GateCandidate& e) { return static_cast<std::size_t>(e.j); };
  // The runner-up of either track within the gate decides whether the pair is clear.
  std::vector<double> alt_a(ta.size(), kForbidden), alt_b(tb.size(), kForbidden);
  for (const GateCandidate& e : edges) {
    if (sol.row_to_col[row(e)] != e.j) alt_a[row(e)] = std::min(alt_a[row(e)], e.d2);
    if (sol.col_to_row[col(e)] != e.i) alt_b[col(e)] = std::min(alt_b[col(e)], e.d2);
  }
  for (const GateCandidate& e : edges) {
    if (sol.row_to_col[row(e)] != e.j) continue;
    out.assigned.emplace_back(ida[e.i], b_ids[e.j]);
    const double alt = std::min(alt_a[row(e)], alt_b[col(e)]);
    if (alt - e.d2 < options_.ambiguity_margin) out.ambiguous.insert({ida[e.i], b_ids[e.j]});
    // Isolation means something only once the gate is no longer inflated by the unknown
    // biases: early on, a wrong pair is often alone in a wide gate because its true
    // partner's local track is not confirmed yet.
    if (alt == kForbidden && e.tight) out.isolated.insert({ida[e.i], b_ids[e.j]});
  }
  return out;
}

void AssociationFrontEnd::confirmLinks(RadarIndex a, RadarIndex b,
                                       const std::vector<std::uint64_t>& b_ids,
                                       const PairAssignment& pa) {
  // Multi-scan confirmation: a link counts consecutive agreeing cycles, and is released after
  // release_scans cycles in which its B-side track reported but was not assigned to it.
  auto key = [&](std::uint64_t ia, std::uint64_t ib) {
    return a < b ? LinkKey{a, b, ia, ib} : LinkKey{b, a, ib, ia};
  };
  std::map<LinkKey, bool> agreed;  // true: clearly agreed; false: assigned but ambiguous
  for (const auto& [ia, ib] : pa.assigned) agreed[key(ia, ib)] = !pa.ambiguous.count({ia, ib});
  for (const auto& [k, clear] : agreed) {
    if (!clear) continue;  // holds the link as it is
    Link& l = links_[k];
    ++l.hits;
    l.misses = 0;
    const bool alone = pa.isolated.count(k.ra == a ? std::pair{k.ia, k.ib} : std::pair{k.ib, k.ia});
    l.isolated_hits = alone ? l.isolated_hits + 1 : 0;
    if (options_.mode == AssociationMode::kTruth || options_.mode == AssociationMode::kNearest ||
        l.hits >= options_.confirm_scans || l.isolated_hits >= options_.confirm_isolated_scans)
      l.confirmed = true;
  }
  std::vector<std::uint64_t> sorted_b = b_ids;
  std::sort(sorted_b.begin(), sorted_b.end());
  const RadarIndex lo = std::min(a, b), hi = std::max(a, b);
  for (auto it = links_.lower_bound(LinkKey{lo, hi, 0, 0});
       it != links_.end() && it->first.ra == lo && it->first.rb == hi;) {
    const std::uint64_t b_side = b == lo ? it->first.ia : it->first.ib;
    if (!std::binary_search(sorted_b.begin(), sorted_b.end(), b_side) || agreed.count(it->first)) {
      ++it;
      continue;
    }
    Link& l = it->second;
    l.hits = 0;
    l.isolated_hits = 0;
    // The baselines hold a link only while it is assigned.
    if (++l.misses >= options_.release_scans || options_.mode != AssociationMode::kEstimated)
      it = links_.erase(it);
    else
      ++it;
  }
}

std::map<AssociationFrontEnd::TrackKey, std::uint64_t> AssociationFrontEnd::clusters() const {
  // Confirmed links merged into clusters, strongest first; a link that would put two tracks of
  // one radar into one cluster is left out (the conflict goes to the better-established link).
  std::vector<std::pair<const LinkKey*, int>> order;
  for (const auto& [k, l] : links_)
    if (l.confirmed) order.emplace_back(&k, l.hits);
  std::stable_sort(order.begin(), order.end(),
                   [](const auto& x, const auto& y) { return x.second > y.second; });
  std::map<TrackKey, int> index;
  std::vector<int> parent;
  std::vector<std::vector<RadarIndex>> radars;
  auto node = [&](RadarIndex r, std::uint64_t id) {
    const auto [it, fresh] = index.emplace(TrackKey{r, id}, static_cast<int>(parent.size()));
    if (fresh) {
      parent.push_back(it->second);
      radars.push_back({r});
    }
    return it->second;
  };
  for (const auto& [k, hits] : order) {
    const int x = node(k->ra, k->ia), y = node(k->rb, k->ib);
    joinWithoutConflict(parent, radars, x, y);
  }
  std::map<TrackKey, std::uint64_t> out;
  for (const auto& [k, i] : index) out[k] = static_cast<std::uint64_t>(findRoot(parent, i));
  return out;
}

}  // namespace radreg::association
