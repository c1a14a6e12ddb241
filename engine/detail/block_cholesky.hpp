// A sparse Cholesky factorisation over fixed-size blocks, for the network estimator's
// linearisation solve (docs/model.md sec. 9, eq. 13b). Not installed.
//
// The network's information is a matrix of F x F blocks, one block row per radar, coupled to the
// few dozen radars it shares targets with. A scalar sparse LDL' (Eigen's SimplicialLDLT) spends
// an index lookup on every entry; over blocks one lookup serves F^2 entries and the arithmetic
// is fixed-size Eigen: on the same fill, the factorisation runs 3.5x and the two triangular
// solves 3.1x faster than SimplicialLDLT's (bench/solve_bench.cpp; docs/performance.md).
//
// The blocks are ordered by AMD on the block pattern; the factor is up-looking (row k of L from
// a sparse triangular solve with rows 0..k-1, as in Davis' cs_chol), stored by block columns.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cassert>
#include <vector>

namespace radreg::detail {

template <int F>
class BlockCholesky {
 public:
  using Block = Eigen::Matrix<double, F, F>;
  using BlockVec = Eigen::Matrix<double, F, 1>;
  using Blocks = std::vector<Block, Eigen::aligned_allocator<Block>>;

  /// The symbolic step: the ordering and the factor's pattern, for a symmetric matrix of `n`
  /// block rows whose row `a` couples to the blocks `rowBlocks(a, add)` names: it calls
  /// add(b, block) for each block A_ab of the row (both triangles, duplicates allowed; the
  /// blocks are ignored here).
  template <class RowBlocks>
  void analyze(int n, RowBlocks&& rowBlocks) {
    n_ = n;
    // The block pattern, both triangles, for AMD. With the diagonal: without it, Eigen's AMD
    // returns the natural order (a star's hub first, and a full factor).
    std::vector<Eigen::Triplet<double>> entries;
    for (int a = 0; a < n; ++a) {
      entries.emplace_back(a, a, 1.0);
      rowBlocks(a, [&](int b, const Block&) {
        assert(b >= 0 && b < n);
        entries.emplace_back(a, b, 1.0);
        entries.emplace_back(b, a, 1.0);
      });
    }
    Eigen::SparseMatrix<double> pattern(n, n);
    pattern.setFromTriplets(entries.begin(), entries.end());
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> p;
    Eigen::AMDOrdering<int>()(pattern, p);
    // AMD's result, as SimplicialLDLT reads it: indices()[new] = old.
    order_.assign(p.indices().data(), p.indices().data() + n);
    pos_.assign(static_cast<std::size_t>(n), 0);
    for (int k = 0; k < n; ++k) pos_[order_[k]] = k;

    // Rows of A in the new order, the columns below the diagonal.
    std::vector<std::vector<int>> lower(static_cast<std::size_t>(n));
    for (int a = 0; a < n; ++a) {
      const int k = pos_[a];
      for (Eigen::SparseMatrix<double>::InnerIterator it(pattern, a); it; ++it) {
        const int i = pos_[static_cast<int>(it.row())];
        if (i < k) lower[k].push_back(i);
      }
    }
    // The elimination tree (cs_etree, with path compression through `ancestor`).
    parent_.assign(static_cast<std::size_t>(n), -1);
    std::vector<int> ancestor(static_cast<std::size_t>(n), -1);
    for (int k = 0; k < n; ++k)
      for (int i : lower[k])
        while (i != -1 && i < k) {
          const int next = ancestor[i];
          ancestor[i] = k;
          if (next == -1) parent_[i] = k;
          i = next;
        }
    // Row k of L: the nodes reached from A's row k up the tree (cs_ereach), in ascending order,
    // which is an order the up-looking solve may take them in (updates go to larger rows).
    row_start_.assign(1, 0);
    row_cols_.clear();
    std::vector<int> mark(static_cast<std::size_t>(n), -1);
    std::vector<int> count(static_cast<std::size_t>(n), 0);
    for (int k = 0; k < n; ++k) {
      mark[k] = k;
      const std::size_t first = row_cols_.size();
      for (int i : lower[k])
        for (; mark[i] != k; i = parent_[i]) {
          mark[i] = k;
          row_cols_.push_back(i);
          ++count[i];
        }
      std::sort(row_cols_.begin() + static_cast<std::ptrdiff_t>(first), row_cols_.end());
      row_start_.push_back(static_cast<int>(row_cols_.size()));
    }
    // Columns of L: the rows below the diagonal in ascending order, and for every entry of a row
    // its place in its column.
    col_start_.assign(static_cast<std::size_t>(n) + 1, 0);
    for (int i = 0; i < n; ++i) col_start_[i + 1] = col_start_[i] + count[i];
    col_rows_.assign(row_cols_.size(), 0);
    row_place_.assign(row_cols_.size(), 0);
    std::vector<int> next(col_start_.begin(), col_start_.end() - 1);
    for (int k = 0; k < n; ++k)
      for (int t = row_start_[k]; t < row_start_[k + 1]; ++t) {
        const int i = row_cols_[t];
        row_place_[t] = next[i];
        col_rows_[next[i]++] = k;
      }
    L_.assign(col_rows_.size(), Block::Zero());
    inv_diag_.assign(static_cast<std::size_t>(n), Block::Identity());
    work_.assign(static_cast<std::size_t>(n), Block::Zero());
    factorized_ = false;
  }

  /// The numeric step on a matrix of the analysed pattern, given as `analyze` takes it (now
  /// with its blocks; a block outside that pattern needs a new analyze first). False if the
  /// matrix is not numerically positive definite.
  template <class RowBlocks>
  bool factorize(RowBlocks&& rowBlocks) {
    factorized_ = false;
    for (int k = 0; k < n_; ++k) {
      Block d = Block::Zero();
      rowBlocks(order_[k], [&](int b, const Block& blk) {
        const int i = pos_[b];
        if (i < k)
          work_[i] += blk.transpose();  // A_ik
        else if (i == k)
          d += blk;
      });
      for (int t = row_start_[k]; t < row_start_[k + 1]; ++t) {
        const int i = row_cols_[t];
        // y = L_ii^-1 (A_ik - sum_j<i L_ij L_kj'), so L_ki = y'.
        const Block y = inv_diag_[i] * work_[i];
        work_[i].setZero();
        for (int p = col_start_[i]; p < row_place_[t]; ++p)
          work_[col_rows_[p]].noalias() -= L_[p] * y;
        d.noalias() -= y.transpose() * y;
        L_[row_place_[t]] = y.transpose();
      }
      const Eigen::LLT<Block> llt(d);
      if (llt.info() != Eigen::Success) return false;
      const Block lkk = llt.matrixL();
      inv_diag_[k] = lkk.template triangularView<Eigen::Lower>().solve(Block::Identity());
      if (!inv_diag_[k].allFinite()) return false;
    }
    factorized_ = true;
    return true;
  }

  bool factorized() const { return factorized_; }
  /// Blocks of L below the diagonal (the fill).
  std::size_t offDiagonalBlocks() const { return L_.size(); }

  /// x = A^-1 b, both of n blocks in the caller's order (block a at rows a F .. a F + F - 1).
  /// Solves share one scratch vector: not for concurrent calls on one factor.
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
    assert(factorized_ && b.size() == static_cast<Eigen::Index>(n_) * F);
    y_.resize(b.size());
    for (int k = 0; k < n_; ++k)
      y_.template segment<F>(k * F) = b.template segment<F>(order_[k] * F);
    for (int i = 0; i < n_; ++i) {  // L y = b, by columns
      const BlockVec yi = inv_diag_[i] * y_.template segment<F>(i * F);
      y_.template segment<F>(i * F) = yi;
      for (int p = col_start_[i]; p < col_start_[i + 1]; ++p)
        y_.template segment<F>(col_rows_[p] * F).noalias() -= L_[p] * yi;
    }
    for (int i = n_ - 1; i >= 0; --i) {  // L' x = y
      BlockVec acc = y_.template segment<F>(i * F);
      for (int p = col_start_[i]; p < col_start_[i + 1]; ++p)
        acc.noalias() -= L_[p].transpose() * y_.template segment<F>(col_rows_[p] * F);
      y_.template segment<F>(i * F) = inv_diag_[i].transpose() * acc;
    }
    x.resize(b.size());
    for (int k = 0; k < n_; ++k)
      x.template segment<F>(order_[k] * F) = y_.template segment<F>(k * F);
  }

 private:
  int n_ = 0;
  std::vector<int> order_, pos_, parent_;
  std::vector<int> row_start_, row_cols_, row_place_;  // L by rows: columns, place in column
  std::vector<int> col_start_, col_rows_;              // L by columns: rows
  Blocks L_, inv_diag_;                                // L_ri below the diagonal; L_kk^-1
  Blocks work_;                                        // the up-looking solve's column
  mutable Eigen::VectorXd y_;                          // the solves' permuted vector
  bool factorized_ = false;
};

}  // namespace radreg::detail
