// The network estimator's linearisation solve: a sparse LDL' over the 3x3 blocks, and
// conjugate gradients preconditioned by the last factorisation (docs/model.md, sec. 9).
#include <algorithm>
#include <chrono>
#include <cmath>

#include "radreg/engine/detail/network_solve.hpp"
#include "radreg/engine/prior.hpp"
#include "radreg/engine/solver.hpp"

namespace radreg {

bool NetworkEstimator::linearizationSolve(VecX& b) {
  struct Timed {  // the solve's wall time, however it returns
    SolveCounts& counts;
    std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
    ~Timed() {
      ++counts.solves;
      counts.seconds +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
  } timed{solve_counts_};
  if (!solve_) {
    solve_ = std::make_unique<SolveCache>();
    const int n = info_.dim();
    solve_->slot.assign(static_cast<std::size_t>(n), -1);
    for (int i = 0; i < n; ++i)
      if (!fixed_[i]) solve_->slot[i] = solve_->size++;
    solve_->scale = noiseScale(sites_);
    // Per radar, its solved components if they are its first f (else kBiasDim: all its block),
    // and the f all radars share, if they do (kBiasDim otherwise).
    solve_->radar_free.assign(static_cast<std::size_t>(info_.numRadars()), 0);
    int uniform = 0;
    for (int r = 0; r < info_.numRadars(); ++r) {
      int f = 0;
      while (f < kBiasDim && !fixed_[biasOffset(r) + f]) ++f;
      for (int k = f; k < kBiasDim; ++k)
        if (!fixed_[biasOffset(r) + k]) f = kBiasDim;  // not a prefix: the whole block
      solve_->radar_free[static_cast<std::size_t>(r)] = f;
      if (f > 0) uniform = uniform == 0 || uniform == f ? f : kBiasDim;
    }
    solve_->uniform_free = uniform == 0 ? kBiasDim : uniform;
    const BiasInformation p = priorTerm(options_.priors, options_.prior, n);
    solve_->prior_y = p.y;
    std::vector<Eigen::Triplet<double>> lower, full;
    const VecX& s = solve_->scale;
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int si = solve_->slot[i], sj = solve_->slot[j];
        if (p.Y(i, j) == 0.0 || si < 0 || sj < 0) continue;
        full.emplace_back(si, sj, p.Y(i, j) * s[i] * s[j]);
        if (si >= sj) lower.emplace_back(si, sj, p.Y(i, j) * s[i] * s[j]);
      }
    solve_->prior_lower.resize(solve_->size, solve_->size);
    solve_->prior_lower.setFromTriplets(lower.begin(), lower.end());
    solve_->prior_full.resize(solve_->size, solve_->size);
    solve_->prior_full.setFromTriplets(full.begin(), full.end());
  }
  SolveCache& c = *solve_;
  const VecX& s = c.scale;
  const int radars = info_.numRadars();
  // Largest normalised diagonal, for the ridge.
  double dmax = 0.0;
  for (int r = 0; r < radars; ++r) {
    const auto& row = info_.row(r);
    const auto it = std::lower_bound(row.cols.begin(), row.cols.end(), r);
    const bool has = it != row.cols.end() && *it == r;
    for (int k = 0; k < kBiasDim; ++k) {
      const int g = biasOffset(r) + k;
      if (c.slot[g] < 0) continue;
      const double d =
          has ? row.blocks[static_cast<std::size_t>(it - row.cols.begin())](k, k) : 0.0;
      dmax = std::max(dmax, d * s[g] * s[g] + c.prior_full.coeff(c.slot[g], c.slot[g]));
    }
  }
  if (!(dmax > 0.0)) return false;
  const double ridge = 1e-9 * dmax;
  const int n = info_.dim();
  VecX rhs(c.size);
  for (int i = 0; i < n; ++i)
    if (c.slot[i] >= 0) rhs[c.slot[i]] = s[i] * (info_.y()[i] + c.prior_y[i]);
  auto finish = [&](const VecX& x) {
    b = VecX::Zero(n);
    for (int i = 0; i < n; ++i)
      if (c.slot[i] >= 0) b[i] = s[i] * x[c.slot[i]];
    return b.allFinite();
  };
  VecX x;
  if (c.factorized && !c.refresh) {
    const bool converged = iterativeSolve(rhs, ridge, b_lin_, c, x);
    solve_counts_.iterations += c.iterations;
    if (converged) return finish(x);
  }
  // Factorise: the lower triangle (SimplicialLDLT reads only it), with every diagonal entry
  // present so that the pattern depends on the blocks only.
  const auto t_factor = std::chrono::steady_clock::now();
  c.triplets.clear();
  for (int i = 0; i < n; ++i)
    if (c.slot[i] >= 0) c.triplets.emplace_back(c.slot[i], c.slot[i], ridge);
  for (int k = 0; k < c.prior_lower.outerSize(); ++k)
    for (Eigen::SparseMatrix<double>::InnerIterator it(c.prior_lower, k); it; ++it)
      c.triplets.emplace_back(static_cast<int>(it.row()), static_cast<int>(it.col()), it.value());
  for (int ra = 0; ra < radars; ++ra) {
    const auto& row = info_.row(ra);
    for (std::size_t bi = 0; bi < row.cols.size() && row.cols[bi] <= ra; ++bi) {
      const int rb = row.cols[bi];
      const MatB& blk = row.blocks[bi];
      for (int i = 0; i < kBiasDim; ++i)
        for (int j = 0; j < kBiasDim; ++j) {
          const int gi = biasOffset(ra) + i, gj = biasOffset(rb) + j;
          if (gj > gi || c.slot[gi] < 0 || c.slot[gj] < 0) continue;
          c.triplets.emplace_back(c.slot[gi], c.slot[gj], blk(i, j) * s[gi] * s[gj]);
        }
    }
  }
  c.A.resize(c.size, c.size);
  c.A.setFromTriplets(c.triplets.begin(), c.triplets.end());
  if (c.analyzed_version != info_.patternVersion()) {
    c.ldlt.analyzePattern(c.A);
    c.analyzed_version = info_.patternVersion();
  }
  c.ldlt.factorize(c.A);
  ++solve_counts_.factorizations;
  solve_counts_.factorization_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_factor).count();
  c.factorized = c.ldlt.info() == Eigen::Success;
  c.refresh = false;
  if (!c.factorized) return false;
  return finish(c.ldlt.solve(rhs));
}

bool NetworkEstimator::iterativeSolve(const VecX& rhs, double ridge, const VecX& start,
                                      SolveCache& c, VecX& x) const {
  // Preconditioned conjugate gradients on the normalised system, preconditioned by the last
  // factorisation and started at the current linearisation point. Between solves the
  // information grows by about relinearize_growth, so the old factor is a close inverse and a
  // few iterations reach the direct solution; the product uses the blocks directly.
  const int n = info_.dim(), m = c.size;
  const VecX& s = c.scale;
  // The blocks' product over the components that are solved for: when every radar solves for
  // its first f components or none (the common case: f = 3, no gain or offset estimated, the
  // references none), f x f blocks of the radars that have them; otherwise the whole blocks.
  auto blockProduct = [&]<int F>() {
    for (int ra = 0; ra < info_.numRadars(); ++ra) {
      if (c.radar_free[ra] == 0) continue;
      const auto& row = info_.row(ra);
      Eigen::Matrix<double, F, 1> acc = Eigen::Matrix<double, F, 1>::Zero();
      for (std::size_t bi = 0; bi < row.cols.size(); ++bi) {
        const int rb = row.cols[bi];
        if (c.radar_free[rb] == 0) continue;
        acc += row.blocks[bi].template topLeftCorner<F, F>() *
               c.full_in.template segment<F>(biasOffset(rb));
      }
      c.full_out.template segment<F>(biasOffset(ra)) = acc;
    }
  };
  auto product = [&](const VecX& v, VecX& out) {  // out = A v, reduced coordinates
    c.full_in.setZero(n);
    for (int i = 0; i < n; ++i)
      if (c.slot[i] >= 0) c.full_in[i] = s[i] * v[c.slot[i]];
    c.full_out.setZero(n);
    switch (c.uniform_free) {
      case 1:
        blockProduct.template operator()<1>();
        break;
      case 2:
        blockProduct.template operator()<2>();
        break;
      case 3:
        blockProduct.template operator()<3>();
        break;
      case 4:
        blockProduct.template operator()<4>();
        break;
      default:
        blockProduct.template operator()<kBiasDim>();
        break;
    }
    out = c.prior_full * v + ridge * v;
    for (int i = 0; i < n; ++i)
      if (c.slot[i] >= 0) out[c.slot[i]] += s[i] * c.full_out[i];
  };
  x.resize(m);
  for (int i = 0; i < n; ++i)
    if (c.slot[i] >= 0) x[c.slot[i]] = start[i] / s[i];
  VecX r, Ap;
  product(x, Ap);
  r = rhs - Ap;
  // Converged when the error's energy norm (r' P r, P ~ A^-1) is 1e-10 of the solution's
  // (rhs' P rhs): that bounds the error along the weakest (gauge) directions as well.
  const double target = 1e-20 * rhs.dot(c.ldlt.solve(rhs));
  VecX z = c.ldlt.solve(r);
  double rz = r.dot(z);
  VecX p = z;
  constexpr int kMaxIterations = 20, kSlow = 8;
  int& it = c.iterations;
  it = 0;
  while (rz > target && it < kMaxIterations) {
    ++it;
    product(p, Ap);
    const double pAp = p.dot(Ap);
    if (!(pAp > 0.0)) return false;
    const double alpha = rz / pAp;
    x += alpha * p;
    r -= alpha * Ap;
    z = c.ldlt.solve(r);
    const double rz_new = r.dot(z);
    p = z + (rz_new / rz) * p;
    rz = rz_new;
  }
  if (!(rz <= target)) return false;
  c.refresh = it > kSlow;
  return true;
}

}  // namespace radreg
