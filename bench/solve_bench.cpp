// The network estimator's linearisation system at 256 radars x 500 targets (network_bench's
// largest sparse row), factorised and solved by Eigen's scalar SimplicialLDLT with AMD (the
// previous solver) and by the block Cholesky the estimator uses: the same matrix, the same
// fill-reducing idea, ordered over scalars or over blocks. Run with
// --benchmark_repetitions=5 --benchmark_report_aggregates_only=true for medians.
#include <benchmark/benchmark.h>

#include <Eigen/SparseCholesky>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <utility>
#include <vector>

#include "engine/detail/block_cholesky.hpp"
#include "radreg/engine/network_estimator.hpp"
#include "radreg/engine/solver.hpp"
#include "radreg/graph/graph_fusion.hpp"
#include "radreg/sim/generator.hpp"
#include "radreg/sim/simulator.hpp"

namespace {

using namespace radreg;
constexpr int F = 3;  // range, azimuth, elevation: what the grid's radars estimate
using Block = detail::BlockCholesky<F>::Block;

// The normalised system a linearisation solve factorises: the information of a whole run with
// the priors, over the estimated components, in noise units, with the 1e-9 ridge.
struct System {
  Eigen::SparseMatrix<double> lower;                       // scalar, lower triangle
  std::vector<std::vector<std::pair<int, Block>>> blocks;  // block rows, both triangles
  Eigen::VectorXd rhs;
};

const System& linearSystem() {
  static const System sys = [] {
    sim::GridOptions g;
    g.radars = 256;
    g.targets = 500;
    g.duration_s = 60 * g.period_s;
    g.seed = 17;
    const sim::Scenario sc = sim::gridScenario(g);
    std::mt19937_64 rng(sim::runSeed(g.seed, 0));
    const sim::SimulatedRun run = sim::simulateRun(sc, AdditivePolarBias{}, rng);
    NetworkEstimator est(sc.sites(), std::make_shared<const AdditivePolarBias>(),
                         std::make_shared<const graph::GraphFusion>(1));
    for (const Scan& s : run.scans) est.addScan(s);
    const BiasInformation info = est.withPriors(est.information());
    const VecX s = noiseScale(sc.sites());
    // Blocks: the radars with all of their first F components estimated and none other.
    std::vector<int> block(sc.sites().size(), -1);
    std::vector<int> radar;
    for (std::size_t r = 0; r < sc.sites().size(); ++r) {
      const int o = biasOffset(static_cast<RadarIndex>(r));
      int estimated = 0;
      for (int k = 0; k < kBiasDim; ++k) {
        if (!est.fixed()[o + k]) ++estimated;
        if (!est.fixed()[o + k] && k >= F) std::abort();  // the grid estimates polar biases only
      }
      if (estimated == 0) continue;  // a reference
      if (estimated != F) std::abort();
      block[r] = static_cast<int>(radar.size());
      radar.push_back(static_cast<int>(r));
    }
    const int nb = static_cast<int>(radar.size());
    double dmax = 0.0;
    for (int a = 0; a < nb; ++a)
      for (int k = 0; k < F; ++k) {
        const int i = biasOffset(radar[a]) + k;
        dmax = std::max(dmax, info.Y(i, i) * s[i] * s[i]);
      }
    System out;
    out.blocks.resize(static_cast<std::size_t>(nb));
    std::vector<Eigen::Triplet<double>> entries;
    for (int a = 0; a < nb; ++a)
      for (int b = 0; b < nb; ++b) {
        const int ia = biasOffset(radar[a]), ib = biasOffset(radar[b]);
        Block blk = s.segment<F>(ia).asDiagonal() * info.Y.block<F, F>(ia, ib) *
                    s.segment<F>(ib).asDiagonal();
        if (a == b) blk.diagonal().array() += 1e-9 * dmax;
        if (blk.isZero(0.0)) continue;
        out.blocks[a].emplace_back(b, blk);
        for (int i = 0; i < F; ++i)
          for (int j = 0; j < F; ++j)
            if (a * F + i >= b * F + j && blk(i, j) != 0.0)
              entries.emplace_back(a * F + i, b * F + j, blk(i, j));
      }
    out.lower.resize(nb * F, nb * F);
    out.lower.setFromTriplets(entries.begin(), entries.end());
    out.rhs = Eigen::VectorXd::Ones(nb * F);
    return out;
  }();
  return sys;
}

auto rowBlocks() {
  return [](int a, auto&& add) {
    for (const auto& [b, blk] : linearSystem().blocks[static_cast<std::size_t>(a)]) add(b, blk);
  };
}

using Scalar = Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>>;

void BM_ScalarFactorize(benchmark::State& state) {
  Scalar ldlt;
  ldlt.analyzePattern(linearSystem().lower);
  for (auto _ : state) {
    ldlt.factorize(linearSystem().lower);
    benchmark::DoNotOptimize(ldlt.info());
  }
  state.counters["L entries"] = static_cast<double>(ldlt.matrixL().nestedExpression().nonZeros());
}

void BM_BlockFactorize(benchmark::State& state) {
  detail::BlockCholesky<F> factor;
  factor.analyze(static_cast<int>(linearSystem().blocks.size()), rowBlocks());
  for (auto _ : state) benchmark::DoNotOptimize(factor.factorize(rowBlocks()));
  // Scalar entries of L: the blocks below the diagonal and the diagonal blocks' lower halves.
  state.counters["L entries"] = static_cast<double>(factor.offDiagonalBlocks() * F * F +
                                                    linearSystem().blocks.size() * F * (F + 1) / 2);
}

void BM_ScalarSolve(benchmark::State& state) {
  Scalar ldlt(linearSystem().lower);
  Eigen::VectorXd x;
  for (auto _ : state) {
    x = ldlt.solve(linearSystem().rhs);
    benchmark::DoNotOptimize(x.data());
  }
}

void BM_BlockSolve(benchmark::State& state) {
  detail::BlockCholesky<F> factor;
  factor.analyze(static_cast<int>(linearSystem().blocks.size()), rowBlocks());
  if (!factor.factorize(rowBlocks())) std::abort();
  Eigen::VectorXd x;
  // The two factorisations solve the same system.
  const Eigen::VectorXd expected = Scalar(linearSystem().lower).solve(linearSystem().rhs);
  factor.solve(linearSystem().rhs, x);
  if (!((x - expected).norm() <= 1e-8 * expected.norm())) {
    std::fprintf(stderr, "solve_bench: the block and scalar solutions differ\n");
    std::abort();
  }
  for (auto _ : state) {
    factor.solve(linearSystem().rhs, x);
    benchmark::DoNotOptimize(x.data());
  }
}

BENCHMARK(BM_ScalarFactorize)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BlockFactorize)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ScalarSolve)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BlockSolve)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
