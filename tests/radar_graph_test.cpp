#include "radreg/graph/radar_graph.hpp"

#include <gtest/gtest.h>

namespace radreg::graph {
namespace {

LocalInformation unit(std::vector<RadarIndex> radars, std::int64_t n) {
  LocalInformation li;
  li.radars = radars;
  const auto d = static_cast<Eigen::Index>(kBiasDim * radars.size());
  li.Y = MatX::Identity(d, d) * static_cast<double>(n);
  li.y = VecX::Zero(d);
  li.measurements = n;
  return li;
}

TEST(RadarGraph, EdgesComponentsAndCounts) {
  std::vector<RadarSite> sites(5);
  for (std::size_t i = 0; i < sites.size(); ++i) sites[i].id = std::to_string(i);
  std::map<std::vector<RadarIndex>, LocalInformation> units;
  units[{0, 1}] = unit({0, 1}, 10);
  units[{0, 1, 2}] = unit({0, 1, 2}, 4);  // a clique adds to all three of its pairs
  units[{3, 4}] = unit({3, 4}, 7);
  const RadarGraph g = buildRadarGraph(sites, units);
  EXPECT_EQ(boost::num_edges(g), 4u);
  int n = 0;
  const std::vector<int> comp = connectedComponents(g, &n);
  EXPECT_EQ(n, 2);
  EXPECT_EQ(comp[0], comp[2]);
  EXPECT_NE(comp[0], comp[3]);
  for (auto [it, end] = boost::edges(g); it != end; ++it) {
    const EdgeInfo& e = g[*it];
    if (e.a == 0 && e.b == 1) {
      EXPECT_EQ(e.common_target_scans, 14);
      EXPECT_NEAR(e.min_eigenvalue, 14.0, 1e-12);  // sigma 1: normalised = raw
    }
    if (e.a == 3) {
      EXPECT_EQ(e.common_target_scans, 7);
    }
  }
}

TEST(RadarGraph, RadarWithoutCommonTargetsIsItsOwnComponent) {
  std::vector<RadarSite> sites(3);
  std::map<std::vector<RadarIndex>, LocalInformation> units;
  units[{0, 1}] = unit({0, 1}, 3);
  int n = 0;
  const auto comp = connectedComponents(buildRadarGraph(sites, units), &n);
  EXPECT_EQ(n, 2);
  EXPECT_NE(comp[2], comp[0]);
}

}  // namespace
}  // namespace radreg::graph
