// The network estimator's linearisation solve: its cached factorisation and scratch, shared by
// the files that implement NetworkEstimator. Not installed.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "radreg/engine/network_estimator.hpp"

namespace radreg {

struct NetworkEstimator::SolveCache {
  std::vector<int> slot;  // free component -> row of the reduced system, -1 if fixed
  int size = 0;
  VecX scale;
  std::vector<int> radar_free;  // per radar: its first radar_free components are solved for
  int uniform_free = kBiasDim;  // the count all radars with any share; kBiasDim if they differ
  // The priors' information, noise-normalised over the reduced system's rows (lower triangle
  // for the factorisation, full for the product), and their information vector.
  Eigen::SparseMatrix<double> prior_lower, prior_full;
  VecX prior_y;
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::SparseMatrix<double> A;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  std::uint64_t analyzed_version = ~std::uint64_t{0};
  bool factorized = false;  // ldlt holds a factorisation usable as a preconditioner
  bool refresh = false;     // the last iterative solve was slow: factorise next time
  VecX full_in, full_out;   // scratch of the product
  int iterations = 0;       // of the last iterative solve
};

}  // namespace radreg
