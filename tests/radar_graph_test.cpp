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

// Units attached out of radar-set order: the graph finds each by its set, sums in set order.
RadarPairGraph exampleGraph() {
  RadarPairGraph g(5);
  g.attach(unit({3, 4}, 7));
  g.attach(unit({0, 1, 2}, 4));  // a clique adds to all three of its pairs
  g.attach(unit({0, 1}, 10));
  g.attach(unit({2}, 2));  // one radar alone (a cooperative target): on its vertex
  return g;
}

TEST(RadarGraph, UnitsAreFoundByTheirRadarSetAndOrderedByIt) {
  const RadarPairGraph g = exampleGraph();
  EXPECT_EQ(g.size(), 4u);
  EXPECT_EQ(boost::num_edges(g.adjacency()), 4u);
  const std::vector<RadarIndex> s01{0, 1}, s012{0, 1, 2}, s2{2}, s34{3, 4}, s02{0, 2},
      s013{0, 1, 3}, s14{1, 4};
  EXPECT_EQ(g.find(s34), 0);
  EXPECT_EQ(g.find(s012), 1);
  EXPECT_EQ(g.find(s01), 2);
  EXPECT_EQ(g.find(s2), 3);
  EXPECT_EQ(g.find(s02), -1);   // an edge of the clique, without a pair unit of its own
  EXPECT_EQ(g.find(s013), -1);  // a clique on an existing edge, not attached
  EXPECT_EQ(g.find(s14), -1);   // no such edge
  std::vector<std::vector<RadarIndex>> order;
  for (const LocalInformation* li : g.ordered()) order.push_back(li->radars);
  EXPECT_EQ(order, (std::vector<std::vector<RadarIndex>>{s01, s012, s2, s34}));
  for (UnitIndex u = 0; u < 4; ++u) EXPECT_EQ(g.ordered()[g.rank(u)], &g.unit(u));
  const RadarPairGraph copy = g;  // a copy points into its own units
  EXPECT_EQ(copy.ordered()[0], &copy.unit(2));
  const auto [e, found] = boost::edge(0, 1, g.adjacency());
  ASSERT_TRUE(found);
  EXPECT_EQ(g.unitsOn(e), (std::vector<UnitIndex>{2, 1}));  // {0,1} before {0,1,2}
}

TEST(RadarGraph, EdgesComponentsAndCounts) {
  std::vector<RadarSite> sites(5);
  for (std::size_t i = 0; i < sites.size(); ++i) sites[i].id = std::to_string(i);
  const RadarPairGraph g = exampleGraph();
  int n = 0;
  const std::vector<int> comp = g.components(&n);
  EXPECT_EQ(n, 2);
  EXPECT_EQ(comp[0], comp[2]);
  EXPECT_NE(comp[0], comp[3]);
  const std::vector<EdgeInfo> edges = edgeReports(sites, g);
  ASSERT_EQ(edges.size(), 4u);
  const std::vector<std::pair<RadarIndex, RadarIndex>> pairs{{0, 1}, {0, 2}, {1, 2}, {3, 4}};
  for (std::size_t i = 0; i < edges.size(); ++i)
    EXPECT_EQ(std::pair(edges[i].a, edges[i].b), pairs[i]);
  EXPECT_EQ(edges[0].common_target_scans, 14);
  EXPECT_NEAR(edges[0].min_eigenvalue, 14.0, 1e-12);  // sigma 1: normalised = raw
  EXPECT_EQ(edges[1].common_target_scans, 4);
  EXPECT_EQ(edges[3].common_target_scans, 7);
}

TEST(RadarGraph, RadarWithoutCommonTargetsIsItsOwnComponent) {
  RadarPairGraph g(3);
  g.attach(unit({0, 1}, 3));
  int n = 0;
  const auto comp = g.components(&n);
  EXPECT_EQ(n, 2);
  EXPECT_NE(comp[2], comp[0]);
}

}  // namespace
}  // namespace radreg::graph
