#include "radreg/graph/radar_graph.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace radreg::graph {

EdgeInfo edgeInfo(const std::vector<RadarSite>& sites, const RadarPairGraph& g,
                  RadarPairAdjacency::edge_descriptor e) {
  // Over the offsets (range, azimuth, elevation) of each pair, whatever else is estimated.
  const RadarIndex a = g.adjacency()[e].a, b = g.adjacency()[e].b;
  std::int64_t count = 0;
  Mat6 Y = Mat6::Zero();
  for (const UnitIndex u : g.unitsOn(e)) {
    const LocalInformation& li = g.unit(u);
    const auto at = [&](RadarIndex r) {
      return kBiasDim * static_cast<int>(std::ranges::find(li.radars, r) - li.radars.begin());
    };
    const int oi = at(a), oj = at(b);
    count += li.measurements;
    Y.topLeftCorner<3, 3>() += li.Y.block<3, 3>(oi, oi);
    Y.topRightCorner<3, 3>() += li.Y.block<3, 3>(oi, oj);
    Y.bottomLeftCorner<3, 3>() += li.Y.block<3, 3>(oj, oi);
    Y.bottomRightCorner<3, 3>() += li.Y.block<3, 3>(oj, oj);
  }
  return pairEdge(sites, a, b, count, Y);
}

std::vector<EdgeInfo> edgeReports(const std::vector<RadarSite>& sites, const RadarPairGraph& g) {
  std::vector<EdgeInfo> out;
  for (auto [it, end] = boost::edges(g.adjacency()); it != end; ++it)
    out.push_back(edgeInfo(sites, g, *it));
  std::ranges::sort(out, [](const EdgeInfo& x, const EdgeInfo& y) {
    return std::pair(x.a, x.b) < std::pair(y.a, y.b);
  });
  return out;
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

}  // namespace radreg::graph
