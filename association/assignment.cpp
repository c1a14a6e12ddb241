#include "radreg/association/assignment.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "radreg/engine/error.hpp"

namespace radreg::association {

Assignment solveAssignment(const MatX& cost, double miss_cost) {
  if (!(std::isfinite(miss_cost) && miss_cost >= 0.0))
    throw InputError("miss_cost", "must be finite and >= 0, got " + std::to_string(miss_cost));
  const int n = static_cast<int>(cost.rows()), m = static_cast<int>(cost.cols());
  Assignment out;
  out.row_to_col.assign(static_cast<std::size_t>(n), -1);
  out.col_to_row.assign(static_cast<std::size_t>(m), -1);
  if (n == 0 || m == 0) {
    out.cost = miss_cost * (n + m);
    return out;
  }
  // Augmented square problem of size N = n + m: row i may take column j (cost) or its own
  // dummy column m + i (miss); column j may be taken by its dummy row n + j (miss); dummy
  // rows take dummy columns for free. Forbidden entries get a cost no optimum would pay.
  const int N = n + m;
  double largest = miss_cost;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double v = cost(i, j);
      if (v == kForbidden) continue;
      if (!std::isfinite(v))
        throw InputError("cost", "entries must be finite or kForbidden, got " + std::to_string(v) +
                                     " at (" + std::to_string(i) + ", " + std::to_string(j) + ")");
      largest = std::max(largest, std::abs(v));
    }
  const double big = (largest + 1.0) * 4.0 * N;  // more than any assignment of finite entries
  auto c = [&](int i, int j) -> double {
    if (i < n && j < m) {
      const double v = cost(i, j);
      return v == kForbidden ? big : v;
    }
    if (i < n) return j - m == i ? miss_cost : big;
    if (j < m) return i - n == j ? miss_cost : big;
    return 0.0;
  };
  // Shortest augmenting paths with potentials u (rows), v (columns); 1-based with a virtual
  // column 0, as in the classical O(N^3) formulation.
  std::vector<double> u(N + 1, 0.0), v(N + 1, 0.0), minv(N + 1);
  std::vector<int> p(N + 1, 0), way(N + 1, 0);
  std::vector<char> used(N + 1);
  for (int i = 1; i <= N; ++i) {
    p[0] = i;
    int j0 = 0;
    std::fill(minv.begin(), minv.end(), std::numeric_limits<double>::infinity());
    std::fill(used.begin(), used.end(), 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = std::numeric_limits<double>::infinity();
      int j1 = 0;
      for (int j = 1; j <= N; ++j) {
        if (used[j]) continue;
        const double cur = c(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= N; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0);
  }
  for (int j = 1; j <= N; ++j) {
    const int i = p[j] - 1, col = j - 1;
    if (i < n && col < m && cost(i, col) != kForbidden) {
      out.row_to_col[static_cast<std::size_t>(i)] = col;
      out.col_to_row[static_cast<std::size_t>(col)] = i;
      out.cost += cost(i, col);
    }
  }
  for (int i = 0; i < n; ++i)
    if (out.row_to_col[static_cast<std::size_t>(i)] < 0) out.cost += miss_cost;
  for (int j = 0; j < m; ++j)
    if (out.col_to_row[static_cast<std::size_t>(j)] < 0) out.cost += miss_cost;
  return out;
}

}  // namespace radreg::association
