// The association front end's saved state (state, restore) and its read-only views: its tracks,
// its confirmed links, the fused picture.
#include "radreg/association/front_end.hpp"

#include "detail/track_groups.hpp"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <boost/math/distributions/chi_squared.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <set>
#include <sstream>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "radreg/association/assignment.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/engine/prior.hpp"

namespace radreg::association {

using detail::findRoot;
using detail::joinWithoutConflict;
using detail::largestEigenvalueBound;

AssociationFrontEnd::State AssociationFrontEnd::state() const {
  State s;
  for (const auto& table : tracks_)
    for (const auto& [id, t] : table) s.tracks.push_back({t.latest, t.used, t.partner});
  s.last_batch_s = last_batch_s_;
  s.period_s = period_s_;
  for (const auto& [k, l] : links_)
    s.links.push_back({k.ra, k.rb, k.ia, k.ib, l.hits, l.misses, l.isolated_hits, l.confirmed});
  s.b_hat = b_hat_;
  s.b0 = b0_;
  s.P_b = P_b_;
  s.divergences = divergences_;
  s.restart_pending = restart_pending_;
  s.last_time_s = last_time_;
  s.counts = counts_;
  for (const auto& [k, l] : label_) s.labels.push_back({k, l});
  s.next_label = next_label_;
  return s;
}

void AssociationFrontEnd::restore(const State& s) {
  const int m = static_cast<int>(sites_.size());
  const int n = kBiasDim * m;
  auto radar = [&](const std::string& f, RadarIndex r) {
    if (r < 0 || r >= m)
      throw InputError(f, "radar index " + std::to_string(r) + " is outside the network (" +
                              std::to_string(m) + " radars)");
  };
  std::vector<std::map<std::uint64_t, Track>> tracks(sites_.size());
  for (std::size_t i = 0; i < s.tracks.size(); ++i) {
    const auto& e = s.tracks[i];
    const std::string f = "tracks[" + std::to_string(i) + "]";
    radar(f + ".radar", e.latest.radar);
    if (!(std::isfinite(e.latest.time_s) && e.latest.state.allFinite() &&
          e.latest.covariance.allFinite() && e.latest.polar.allFinite()))
      throw InputError(f, "time, state, covariance and report must be finite");
    Track t;
    t.latest = e.latest;
    t.used = e.used;
    t.partner = e.partner;
    if (!tracks[static_cast<std::size_t>(e.latest.radar)].emplace(e.latest.local_id, t).second)
      throw InputError(f + ".local_id", "a track given twice");
  }
  if (s.last_batch_s.size() != sites_.size() || s.period_s.size() != sites_.size())
    throw InputError("last_batch_s", "must have one time and one period per radar");
  for (std::size_t r = 0; r < sites_.size(); ++r)
    if (std::isnan(s.last_batch_s[r]) ||
        s.last_batch_s[r] == std::numeric_limits<double>::infinity() || !(s.period_s[r] > 0.0))
      throw InputError("period_s", "times must be numbers (-inf before the first), periods > 0");
  std::map<LinkKey, Link> links;
  for (std::size_t i = 0; i < s.links.size(); ++i) {
    const auto& e = s.links[i];
    const std::string f = "links[" + std::to_string(i) + "]";
    radar(f + ".ra", e.ra);
    radar(f + ".rb", e.rb);
    if (e.hits < 0 || e.misses < 0 || e.isolated_hits < 0)
      throw InputError(f, "counts must be >= 0");
    if (!links
             .emplace(LinkKey{e.ra, e.rb, e.ia, e.ib},
                      Link{e.hits, e.misses, e.isolated_hits, e.confirmed})
             .second)
      throw InputError(f, "a link given twice");
  }
  checkVector("b_hat", s.b_hat, n);
  checkVector("b0", s.b0, n);
  checkMatrix("P_b", s.P_b, n, n);
  for (const Divergence& d : s.divergences) radar("divergences.radar", d.radar);
  if (std::isnan(s.last_time_s) || s.last_time_s == std::numeric_limits<double>::infinity())
    throw InputError("last_time_s", "must be a number (-inf before the first batch)");
  std::map<TrackKey, std::uint64_t> labels;
  for (const auto& [k, l] : s.labels) {
    radar("labels.radar", k.first);
    if (l >= s.next_label || l == kNoLabel)
      throw InputError("labels", "a label must be below next_label (" +
                                     std::to_string(s.next_label) + "), got " + std::to_string(l));
    if (!labels.emplace(k, l).second) throw InputError("labels", "a track labelled twice");
  }
  tracks_ = std::move(tracks);
  last_batch_s_ = s.last_batch_s;
  period_s_ = s.period_s;
  links_ = std::move(links);
  b_hat_ = s.b_hat;
  b0_ = s.b0;
  P_b_ = s.P_b;
  followAtmosphere();
  divergences_ = s.divergences;
  restart_pending_ = s.restart_pending;
  last_time_ = s.last_time_s;
  counts_ = s.counts;
  label_ = std::move(labels);
  next_label_ = s.next_label;
}

bool AssociationFrontEnd::hasTrack(RadarIndex radar, std::uint64_t local_id) const {
  return radar >= 0 && radar < numRadars() &&
         tracks_[static_cast<std::size_t>(radar)].count(local_id) > 0;
}

std::vector<std::uint64_t> AssociationFrontEnd::trackIds(RadarIndex radar) const {
  std::vector<std::uint64_t> out;
  if (radar < 0 || radar >= numRadars()) return out;
  out.reserve(tracks_[static_cast<std::size_t>(radar)].size());
  for (const auto& [id, t] : tracks_[static_cast<std::size_t>(radar)]) out.push_back(id);
  return out;
}

std::vector<std::pair<std::uint64_t, std::uint64_t>> AssociationFrontEnd::confirmedLinks(
    RadarIndex a, RadarIndex b) const {
  std::vector<std::pair<std::uint64_t, std::uint64_t>> out;
  const RadarIndex lo = std::min(a, b), hi = std::max(a, b);
  for (auto it = links_.lower_bound(LinkKey{lo, hi, 0, 0});
       it != links_.end() && it->first.ra == lo && it->first.rb == hi; ++it)
    if (it->second.confirmed)
      out.emplace_back(a == lo ? it->first.ia : it->first.ib,
                       a == lo ? it->first.ib : it->first.ia);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<FusedTrack> AssociationFrontEnd::picture(double time_s, bool registered) const {
  struct Item {
    TrackKey key;
    Vec3 p;
    Mat3 P;
  };
  std::vector<Item> items;
  for (RadarIndex r = 0; r < static_cast<RadarIndex>(tracks_.size()); ++r)
    for (const auto& [id, t] : tracks_[r]) {
      // Only tracks with a report in their radar's last scan or so: older ones are kept for
      // association but are often already replaced by a new local track (a duplicate).
      const double age = time_s - t.latest.time_s;
      if (age > ageLimit(r, options_.picture_missed_scans) || age < 0.0) continue;
      Item it{{r, id}, Vec3::Zero(), Mat3::Identity()};
      Sensitivity D;
      predict(t, time_s, registered, it.p, it.P, D);
      items.push_back(it);
    }
  std::vector<int> parent(items.size());
  std::iota(parent.begin(), parent.end(), 0);
  if (registered) {
    const auto cl = clusters();
    std::map<std::uint64_t, int> first;
    for (std::size_t i = 0; i < items.size(); ++i) {
      const auto c = cl.find(items[i].key);
      if (c == cl.end()) continue;
      const auto [f, fresh] = first.emplace(c->second, static_cast<int>(i));
      if (!fresh) parent[i] = f->second;
    }
  } else {
    // Bias-unaware gating on raw positions, closest pairs first, one track per radar.
    std::vector<Vec3> pos;
    double rmax = 0.0;
    for (const Item& it : items) {
      pos.push_back(it.p);
      rmax = std::max(rmax, largestEigenvalueBound(it.P));
    }
    std::vector<std::tuple<double, int, int>> pairs;
    for (const auto& [i, j] : nearbyPairs(pos, pos, 2.0 * std::sqrt(options_.gate * rmax))) {
      if (i >= j || items[i].key.first == items[j].key.first) continue;
      const Vec3 d = items[i].p - items[j].p;
      const double d2 = d.dot((items[i].P + items[j].P).ldlt().solve(d));
      if (d2 <= options_.gate) pairs.emplace_back(d2, i, j);
    }
    std::sort(pairs.begin(), pairs.end());
    std::vector<std::vector<RadarIndex>> radars(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) radars[i] = {items[i].key.first};
    for (const auto& [d2, i, j] : pairs) joinWithoutConflict(parent, radars, i, j);
  }
  // Information-weighted fusion of each group.
  std::map<int, std::vector<int>> groups;
  for (std::size_t i = 0; i < items.size(); ++i)
    groups[findRoot(parent, static_cast<int>(i))].push_back(static_cast<int>(i));
  std::vector<FusedTrack> out;
  for (const auto& [root, idx] : groups) {
    Mat3 info = Mat3::Zero();
    Vec3 eta = Vec3::Zero();
    FusedTrack f;
    for (int i : idx) {
      const Mat3 W = items[i].P.inverse();
      info += W;
      eta += W * items[i].p;
      f.members.push_back(items[i].key);
    }
    f.position = info.ldlt().solve(eta);
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace radreg::association
