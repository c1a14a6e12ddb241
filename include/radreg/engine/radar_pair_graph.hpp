// The radar-pair graph the network estimator is built on (docs/model.md sec. 9): radars are the
// vertices of a Boost.Graph adjacency_list, an edge joins two radars that share target-scans, and
// every work unit (the information accumulated from the target-scans of one radar set) is
// attached to it: a unit of one radar (a cooperative target seen by it alone) to its vertex, a
// pair's to the pair's edge, and a clique's (three radars or more) to every edge it spans.
// Fusion, the network's components and edges and the consistency checks all read this graph.
#pragma once

#include <boost/graph/adjacency_list.hpp>

#include <cstdint>
#include <deque>
#include <span>
#include <vector>

#include "radreg/engine/information.hpp"
#include "radreg/engine/types.hpp"

namespace radreg {

/// A unit's index in RadarPairGraph::unit(), in the order the units were attached.
using UnitIndex = std::int32_t;

struct RadarVertex {
  UnitIndex single_unit = -1;  ///< The unit of this radar alone, or -1.
};

struct RadarPairEdge {
  RadarIndex a = 0, b = 0;         ///< a < b.
  UnitIndex pair_unit = -1;        ///< The unit of a and b alone, or -1.
  std::vector<UnitIndex> cliques;  ///< Units of three radars or more holding a and b.
};

/// Out-edges in a std::set by target vertex: an edge is found in O(log degree), and traversals
/// visit neighbours in radar order (they depend on the radars only, not on the data's order).
using RadarPairAdjacency =
    boost::adjacency_list<boost::setS, boost::vecS, boost::undirectedS, RadarVertex, RadarPairEdge>;

/// The component of every radar of `g` (Boost.Graph connected_components), and their number.
std::vector<int> connectedComponents(const RadarPairAdjacency& g, int* count = nullptr);

/// Adds the edge of radars a < b to `g` unless it is there; returns it.
RadarPairAdjacency::edge_descriptor addPair(RadarPairAdjacency& g, RadarIndex a, RadarIndex b);

class RadarPairGraph {
 public:
  explicit RadarPairGraph(std::size_t radars = 0);
  RadarPairGraph(const RadarPairGraph& o);
  RadarPairGraph& operator=(const RadarPairGraph& o);
  RadarPairGraph(RadarPairGraph&&) noexcept = default;
  RadarPairGraph& operator=(RadarPairGraph&&) noexcept = default;

  std::size_t radars() const { return boost::num_vertices(g_); }
  const RadarPairAdjacency& adjacency() const { return g_; }

  /// The number of units, and unit `u` (0 <= u < size()).
  std::size_t size() const { return units_.size(); }
  bool empty() const { return units_.empty(); }
  const LocalInformation& unit(UnitIndex u) const { return units_[static_cast<std::size_t>(u)]; }
  LocalInformation& unit(UnitIndex u) { return units_[static_cast<std::size_t>(u)]; }

  /// The units in the lexicographic order of their radar sets: the order every sum over them
  /// runs in, so that a sum does not depend on the order the units were attached in.
  const std::vector<const LocalInformation*>& ordered() const { return ordered_; }
  /// The rank of unit `u` in ordered().
  std::size_t rank(UnitIndex u) const { return rank_[static_cast<std::size_t>(u)]; }

  /// The unit of the sorted radar set `radars`, or -1. Only reads the graph: safe from several
  /// threads at once while nothing is attached.
  UnitIndex find(std::span<const RadarIndex> radars) const;
  /// Attaches `unit`, whose sorted radar set (each below radars()) is not in the graph yet, and
  /// adds the edges it spans; returns its index.
  UnitIndex attach(LocalInformation unit);

  /// The units holding both radars of edge `e`, in radar-set order.
  std::vector<UnitIndex> unitsOn(RadarPairAdjacency::edge_descriptor e) const;

  /// The component of every radar over the edges (Boost.Graph connected_components), and their
  /// number.
  std::vector<int> components(int* count = nullptr) const;

 private:
  void rebuildOrder();
  RadarPairAdjacency g_;
  std::deque<LocalInformation> units_;  // stable addresses for ordered_
  std::vector<const LocalInformation*> ordered_;
  std::vector<std::size_t> rank_;
};

}  // namespace radreg
