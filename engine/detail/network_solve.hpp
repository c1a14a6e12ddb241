// The network estimator's linearisation solve: its cached factorisation and scratch, shared by
// the files that implement NetworkEstimator. Not installed.
#pragma once

#include <Eigen/SparseCore>

#include <cstdint>
#include <utility>
#include <variant>
#include <vector>

#include "block_cholesky.hpp"
#include "radreg/engine/network_estimator.hpp"

namespace radreg {

struct NetworkEstimator::SolveCache {
  // The system is solved over blocks of `width` components, one per radar with a component
  // to solve for: its first `width` components when all such radars solve for the same first
  // few (the common case: range, azimuth and elevation), else all kBiasDim of them, the fixed
  // ones padded (scale 0, so they leave the system, and an identity diagonal, so it stays
  // positive definite; their solution is 0).
  int width = kBiasDim;
  std::vector<int> block;         // radar -> its block, -1 if it has none
  std::vector<RadarIndex> radar;  // block -> radar
  VecX scale;                     // noise scale per block component, 0 where padded
  VecX pad;                       // 1 where padded, else 0
  // The priors' information, noise-normalised over the block components: a sparse matrix for
  // the product, and by block rows (block, kBiasDim block whose top-left width x width part is
  // used) for the factorisation; and their information vector, over all components.
  Eigen::SparseMatrix<double> prior;
  std::vector<std::vector<std::pair<int, MatB>>> prior_rows;
  VecX prior_y;
  std::variant<detail::BlockCholesky<1>, detail::BlockCholesky<2>, detail::BlockCholesky<3>,
               detail::BlockCholesky<4>, detail::BlockCholesky<5>>
      factor;
  std::uint64_t analyzed_version = ~std::uint64_t{0};
  bool factorized = false;  // factor holds a factorisation usable as a preconditioner
  bool refresh = false;     // the last iterative solve was slow: factorise next time
  // The normalised information of one solve, by block rows of `width` x `width` blocks
  // (column-major, packed): row a's blocks are [packed_start[a], packed_start[a + 1]), with
  // their block columns in packed_col.
  std::vector<int> packed_start, packed_col;
  std::vector<double> packed;
  VecX Ap, r, z, p;    // scratch of the conjugate gradients
  int iterations = 0;  // of the last iterative solve
};

}  // namespace radreg
