#include "engine/detail/block_cholesky.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <random>
#include <type_traits>
#include <utility>
#include <vector>

namespace radreg::detail {
namespace {

// A symmetric positive definite matrix of n blocks of F coupled as `edges` says, as block rows
// (both triangles) and dense.
template <int F>
struct BlockMatrix {
  using Block = typename BlockCholesky<F>::Block;
  std::vector<std::vector<std::pair<int, Block>>> rows;
  Eigen::MatrixXd dense;

  BlockMatrix(int n, const std::vector<std::pair<int, int>>& edges, unsigned seed)
      : rows(static_cast<std::size_t>(n)), dense(Eigen::MatrixXd::Zero(n * F, n * F)) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto random = [&] { return Block(Block::NullaryExpr([&] { return u(rng); })); };
    std::vector<double> weight(static_cast<std::size_t>(n), 0.0);
    for (auto [a, b] : edges) {
      const Block blk = random();
      add(a, b, blk);
      add(b, a, blk.transpose());
      weight[a] += blk.cwiseAbs().sum();
      weight[b] += blk.cwiseAbs().sum();
    }
    for (int a = 0; a < n; ++a) {  // diagonally dominant: well conditioned
      const Block r = random();
      add(a, a, r * r.transpose() + (weight[a] + 1.0) * Block::Identity());
    }
  }
  void add(int a, int b, const Block& blk) {
    rows[static_cast<std::size_t>(a)].emplace_back(b, blk);
    dense.template block<F, F>(a * F, b * F) += blk;
  }
  auto rowBlocks() const {
    return [this](int a, auto&& add) {
      for (const auto& [b, blk] : rows[static_cast<std::size_t>(a)]) add(b, blk);
    };
  }
};

// A grid of nx x ny radars, each coupled to those within `reach` steps.
std::vector<std::pair<int, int>> grid(int nx, int ny, int reach) {
  std::vector<std::pair<int, int>> edges;
  for (int a = 0; a < nx * ny; ++a)
    for (int b = a + 1; b < nx * ny; ++b)
      if (std::abs(a % nx - b % nx) <= reach && std::abs(a / nx - b / nx) <= reach)
        edges.emplace_back(a, b);
  return edges;
}

template <int F>
void expectSolves(const BlockMatrix<F>& A, const BlockCholesky<F>& factor, unsigned seed) {
  std::srand(seed);
  const Eigen::VectorXd rhs = Eigen::VectorXd::Random(A.dense.rows());
  Eigen::VectorXd x;
  factor.solve(rhs, x);
  const Eigen::VectorXd expected = A.dense.llt().solve(rhs);
  // Diagonally dominant, so condition numbers are small: round-off is a few ulps of the size.
  EXPECT_LT((x - expected).norm(), 1e-12 * expected.norm()) << "seed " << seed;
  EXPECT_LT((A.dense * x - rhs).norm(), 1e-12 * rhs.norm()) << "seed " << seed;
}

TEST(BlockCholesky, SolvesAGridLikeTheDenseFactorisation) {
  const BlockMatrix<3> A(64, grid(8, 8, 2), 11);
  BlockCholesky<3> factor;
  factor.analyze(64, A.rowBlocks());
  ASSERT_TRUE(factor.factorize(A.rowBlocks()));
  expectSolves(A, factor, 12);
}

TEST(BlockCholesky, EveryBlockWidth) {
  auto check = [](auto width) {
    constexpr int F = decltype(width)::value;
    const BlockMatrix<F> A(30, grid(6, 5, 1), 20 + F);
    BlockCholesky<F> factor;
    factor.analyze(30, A.rowBlocks());
    ASSERT_TRUE(factor.factorize(A.rowBlocks())) << "F = " << F;
    expectSolves(A, factor, 30 + F);
  };
  check(std::integral_constant<int, 1>{});
  check(std::integral_constant<int, 2>{});
  check(std::integral_constant<int, 4>{});
  check(std::integral_constant<int, 5>{});
}

TEST(BlockCholesky, RefactorisesNewValuesOnTheSamePattern) {
  const auto edges = grid(5, 5, 1);
  const BlockMatrix<3> A(25, edges, 1), B(25, edges, 2);
  BlockCholesky<3> factor;
  factor.analyze(25, A.rowBlocks());
  ASSERT_TRUE(factor.factorize(A.rowBlocks()));
  ASSERT_TRUE(factor.factorize(B.rowBlocks()));
  expectSolves(B, factor, 3);
}

TEST(BlockCholesky, SumsRepeatedBlocks) {
  BlockMatrix<3> A(16, grid(4, 4, 1), 5);
  // Every block given as two halves.
  for (auto& row : A.rows)
    for (std::size_t t = 0, end = row.size(); t < end; ++t) {
      row[t].second *= 0.5;
      row.push_back(row[t]);
    }
  BlockCholesky<3> factor;
  factor.analyze(16, A.rowBlocks());
  ASSERT_TRUE(factor.factorize(A.rowBlocks()));
  expectSolves(A, factor, 6);
}

TEST(BlockCholesky, OrdersAStarsHubLast) {
  // Radar 0 sees all others, which see only it: eliminated first, the hub would fill the whole
  // factor (n (n - 1) / 2 blocks); AMD eliminates it last, with no fill at all.
  const int n = 40;
  std::vector<std::pair<int, int>> edges;
  for (int b = 1; b < n; ++b) edges.emplace_back(0, b);
  const BlockMatrix<3> A(n, edges, 9);
  BlockCholesky<3> factor;
  factor.analyze(n, A.rowBlocks());
  ASSERT_TRUE(factor.factorize(A.rowBlocks()));
  EXPECT_EQ(factor.offDiagonalBlocks(), static_cast<std::size_t>(n - 1));
  expectSolves(A, factor, 10);
}

TEST(BlockCholesky, RefusesAnIndefiniteMatrix) {
  BlockMatrix<3> A(9, grid(3, 3, 1), 7);
  A.rows[4].emplace_back(4, -1e3 * Eigen::Matrix3d::Identity());
  BlockCholesky<3> factor;
  factor.analyze(9, A.rowBlocks());
  EXPECT_FALSE(factor.factorize(A.rowBlocks()));
  EXPECT_FALSE(factor.factorized());
}

}  // namespace
}  // namespace radreg::detail
