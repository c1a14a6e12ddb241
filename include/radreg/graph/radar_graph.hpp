// Reports on the radar-pair graph (Boost.Graph): an edge's shared target-scans and how well it
// fixes the pair's relative offsets, read from the network estimator's graph
// (engine/radar_pair_graph.hpp) as it is.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "radreg/engine/network_estimator.hpp"
#include "radreg/engine/radar_pair_graph.hpp"

namespace radreg::graph {

struct EdgeInfo {
  RadarIndex a = 0, b = 0;
  std::int64_t common_target_scans = 0;
  /// Smallest and largest eigenvalue of the noise-normalised information of the two radars'
  /// biases from their shared target-scans (principal block of each unit that holds both).
  double min_eigenvalue = 0.0;
  double max_eigenvalue = 0.0;
};

/// The edge of radars a and b with `common_target_scans` shared and `Y` the information of
/// their offsets (range, azimuth, elevation of a, then of b), whose noise-normalised
/// eigenvalues it gives.
EdgeInfo pairEdge(const std::vector<RadarSite>& sites, RadarIndex a, RadarIndex b,
                  std::int64_t common_target_scans, const Mat6& Y);

/// The report of edge `e` of the estimator's graph: the target-scans of every unit holding both
/// radars, and the information of their offsets summed over those units in radar-set order.
EdgeInfo edgeInfo(const std::vector<RadarSite>& sites, const RadarPairGraph& g,
                  RadarPairAdjacency::edge_descriptor e);

/// The reports of every edge of `g`, ordered by (a, b).
std::vector<EdgeInfo> edgeReports(const std::vector<RadarSite>& sites, const RadarPairGraph& g);

}  // namespace radreg::graph
