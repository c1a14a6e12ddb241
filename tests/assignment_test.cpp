#include "radreg/association/assignment.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <random>

#include "radreg/engine/error.hpp"

namespace radreg::association {
namespace {

// Exhaustive optimum over every partial matching (small sizes only).
double bruteForce(const MatX& c, double miss) {
  const int n = static_cast<int>(c.rows()), m = static_cast<int>(c.cols());
  double best = kForbidden;
  std::vector<char> used(static_cast<std::size_t>(m), 0);
  std::function<void(int, double, int)> rec = [&](int i, double acc, int matched) {
    if (i == n) {
      best = std::min(best, acc + miss * (n + m - 2 * matched));
      return;
    }
    rec(i + 1, acc, matched);  // row i unmatched
    for (int j = 0; j < m; ++j)
      if (!used[static_cast<std::size_t>(j)] && c(i, j) != kForbidden) {
        used[static_cast<std::size_t>(j)] = 1;
        rec(i + 1, acc + c(i, j), matched + 1);
        used[static_cast<std::size_t>(j)] = 0;
      }
  };
  rec(0, 0.0, 0);
  return best;
}

TEST(Assignment, MatchesExhaustiveSearchOnRandomRectangularProblems) {
  const std::uint64_t seed = 12345;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 5, m = 1 + (trial / 5) % 6;
    MatX c(n, m);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j) c(i, j) = u(rng) < 2.5 ? kForbidden : u(rng);
    const double miss = u(rng) * 0.6;
    const Assignment a = solveAssignment(c, miss);
    const double best = bruteForce(c, miss);
    EXPECT_NEAR(a.cost, best, 1e-9) << "seed " << seed << " trial " << trial;
    std::vector<GatedPair> gated;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < m; ++j)
        if (c(i, j) != kForbidden) gated.push_back({i, j, c(i, j)});
    EXPECT_NEAR(solveSparseAssignment(n, m, gated, miss).cost, best, 1e-9)
        << "seed " << seed << " trial " << trial;
    for (int i = 0; i < n; ++i) {
      const int j = a.row_to_col[static_cast<std::size_t>(i)];
      if (j < 0) continue;
      EXPECT_NE(c(i, j), kForbidden);
      EXPECT_EQ(a.col_to_row[static_cast<std::size_t>(j)], i);
    }
  }
}

TEST(Assignment, NoMatchIsChosenWhenPairingCostsMoreThanTwoMisses) {
  MatX c(1, 1);
  c(0, 0) = 5.0;
  EXPECT_EQ(solveAssignment(c, 2.0).row_to_col[0], -1);  // 5 > 2 + 2
  EXPECT_EQ(solveAssignment(c, 3.0).row_to_col[0], 0);   // 5 < 3 + 3
}

TEST(Assignment, SparseEqualsDenseAndRejectsBadInput) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const int n = 40, m = 35;
  MatX c = MatX::Constant(n, m, kForbidden);
  std::vector<GatedPair> pairs;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j)
      if (std::abs(i - j) <= 2 && u(rng) < 0.7) {
        c(i, j) = 4.0 * u(rng);
        pairs.push_back({i, j, c(i, j)});
      }
  EXPECT_NEAR(solveSparseAssignment(n, m, pairs, 1.5).cost, solveAssignment(c, 1.5).cost, 1e-9);
  EXPECT_THROW(solveAssignment(c, -1.0), InputError);
  EXPECT_THROW(solveSparseAssignment(2, 2, {{5, 0, 1.0}}, 1.0), InputError);
}

TEST(Assignment, NearbyPairsFindsEveryPairWithinTheRadius) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-50000.0, 50000.0);
  std::vector<Vec3> a(200), b(150);
  for (auto& p : a) p = Vec3(u(rng), u(rng), 0.0);
  for (auto& p : b) p = Vec3(u(rng), u(rng), 0.0);
  const double r = 5000.0;
  std::vector<std::pair<int, int>> brute;
  for (int i = 0; i < 200; ++i)
    for (int j = 0; j < 150; ++j)
      if ((a[i] - b[j]).head<2>().norm() <= r) brute.emplace_back(i, j);
  EXPECT_EQ(nearbyPairs(a, b, r), brute);
}

TEST(Assignment, PerPointReachSearchEqualsBruteForce) {
  // Mostly small reaches, a few wide ones on either side (coasting tracks), one infinite.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-50e3, 50e3), small(200.0, 2000.0);
  std::vector<Vec3> a(300), b(250);
  std::vector<double> ra(a.size()), rb(b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    a[i] = Vec3(u(rng), u(rng), 0.0);
    ra[i] = i % 37 == 0 ? 30e3 : small(rng);
  }
  for (std::size_t j = 0; j < b.size(); ++j) {
    b[j] = Vec3(u(rng), u(rng), 0.0);
    rb[j] = j % 41 == 0 ? 20e3 : small(rng);
  }
  ra[5] = std::numeric_limits<double>::infinity();
  std::vector<std::pair<int, int>> brute;
  for (int i = 0; i < static_cast<int>(a.size()); ++i)
    for (int j = 0; j < static_cast<int>(b.size()); ++j)
      if ((a[i] - b[j]).head<2>().norm() <= ra[i] + rb[j]) brute.emplace_back(i, j);
  EXPECT_EQ(nearbyPairs(a, ra, b, rb), brute) << "seed 11";
  EXPECT_THROW(nearbyPairs(a, {1.0}, b, rb), InputError);
}

TEST(Assignment, PointsOffTheGridAreComparedWithoutOverflow) {
  // Infinite, NaN and absurdly far coordinates (a GOSPA of a diverged track): UBSan found a
  // signed overflow in the grid hash here. Such points match nothing finite and nothing else.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<Vec3> a = {Vec3(0, 0, 0), Vec3(inf, 0, 0), Vec3(1e300, -1e300, 0),
                         Vec3(std::nan(""), 0, 0), Vec3(500, 0, 0)};
  std::vector<Vec3> b = {Vec3(100, 0, 0), Vec3(-inf, inf, 0), Vec3(1e300, -1e300, 0),
                         Vec3(400, 0, 0)};
  const std::vector<double> ra(a.size(), 200.0), rb(b.size(), 200.0);
  std::vector<std::pair<int, int>> brute;
  for (int i = 0; i < static_cast<int>(a.size()); ++i)
    for (int j = 0; j < static_cast<int>(b.size()); ++j)
      if ((a[i] - b[j]).head<2>().norm() <= ra[i] + rb[j]) brute.emplace_back(i, j);
  EXPECT_EQ(nearbyPairs(a, ra, b, rb), brute);
  EXPECT_EQ(brute, (std::vector<std::pair<int, int>>{{0, 0}, {0, 3}, {2, 2}, {4, 0}, {4, 3}}));
}

}  // namespace
}  // namespace radreg::association
