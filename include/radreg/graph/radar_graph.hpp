// The radar-pair graph (Boost.Graph): radars are vertices, an edge joins two radars that
// observed common targets. Its connected components are separate registration problems.
#pragma once

#include <boost/graph/adjacency_list.hpp>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "radreg/engine/network_estimator.hpp"

namespace radreg::graph {

struct EdgeInfo {
  RadarIndex a = 0, b = 0;
  std::int64_t common_target_scans = 0;
  /// Smallest and largest eigenvalue of the noise-normalised information of the two radars'
  /// biases from their shared target-scans (principal block of each unit that holds both).
  double min_eigenvalue = 0.0;
  double max_eigenvalue = 0.0;
};

using RadarGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS,
                                         boost::no_property, EdgeInfo>;

/// The edge of radars a and b with `common_target_scans` shared and `Y` the information of
/// their offsets (range, azimuth, elevation of a, then of b), whose noise-normalised
/// eigenvalues it gives.
EdgeInfo pairEdge(const std::vector<RadarSite>& sites, RadarIndex a, RadarIndex b,
                  std::int64_t common_target_scans, const Mat6& Y);

/// Builds the graph over `sites.size()` radars from the work units' accumulated information.
RadarGraph buildRadarGraph(const std::vector<RadarSite>& sites,
                           const std::map<std::vector<RadarIndex>, LocalInformation>& units);

/// Component index of every radar, and the number of components.
std::vector<int> connectedComponents(const RadarGraph& g, int* count = nullptr);

}  // namespace radreg::graph
