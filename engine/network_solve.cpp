// The network estimator's linearisation solve: a sparse Cholesky over the radars' blocks, and
// conjugate gradients preconditioned by the last factorisation (docs/model.md, sec. 9).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>

#include "detail/network_solve.hpp"
#include "radreg/engine/prior.hpp"
#include "radreg/engine/solver.hpp"

namespace radreg {

namespace {

template <int F>
using Block = Eigen::Matrix<double, F, F>;
template <int F>
using BlockVec = Eigen::Matrix<double, F, 1>;

// The helpers take the estimator's (private) solve cache as `Cache`.
template <int F, class Cache>
Eigen::Map<const Block<F>> packedBlock(const Cache& c, int t) {
  return Eigen::Map<const Block<F>>(c.packed.data() + t * F * F);
}

// The information's blocks in noise units, packed into c.packed: the iterations and the
// factorisation read them many times over, and the stored blocks are kBiasDim wide and
// unscaled.
template <int F, class Cache>
void packInformation(Cache& c, const BlockInformation& info) {
  const int nb = static_cast<int>(c.radar.size());
  const VecX& s = c.scale;
  c.packed_start.assign(1, 0);
  c.packed_col.clear();
  c.packed.clear();
  for (int a = 0; a < nb; ++a) {
    const auto& row = info.row(c.radar[a]);
    const auto sa = s.template segment<F>(a * F).asDiagonal();
    for (std::size_t bi = 0; bi < row.cols.size(); ++bi) {
      const int bb = c.block[static_cast<std::size_t>(row.cols[bi])];
      if (bb < 0) continue;
      c.packed_col.push_back(bb);
      c.packed.resize(c.packed.size() + F * F);
      Eigen::Map<Block<F>>(c.packed.data() + c.packed.size() - F * F) =
          sa * row.blocks[bi].template topLeftCorner<F, F>() *
          s.template segment<F>(bb * F).asDiagonal();
    }
    c.packed_start.push_back(static_cast<int>(c.packed_col.size()));
  }
}

// The largest normalised diagonal of the packed system and the priors (for the ridge).
template <int F, class Cache>
double largestDiagonal(const Cache& c) {
  const int nb = static_cast<int>(c.radar.size());
  double dmax = 0.0;
  for (int a = 0; a < nb; ++a) {
    BlockVec<F> d = BlockVec<F>::Zero();
    for (int t = c.packed_start[a]; t < c.packed_start[a + 1]; ++t)
      if (c.packed_col[t] == a) d = packedBlock<F>(c, t).diagonal();
    for (int k = 0; k < F; ++k) {
      const int i = a * F + k;
      if (c.pad[i] == 0.0) dmax = std::max(dmax, d[k] + c.prior.coeff(i, i));
    }
  }
  return dmax;
}

// Preconditioned conjugate gradients on the normalised system (packed blocks, `diag` and the
// priors), preconditioned by the last factorisation and started at `x`. Between solves the
// information grows by about relinearize_growth, so the old factor is a close inverse and a
// few iterations reach the direct solution. Returns whether it converged; c.iterations is set.
template <int F, class Cache>
bool conjugateGradients(Cache& c, const detail::BlockCholesky<F>& factor, const VecX& diag,
                        const VecX& rhs, VecX& x) {
  const int nb = static_cast<int>(c.radar.size()), m = nb * F;
  auto product = [&](const VecX& v, VecX& out) {  // out = A v
    out.resize(m);
    for (int a = 0; a < nb; ++a) {
      BlockVec<F> acc = diag.template segment<F>(a * F).cwiseProduct(v.template segment<F>(a * F));
      for (int t = c.packed_start[a]; t < c.packed_start[a + 1]; ++t)
        acc.noalias() += packedBlock<F>(c, t) * v.template segment<F>(c.packed_col[t] * F);
      out.template segment<F>(a * F) = acc;
    }
    out.noalias() += c.prior * v;
  };
  product(x, c.Ap);
  c.r = rhs - c.Ap;
  // Converged when the error's energy norm (r' P r, P ~ A^-1) is 1e-10 of the solution's,
  // taken as the iterate's (x' A x = x' (rhs - r), which tends to it): that bounds the error
  // along the weakest (gauge) directions as well.
  const double kTolerance = 1e-20;
  factor.solve(c.r, c.z);
  double rz = c.r.dot(c.z);
  c.p = c.z;
  constexpr int kMaxIterations = 20;
  int& it = c.iterations;
  it = 0;
  auto converged = [&] { return rz <= kTolerance * x.dot(rhs - c.r); };
  while (!converged() && it < kMaxIterations) {
    ++it;
    product(c.p, c.Ap);
    const double pAp = c.p.dot(c.Ap);
    if (!(pAp > 0.0)) return false;
    const double alpha = rz / pAp;
    x += alpha * c.p;
    c.r -= alpha * c.Ap;
    factor.solve(c.r, c.z);
    const double rz_new = c.r.dot(c.z);
    c.p = c.z + (rz_new / rz) * c.p;
    rz = rz_new;
  }
  return converged();
}

}  // namespace

template <int F>
bool NetworkEstimator::blockSolve(VecX& b) {
  using Factor = detail::BlockCholesky<F>;
  SolveCache& c = *solve_;
  if (!std::holds_alternative<Factor>(c.factor)) c.factor.template emplace<Factor>();
  Factor& factor = std::get<Factor>(c.factor);
  const int nb = static_cast<int>(c.radar.size()), m = nb * F, n = info_.dim();
  const VecX& s = c.scale;
  packInformation<F>(c, info_);
  const double dmax = largestDiagonal<F>(c);
  if (!(dmax > 0.0)) return false;
  const double ridge = 1e-9 * dmax;
  const VecX diag = ridge * (VecX::Ones(m) - c.pad) + c.pad;  // ridge; 1 where padded
  auto full = [&](int i) { return biasOffset(c.radar[i / F]) + i % F; };
  VecX rhs(m);
  for (int i = 0; i < m; ++i)
    rhs[i] = c.pad[i] != 0.0 ? 0.0 : s[i] * (info_.y()[full(i)] + c.prior_y[full(i)]);
  auto finish = [&](const VecX& x) {
    b = VecX::Zero(n);
    for (int i = 0; i < m; ++i)
      if (c.pad[i] == 0.0) b[full(i)] = s[i] * x[i];
    return b.allFinite();
  };
  if (c.factorized && !c.refresh) {
    VecX x(m);
    for (int i = 0; i < m; ++i) x[i] = c.pad[i] != 0.0 ? 0.0 : b_lin_[full(i)] / s[i];
    const bool converged = conjugateGradients<F>(c, factor, diag, rhs, x);
    solve_counts_.iterations += c.iterations;
    constexpr int kSlow = 8;
    if (converged) {
      c.refresh = c.iterations > kSlow;
      return finish(x);
    }
  }
  // Factorise. Block row a of the normalised system: the information's blocks scaled to noise
  // units, the priors', and the ridge (the identity where padded) on the diagonal, which is
  // always present so that the pattern depends on the information's blocks only.
  const auto t_factor = std::chrono::steady_clock::now();
  auto rowBlocks = [&](int a, auto&& add) {
    for (int t = c.packed_start[a]; t < c.packed_start[a + 1]; ++t)
      add(c.packed_col[t], Block<F>(packedBlock<F>(c, t)));
    for (const auto& [bb, pblk] : c.prior_rows[static_cast<std::size_t>(a)])
      add(bb, Block<F>(pblk.template topLeftCorner<F, F>()));
    add(a, Block<F>(diag.template segment<F>(a * F).asDiagonal()));
  };
  if (c.analyzed_version != info_.patternVersion()) {
    factor.analyze(nb, rowBlocks);
    c.analyzed_version = info_.patternVersion();
  }
  c.factorized = factor.factorize(rowBlocks);
  ++solve_counts_.factorizations;
  solve_counts_.factorization_seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_factor).count();
  c.refresh = false;
  if (!c.factorized) return false;
  VecX x;
  factor.solve(rhs, x);
  return finish(x);
}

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
    auto c = std::make_unique<SolveCache>();
    const int n = info_.dim(), radars = info_.numRadars();
    // Per radar, its solved components if they are its first f (else kBiasDim: all its
    // block); the width is the f all radars with any share, if they do (kBiasDim otherwise).
    std::vector<int> solved(static_cast<std::size_t>(radars), 0);
    int uniform = 0;
    for (int r = 0; r < radars; ++r) {
      int f = 0;
      while (f < kBiasDim && !fixed_[biasOffset(r) + f]) ++f;
      for (int k = f; k < kBiasDim; ++k)
        if (!fixed_[biasOffset(r) + k]) f = kBiasDim;  // not a prefix: the whole block
      solved[static_cast<std::size_t>(r)] = f;
      if (f > 0) uniform = uniform == 0 || uniform == f ? f : kBiasDim;
    }
    const int F = uniform == 0 ? kBiasDim : uniform;
    c->width = F;
    c->block.assign(static_cast<std::size_t>(radars), -1);
    for (int r = 0; r < radars; ++r)
      if (solved[static_cast<std::size_t>(r)] > 0) {
        c->block[static_cast<std::size_t>(r)] = static_cast<int>(c->radar.size());
        c->radar.push_back(r);
      }
    const int m = static_cast<int>(c->radar.size()) * F;
    const VecX s_full = noiseScale(sites_);
    std::vector<int> index(static_cast<std::size_t>(n), -1);  // component -> block component
    c->scale.resize(m);
    c->pad.resize(m);
    for (int a = 0; a * F < m; ++a)
      for (int k = 0; k < F; ++k) {
        const int g = biasOffset(c->radar[static_cast<std::size_t>(a)]) + k;
        const bool padded = fixed_[g];
        c->scale[a * F + k] = padded ? 0.0 : s_full[g];
        c->pad[a * F + k] = padded ? 1.0 : 0.0;
        if (!padded) index[static_cast<std::size_t>(g)] = a * F + k;
      }
    const SparsePriorTerm p = sparsePriorTerm(options_.priors, options_.prior, n);
    c->prior_y = p.y;
    std::vector<Eigen::Triplet<double>> entries;
    std::vector<std::map<int, MatB>> rows(c->radar.size());
    for (const auto& t : p.Y) {
      const int bi = index[static_cast<std::size_t>(t.row())],
                bj = index[static_cast<std::size_t>(t.col())];
      if (bi < 0 || bj < 0) continue;
      const double v = t.value() * s_full[t.row()] * s_full[t.col()];
      entries.emplace_back(bi, bj, v);
      auto [pos, fresh] = rows[static_cast<std::size_t>(bi / F)].try_emplace(bj / F, MatB::Zero());
      pos->second(bi % F, bj % F) += v;
    }
    c->prior.resize(m, m);
    c->prior.setFromTriplets(entries.begin(), entries.end());
    c->prior_rows.resize(rows.size());
    for (std::size_t a = 0; a < rows.size(); ++a)
      c->prior_rows[a].assign(rows[a].begin(), rows[a].end());
    solve_ = std::move(c);
  }
  switch (solve_->width) {
    case 1:
      return blockSolve<1>(b);
    case 2:
      return blockSolve<2>(b);
    case 3:
      return blockSolve<3>(b);
    case 4:
      return blockSolve<4>(b);
    default:
      return blockSolve<kBiasDim>(b);
  }
}

}  // namespace radreg
