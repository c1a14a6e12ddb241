#include "radreg/graph/radar_graph.hpp"

#include <boost/graph/connected_components.hpp>

#include <Eigen/Eigenvalues>

namespace radreg::graph {

RadarGraph buildRadarGraph(const std::vector<RadarSite>& sites,
                           const std::map<std::vector<RadarIndex>, LocalInformation>& units) {
  // Over the offsets (range, azimuth, elevation) of each pair, whatever else is estimated.
  std::map<std::pair<RadarIndex, RadarIndex>, std::pair<std::int64_t, Mat6>> pairs;
  for (const auto& [radars, li] : units) {
    for (std::size_t i = 0; i < radars.size(); ++i) {
      for (std::size_t j = i + 1; j < radars.size(); ++j) {
        auto& [count, Y] = pairs.try_emplace({radars[i], radars[j]}, 0, Mat6::Zero()).first->second;
        count += li.measurements;
        const int oi = kBiasDim * static_cast<int>(i), oj = kBiasDim * static_cast<int>(j);
        Y.topLeftCorner<3, 3>() += li.Y.block<3, 3>(oi, oi);
        Y.topRightCorner<3, 3>() += li.Y.block<3, 3>(oi, oj);
        Y.bottomLeftCorner<3, 3>() += li.Y.block<3, 3>(oj, oi);
        Y.bottomRightCorner<3, 3>() += li.Y.block<3, 3>(oj, oj);
      }
    }
  }
  RadarGraph g(sites.size());
  for (const auto& [ab, cy] : pairs)
    boost::add_edge(static_cast<std::size_t>(ab.first), static_cast<std::size_t>(ab.second),
                    pairEdge(sites, ab.first, ab.second, cy.first, cy.second), g);
  return g;
}

EdgeInfo pairEdge(const std::vector<RadarSite>& sites, RadarIndex a, RadarIndex b,
                  std::int64_t common_target_scans, const Mat6& Y) {
  Vec6 s;
  s << sites[a].sigma, sites[b].sigma;
  const Mat6 Yn = s.asDiagonal() * Y * s.asDiagonal();
  Eigen::SelfAdjointEigenSolver<Mat6> eig(Yn, Eigen::EigenvaluesOnly);
  EdgeInfo e;
  e.a = a;
  e.b = b;
  e.common_target_scans = common_target_scans;
  e.min_eigenvalue = eig.eigenvalues()[0];
  e.max_eigenvalue = eig.eigenvalues()[5];
  return e;
}

std::vector<int> connectedComponents(const RadarGraph& g, int* count) {
  std::vector<int> comp(boost::num_vertices(g));
  const int n = comp.empty() ? 0 : boost::connected_components(g, comp.data());
  if (count) *count = n;
  return comp;
}

}  // namespace radreg::graph
