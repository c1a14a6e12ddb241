// Rectangular 2-D assignment with a no-match option, by shortest augmenting paths
// (Jonker-Volgenant). Used by the local trackers (reports to tracks) and by track-to-track
// association (tracks of one radar to tracks of another).
#pragma once

#include <limits>
#include <vector>

#include "radreg/engine/types.hpp"

namespace radreg::association {

/// Marks a pair that may not be assigned (outside the gate).
inline constexpr double kForbidden = std::numeric_limits<double>::infinity();

struct Assignment {
  std::vector<int> row_to_col;  ///< Column of each row, -1 if the row is left unmatched.
  std::vector<int> col_to_row;  ///< Row of each column, -1 if unmatched.
  double cost = 0.0;            ///< Total: assigned costs plus miss_cost per unmatched item.
};

/// Minimises sum cost(i, j) over assigned pairs plus `miss_cost` for every row and every column
/// left unmatched. Entries equal to kForbidden are never assigned. `miss_cost` must be finite
/// and >= 0; costs must be finite or kForbidden. O((n + m)^3) on the (n + m)-square augmented
/// problem: for gated (sparse) problems use solveSparseAssignment.
Assignment solveAssignment(const MatX& cost, double miss_cost);

/// A gated pair: row i, column j, cost.
struct GatedPair {
  int i = 0, j = 0;
  double cost = 0.0;
};

/// The same problem given only its gated pairs over `rows` x `cols` items, by successive
/// shortest augmenting paths on the sparse graph (Dijkstra with potentials), so that sparse
/// problems cost about linearly in their size. Duplicate pairs: the cheaper counts.
Assignment solveSparseAssignment(int rows, int cols, const std::vector<GatedPair>& pairs,
                                 double miss_cost);

/// Index pairs (i, j) of points a[i], b[j] within `radius` of each other horizontally, found on
/// a uniform grid of that cell size (not all pairs); sorted. An infinite radius gives all pairs.
std::vector<std::pair<int, int>> nearbyPairs(const std::vector<Vec3>& a, const std::vector<Vec3>& b,
                                             double radius);

/// Index pairs (i, j) with |a[i] - b[j]| <= ra[i] + rb[j] horizontally: each point has its own
/// reach, so a few wide ones do not widen the search for all (a fixed radius would have to be
/// the largest, and the candidates would grow with it). A grid over b of the typical reach;
/// b points of more than four times the median reach are checked against every a. Sorted.
/// Throws InputError if the sizes differ.
std::vector<std::pair<int, int>> nearbyPairs(const std::vector<Vec3>& a,
                                             const std::vector<double>& ra,
                                             const std::vector<Vec3>& b,
                                             const std::vector<double>& rb);

}  // namespace radreg::association
