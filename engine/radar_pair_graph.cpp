#include "radreg/engine/radar_pair_graph.hpp"

#include <boost/graph/connected_components.hpp>

#include <algorithm>
#include <cassert>

namespace radreg {

namespace {

bool radarSetLess(const LocalInformation* a, const LocalInformation* b) {
  return std::ranges::lexicographical_compare(a->radars, b->radars);
}

}  // namespace

RadarPairGraph::RadarPairGraph(std::size_t radars) : g_(radars) {}

RadarPairGraph::RadarPairGraph(const RadarPairGraph& o) : g_(o.g_), units_(o.units_) {
  rebuildOrder();
}

RadarPairGraph& RadarPairGraph::operator=(const RadarPairGraph& o) {
  if (this != &o) {
    g_ = o.g_;
    units_ = o.units_;
    rebuildOrder();
  }
  return *this;
}

UnitIndex RadarPairGraph::find(std::span<const RadarIndex> radars) const {
  if (radars.empty()) return -1;
  if (radars.size() == 1) return g_[static_cast<std::size_t>(radars[0])].single_unit;
  const auto [e, found] =
      boost::edge(static_cast<std::size_t>(radars[0]), static_cast<std::size_t>(radars[1]), g_);
  if (!found) return -1;
  const RadarPairEdge& pe = g_[e];
  if (radars.size() == 2) return pe.pair_unit;
  for (const UnitIndex u : pe.cliques)
    if (std::ranges::equal(unit(u).radars, radars)) return u;
  return -1;
}

UnitIndex RadarPairGraph::attach(LocalInformation li) {
  assert(!li.radars.empty() && std::ranges::is_sorted(li.radars) && find(li.radars) < 0);
  const auto u = static_cast<UnitIndex>(units_.size());
  const std::vector<RadarIndex> radars = li.radars;
  units_.push_back(std::move(li));
  if (radars.size() == 1) {
    g_[static_cast<std::size_t>(radars[0])].single_unit = u;
  } else {
    for (std::size_t i = 0; i < radars.size(); ++i)
      for (std::size_t j = i + 1; j < radars.size(); ++j) {
        const auto e = addPair(g_, radars[i], radars[j]);
        if (radars.size() == 2)
          g_[e].pair_unit = u;
        else
          g_[e].cliques.push_back(u);
      }
  }
  // The new unit's place in radar-set order; the units after it move up one rank.
  const LocalInformation* p = &units_.back();
  const auto at = std::ranges::upper_bound(ordered_, p, radarSetLess);
  const std::size_t r = static_cast<std::size_t>(at - ordered_.begin());
  ordered_.insert(at, p);
  for (std::size_t& k : rank_)
    if (k >= r) ++k;
  rank_.push_back(r);
  return u;
}

std::vector<UnitIndex> RadarPairGraph::unitsOn(RadarPairAdjacency::edge_descriptor e) const {
  const RadarPairEdge& pe = g_[e];
  std::vector<UnitIndex> out = pe.cliques;
  if (pe.pair_unit >= 0) out.push_back(pe.pair_unit);
  std::ranges::sort(out, [&](UnitIndex x, UnitIndex y) { return rank(x) < rank(y); });
  return out;
}

std::vector<int> connectedComponents(const RadarPairAdjacency& g, int* count) {
  std::vector<int> comp(boost::num_vertices(g));
  const int n = comp.empty() ? 0 : boost::connected_components(g, comp.data());
  if (count) *count = n;
  return comp;
}

RadarPairAdjacency::edge_descriptor addPair(RadarPairAdjacency& g, RadarIndex a, RadarIndex b) {
  assert(0 <= a && a < b && static_cast<std::size_t>(b) < boost::num_vertices(g));
  const auto u = static_cast<std::size_t>(a), v = static_cast<std::size_t>(b);
  if (const auto [e, found] = boost::edge(u, v, g); found) return e;
  RadarPairEdge prop;
  prop.a = a;
  prop.b = b;
  return boost::add_edge(u, v, prop, g).first;
}

std::vector<int> RadarPairGraph::components(int* count) const {
  return connectedComponents(g_, count);
}

void RadarPairGraph::rebuildOrder() {
  ordered_.clear();
  for (const LocalInformation& li : units_) ordered_.push_back(&li);
  std::vector<std::size_t> by_rank(units_.size());
  for (std::size_t u = 0; u < by_rank.size(); ++u) by_rank[u] = u;
  std::ranges::sort(
      by_rank, [&](std::size_t x, std::size_t y) { return radarSetLess(&units_[x], &units_[y]); });
  rank_.assign(units_.size(), 0);
  for (std::size_t r = 0; r < by_rank.size(); ++r) {
    ordered_[r] = &units_[by_rank[r]];
    rank_[by_rank[r]] = r;
  }
}

}  // namespace radreg
