// Grouping tracks into aircraft (union-find with one track per radar in a group) and a bound on a
// covariance's spread: shared by the front end's association and its fused picture. Private.
#pragma once

#include <algorithm>
#include <iterator>
#include <vector>

#include "radreg/engine/types.hpp"

namespace radreg::association::detail {

inline int findRoot(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

// A bound on the largest eigenvalue of P's horizontal block (SPD: its trace). The search is
// horizontal, and d' S^-1 d <= gate implies |d_xy|^2 <= gate * lambda_max(S_xy), since the
// marginal of the horizontal components never costs more than the full distance.
inline double largestEigenvalueBound(const Mat3& P) { return P(0, 0) + P(1, 1); }

// Joins the groups of x and y unless that puts two tracks of one radar in a group; `radars[r]`
// holds the sorted radars of the group rooted at r. Returns whether they are joined.
inline bool joinWithoutConflict(std::vector<int>& parent,
                                std::vector<std::vector<RadarIndex>>& radars, int x, int y) {
  x = findRoot(parent, x);
  y = findRoot(parent, y);
  if (x == y) return true;
  std::vector<RadarIndex> both;
  std::set_intersection(radars[x].begin(), radars[x].end(), radars[y].begin(), radars[y].end(),
                        std::back_inserter(both));
  if (!both.empty()) return false;  // conflict
  std::vector<RadarIndex> merged;
  std::merge(radars[x].begin(), radars[x].end(), radars[y].begin(), radars[y].end(),
             std::back_inserter(merged));
  parent[y] = x;
  radars[x] = std::move(merged);
  return true;
}

}  // namespace radreg::association::detail
