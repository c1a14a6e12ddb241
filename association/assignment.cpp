#include "radreg/association/assignment.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <numeric>
#include <queue>
#include <unordered_map>

#include "radreg/engine/error.hpp"

namespace radreg::association {

namespace {

// The optimal assignment of an N x N problem of costs c(i, j) (0-based): p[j] is the 1-based
// row of column j - 1 (p[0] unused). Shortest augmenting paths with potentials u (rows), v
// (columns); 1-based with a virtual column 0, as in the classical O(N^3) formulation.
template <class Cost>
std::vector<int> hungarian(int N, const Cost& c) {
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
  return p;
}

}  // namespace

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
  const std::vector<int> p = hungarian(N, c);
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

namespace {

// Successive shortest paths on one connected problem (see solveSparseAssignment).
// Total = miss * (rows + cols) + sum over matched pairs of (c - 2 miss): a minimum-cost
// matching of any size on the edges with c < 2 miss (no other edge can be in an optimum).
// Successive shortest paths on the residual graph source -> rows -> columns -> sink, with
// Dijkstra on reduced costs, stopped once the sink is settled, while the shortest path still
// lowers the cost: an augmentation explores only the part of the component nearer than its
// path, so large sparse components stay near linear.
class ShortestPaths {
 public:
  ShortestPaths(int rows, int cols, const std::vector<GatedPair>& pairs, double miss_cost)
      : rows_(rows), cols_(cols), miss_(miss_cost), T_(rows + cols + 1), V_(rows + cols + 2) {
    g_.resize(at(V_));
    for (int i = 0; i < rows; ++i) add(kSource, 1 + i, 0.0);
    for (const GatedPair& p : pairs)
      if (p.cost < 2.0 * miss_cost) add(1 + p.i, 1 + rows + p.j, p.cost - 2.0 * miss_cost);
    for (int j = 0; j < cols; ++j) add(1 + rows + j, T_, 0.0);
    initialPotentials();
  }

  Assignment solve() {
    dist_.resize(at(V_));
    prev_node_.resize(at(V_));
    prev_arc_.resize(at(V_));
    while (searchSink() && augmentIfCheaper()) {
    }
    return matching();
  }

 private:
  struct Arc {
    int to, rev;
    int cap;
    double cost;
  };
  static constexpr int kSource = 0;
  static std::size_t at(int v) { return static_cast<std::size_t>(v); }

  void add(int u, int v, double c) {
    g_[at(u)].push_back({v, static_cast<int>(g_[at(v)].size()), 1, c});
    g_[at(v)].push_back({u, static_cast<int>(g_[at(u)].size()) - 1, 0, -c});
  }

  // Shortest distances in the initial DAG (arc costs may be negative).
  void initialPotentials() {
    pot_.assign(at(V_), 0.0);
    for (int i = 0; i < rows_; ++i)
      for (const Arc& e : g_[at(1 + i)])
        if (e.cap > 0 && e.to > rows_) pot_[at(e.to)] = std::min(pot_[at(e.to)], e.cost);
    for (int j = 0; j < cols_; ++j) pot_[at(T_)] = std::min(pot_[at(T_)], pot_[at(1 + rows_ + j)]);
  }

  // Dijkstra on reduced costs from the source until the sink is settled; false when the sink
  // is unreachable. Then the potentials move: the nodes not settled by dT, every node with a
  // distance below dT was settled before T, so reduced costs stay >= 0 on every residual arc.
  bool searchSink() {
    const double inf = std::numeric_limits<double>::infinity();
    using Item = std::pair<double, int>;
    std::fill(dist_.begin(), dist_.end(), inf);
    dist_[kSource] = 0.0;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> pq;
    pq.push({0.0, kSource});
    while (!pq.empty()) {
      const auto [d, u] = pq.top();
      pq.pop();
      if (d > dist_[at(u)]) continue;
      if (u == T_) break;  // settled: the rest of the component is not needed for this path
      const auto& arcs = g_[at(u)];
      for (std::size_t k = 0; k < arcs.size(); ++k) {
        const Arc& e = arcs[k];
        if (e.cap <= 0) continue;
        // Reduced costs are >= 0 up to rounding; clamp so that Dijkstra stays valid.
        const double rc = std::max(0.0, e.cost + pot_[at(u)] - pot_[at(e.to)]);
        if (d + rc < dist_[at(e.to)]) {
          dist_[at(e.to)] = d + rc;
          prev_node_[at(e.to)] = u;
          prev_arc_[at(e.to)] = static_cast<int>(k);
          pq.push({d + rc, e.to});
        }
      }
    }
    const double dT = dist_[at(T_)];
    if (!std::isfinite(dT)) return false;
    for (int v = 0; v < V_; ++v) pot_[at(v)] += std::min(dist_[at(v)], dT);
    return true;
  }

  Arc& pathArc(int v) { return g_[at(prev_node_[at(v)])][at(prev_arc_[at(v)])]; }

  // The path's true cost must lower the total, or matching more does not pay; then it is
  // augmented.
  bool augmentIfCheaper() {
    double path = 0.0;
    for (int v = T_; v != kSource; v = prev_node_[at(v)]) path += pathArc(v).cost;
    if (!(path < 0.0)) return false;
    for (int v = T_; v != kSource; v = prev_node_[at(v)]) {
      Arc& e = pathArc(v);
      e.cap -= 1;
      g_[at(v)][at(e.rev)].cap += 1;
    }
    return true;
  }

  Assignment matching() const {
    Assignment out;
    out.row_to_col.assign(at(rows_), -1);
    out.col_to_row.assign(at(cols_), -1);
    int matched = 0;
    for (int i = 0; i < rows_; ++i)
      for (const Arc& e : g_[at(1 + i)])
        if (e.to > rows_ && e.to < T_ && e.cap == 0) {
          const int j = e.to - 1 - rows_;
          out.row_to_col[at(i)] = j;
          out.col_to_row[at(j)] = i;
          out.cost += e.cost + 2.0 * miss_;
          ++matched;
        }
    out.cost += miss_ * (rows_ + cols_ - 2 * matched);
    return out;
  }

  int rows_, cols_;
  double miss_;
  int T_, V_;
  std::vector<std::vector<Arc>> g_;
  std::vector<double> pot_, dist_;
  std::vector<int> prev_node_, prev_arc_;
};

Assignment shortestPaths(int rows, int cols, const std::vector<GatedPair>& pairs,
                         double miss_cost) {
  return ShortestPaths(rows, cols, pairs, miss_cost).solve();
}

}  // namespace

Assignment solveSparseAssignment(int rows, int cols, const std::vector<GatedPair>& pairs,
                                 double miss_cost) {
  if (!(std::isfinite(miss_cost) && miss_cost >= 0.0))
    throw InputError("miss_cost", "must be finite and >= 0, got " + std::to_string(miss_cost));
  for (const GatedPair& p : pairs) {
    if (p.i < 0 || p.i >= rows || p.j < 0 || p.j >= cols)
      throw InputError("pairs", "index (" + std::to_string(p.i) + ", " + std::to_string(p.j) +
                                    ") outside " + std::to_string(rows) + " x " +
                                    std::to_string(cols));
    if (!std::isfinite(p.cost))
      throw InputError("pairs", "cost must be finite, got " + std::to_string(p.cost));
  }
  // Independent components of the gating graph, each solved on its own (local indices).
  Assignment out;
  out.row_to_col.assign(static_cast<std::size_t>(rows), -1);
  out.col_to_row.assign(static_cast<std::size_t>(cols), -1);
  std::vector<int> parent(static_cast<std::size_t>(rows + cols));
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int x) {
    while (parent[static_cast<std::size_t>(x)] != x)
      x = parent[static_cast<std::size_t>(x)] =
          parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
    return x;
  };
  for (const GatedPair& p : pairs)
    if (p.cost < 2.0 * miss_cost) parent[static_cast<std::size_t>(root(p.i))] = root(rows + p.j);
  std::map<int, std::vector<const GatedPair*>> comp;
  for (const GatedPair& p : pairs)
    if (p.cost < 2.0 * miss_cost) comp[root(p.i)].push_back(&p);
  for (const auto& [r, ps] : comp) {
    std::map<int, int> ri, cj;
    for (const GatedPair* p : ps) {
      ri.emplace(p->i, 0);
      cj.emplace(p->j, 0);
    }
    std::vector<int> row_of, col_of;
    for (auto& [i, pos] : ri) {
      pos = static_cast<int>(row_of.size());
      row_of.push_back(i);
    }
    for (auto& [j, pos] : cj) {
      pos = static_cast<int>(col_of.size());
      col_of.push_back(j);
    }
    std::vector<GatedPair> local;
    local.reserve(ps.size());
    for (const GatedPair* p : ps) local.push_back({ri[p->i], cj[p->j], p->cost});
    const Assignment sol = shortestPaths(static_cast<int>(row_of.size()),
                                         static_cast<int>(col_of.size()), local, miss_cost);
    for (std::size_t k = 0; k < sol.row_to_col.size(); ++k) {
      const int col = sol.row_to_col[k];
      if (col < 0) continue;
      out.row_to_col[static_cast<std::size_t>(row_of[k])] = col_of[static_cast<std::size_t>(col)];
      out.col_to_row[static_cast<std::size_t>(col_of[static_cast<std::size_t>(col)])] = row_of[k];
    }
    out.cost += sol.cost - miss_cost * static_cast<double>(row_of.size() + col_of.size());
  }
  out.cost += miss_cost * (rows + cols);
  return out;
}

std::vector<std::pair<int, int>> nearbyPairs(const std::vector<Vec3>& a, const std::vector<Vec3>& b,
                                             double radius) {
  if (!(radius >= 0.0)) return {};
  return nearbyPairs(a, std::vector<double>(a.size(), radius), b,
                     std::vector<double>(b.size(), 0.0));
}

namespace {

// The pairs of a and the `normal_b` points of b within their reaches (a's plus b's, at most
// rb_max), found on a grid of cells of side `cell` (finite), into `out`.
void gridPairs(const std::vector<Vec3>& a, const std::vector<double>& ra,
               const std::vector<Vec3>& b, const std::vector<double>& rb,
               const std::vector<int>& normal_b, double rb_max, double cell,
               std::vector<std::pair<int, int>>& out) {
  auto near = [&](int i, int j) {
    return (a[static_cast<std::size_t>(i)] - b[static_cast<std::size_t>(j)]).head<2>().norm() <=
           ra[static_cast<std::size_t>(i)] + rb[static_cast<std::size_t>(j)];
  };
  auto coord = [&](double x) { return static_cast<std::int64_t>(std::floor(x / cell)); };
  // Only cells that an int64 holds with room for the search offsets; a point beyond
  // (non-finite, or absurdly far) is compared with every point instead.
  constexpr double kMaxCell = 4.5e15;  // 2^52
  auto gridable = [&](const Vec3& p) {
    return std::abs(p.x() / cell) < kMaxCell && std::abs(p.y() / cell) < kMaxCell;
  };
  struct Hash {
    std::size_t operator()(const std::pair<std::int64_t, std::int64_t>& c) const {
      // Unsigned: the mixing may wrap, which signed arithmetic may not.
      const auto x = static_cast<std::uint64_t>(c.first), y = static_cast<std::uint64_t>(c.second);
      return std::hash<std::uint64_t>()(x * 73856093ULL ^ y * 19349663ULL);
    }
  };
  std::unordered_map<std::pair<std::int64_t, std::int64_t>, std::vector<int>, Hash> grid;
  std::vector<int> off_grid_b;
  for (int j : normal_b) {
    const Vec3& p = b[static_cast<std::size_t>(j)];
    if (gridable(p))
      grid[{coord(p.x()), coord(p.y())}].push_back(j);
    else
      off_grid_b.push_back(j);
  }
  for (int j : off_grid_b)
    for (int i = 0; i < static_cast<int>(a.size()); ++i)
      if (near(i, j)) out.emplace_back(i, j);
  for (int i = 0; i < static_cast<int>(a.size()); ++i) {
    const double reach = ra[static_cast<std::size_t>(i)] + rb_max;
    const double span = std::ceil(reach / cell);
    // A reach wider than the occupied grid, or a point off the grid: every gridded b point
    // is a candidate.
    if (!(span * span * 4.0 <= static_cast<double>(grid.size())) ||
        !gridable(a[static_cast<std::size_t>(i)])) {
      for (const auto& [key, cell_points] : grid)
        for (int j : cell_points)
          if (near(i, j)) out.emplace_back(i, j);
      continue;
    }
    const auto k = static_cast<std::int64_t>(span);
    const std::int64_t cx = coord(a[static_cast<std::size_t>(i)].x()),
                       cy = coord(a[static_cast<std::size_t>(i)].y());
    for (std::int64_t dx = -k; dx <= k; ++dx)
      for (std::int64_t dy = -k; dy <= k; ++dy) {
        const auto it = grid.find({cx + dx, cy + dy});
        if (it == grid.end()) continue;
        for (int j : it->second)
          if (near(i, j)) out.emplace_back(i, j);
      }
  }
}

}  // namespace

std::vector<std::pair<int, int>> nearbyPairs(const std::vector<Vec3>& a,
                                             const std::vector<double>& ra,
                                             const std::vector<Vec3>& b,
                                             const std::vector<double>& rb) {
  if (ra.size() != a.size() || rb.size() != b.size())
    throw InputError("reach", "one reach per point is needed: " + std::to_string(ra.size()) +
                                  " for " + std::to_string(a.size()) + " and " +
                                  std::to_string(rb.size()) + " for " + std::to_string(b.size()));
  std::vector<std::pair<int, int>> out;
  if (a.empty() || b.empty()) return out;
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const double wide_b = 4.0 * median(rb);
  std::vector<int> normal_b, wide;
  double rb_max = 0.0;
  for (int j = 0; j < static_cast<int>(b.size()); ++j) {
    if (!(rb[static_cast<std::size_t>(j)] <= wide_b)) {
      wide.push_back(j);
      continue;
    }
    normal_b.push_back(j);
    rb_max = std::max(rb_max, rb[static_cast<std::size_t>(j)]);
  }
  auto near = [&](int i, int j) {
    return (a[static_cast<std::size_t>(i)] - b[static_cast<std::size_t>(j)]).head<2>().norm() <=
           ra[static_cast<std::size_t>(i)] + rb[static_cast<std::size_t>(j)];
  };
  for (int j : wide)
    for (int i = 0; i < static_cast<int>(a.size()); ++i)
      if (near(i, j)) out.emplace_back(i, j);
  if (!normal_b.empty()) {
    const double cell = std::max(median(ra) + rb_max, 1e-9);
    if (!std::isfinite(cell)) {
      for (int i = 0; i < static_cast<int>(a.size()); ++i)
        for (int j : normal_b)
          if (near(i, j)) out.emplace_back(i, j);
    } else {
      gridPairs(a, ra, b, rb, normal_b, rb_max, cell, out);
    }
  }
  std::sort(out.begin(), out.end());  // deterministic, whatever the hashing
  return out;
}

}  // namespace radreg::association
