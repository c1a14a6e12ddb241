#include "radreg/graph/consistency.hpp"

#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/filtered_graph.hpp>
#include <boost/property_map/property_map.hpp>

#include <boost/math/distributions/chi_squared.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "radreg/engine/error.hpp"
#include "radreg/engine/information.hpp"
#include "radreg/engine/prior.hpp"
#include "radreg/engine/solver.hpp"
#include "radreg/graph/radar_graph.hpp"

namespace radreg::graph {
namespace {

// Relative bias b_a - b_b and its covariance from a pair's information.
struct Relative {
  BiasVec d = BiasVec::Zero();
  MatB P = MatB::Zero();
  bool ok = false;
  std::int64_t n = 0;  // the pseudo-measurements behind it
};

// `fixed`: the pair's components that are not estimated (2 kBiasDim flags).
Relative relativeOf(const PairMat& Y, const PairVec& y, const RadarSite& a, const RadarSite& b,
                    const std::vector<bool>& fixed) {
  BiasInformation info(2);
  info.Y = Y;
  info.y = y;
  const BiasEstimate e = solveBias(info, {a, b}, fixed);
  Relative r;
  // Only a pair that sees both radars' biases fully gives a testable relative bias: with a
  // rank-deficient information b_a - b_b is in general not estimable.
  if (e.status != SolveStatus::kObservable) return r;
  MatBP D;
  D << MatB::Identity(), -MatB::Identity();
  r.d = D * e.mean;
  r.P = D * e.covariance * D.transpose();
  r.ok = true;
  return r;
}

// Chi-square of `delta` with covariance `C` on the directions where C is clearly positive.
// `v`: the factor the data's covariances are understated by (ConsistencyOptions::variance_factor).
std::pair<double, int> chi2Of(const BiasVec& delta, const MatB& C, const BiasVec& scale, double v) {
  const MatB Cn = scale.cwiseInverse().asDiagonal() * C * scale.cwiseInverse().asDiagonal();
  const BiasVec dn = delta.cwiseQuotient(scale);
  Eigen::SelfAdjointEigenSolver<MatB> eig(Cn);
  const double lmax = eig.eigenvalues().maxCoeff();
  double chi2 = 0.0;
  int dof = 0;
  for (int i = 0; i < kBiasDim; ++i) {
    const double l = eig.eigenvalues()[i];
    if (!(l > 1e-9 * lmax)) continue;
    const double p = eig.eigenvectors().col(i).dot(dn);
    chi2 += p * p / l;
    ++dof;
  }
  return {v == 1.0 ? chi2 : chi2 / v, dof};
}

// The components of the pair (a, b) that are not estimated (2 kBiasDim flags).
std::vector<bool> fixedMask(const std::vector<bool>& unestimated, RadarIndex a, RadarIndex b) {
  std::vector<bool> f(2 * kBiasDim);
  for (int k = 0; k < kBiasDim; ++k) {
    f[static_cast<std::size_t>(k)] = unestimated[static_cast<std::size_t>(biasOffset(a) + k)];
    f[static_cast<std::size_t>(kBiasDim + k)] =
        unestimated[static_cast<std::size_t>(biasOffset(b) + k)];
  }
  return f;
}

double chi2Quantile(double dof, double alpha) {
  return boost::math::quantile(boost::math::complement(boost::math::chi_squared(dof), alpha));
}

}  // namespace

void ConsistencyOptions::validate() const {
  if (!(alpha > 0.0 && alpha < 1.0))
    throw InputError("consistency.alpha", "must be in (0, 1), got " + std::to_string(alpha));
  if (!(block_s >= 0.0 && block_s < 1e9))
    throw InputError("consistency.block_s",
                     "must be in [0, 1e9) s, got " + std::to_string(block_s));
  if (max_blocks < 2 || max_blocks > 4096)
    throw InputError("consistency.max_blocks",
                     "must be in [2, 4096], got " + std::to_string(max_blocks));
  fit.validate();
  if (!(fit_window_s >= 0.0 && fit_window_s < 1e9))
    throw InputError("consistency.fit_window_s",
                     "must be in [0, 1e9) s, got " + std::to_string(fit_window_s));
  if (!(variance_factor >= 1.0 && variance_factor < 1e6))
    throw InputError("consistency.variance_factor",
                     "must be in [1, 1e6), got " + std::to_string(variance_factor));
}

const char* toString(EdgeTest::Kind k) {
  switch (k) {
    case EdgeTest::Kind::kNetwork:
      return "network";
    case EdgeTest::Kind::kStationarity:
      return "stationarity";
    case EdgeTest::Kind::kCycle:
      return "cycle";
    case EdgeTest::Kind::kChange:
      return "change";
    case EdgeTest::Kind::kFit:
      return "fit";
  }
  return "unknown";
}

std::string ConsistencyReport::briefReport(const std::vector<RadarSite>& sites) const {
  int alarms = 0;
  for (const EdgeTest& t : tests) alarms += t.alarm ? 1 : 0;
  std::ostringstream os;
  os << tests.size() << " edge tests, " << alarms << " alarms";
  if (!suspects.empty()) {
    os << ", suspect";
    for (RadarIndex r : suspects) os << " " << sites[r].id;
  }
  return os.str();
}

std::vector<std::string> ConsistencyReport::alarmLines(const std::vector<RadarSite>& sites) const {
  std::vector<std::string> out;
  auto name = [&](RadarIndex r) {
    return r >= 0 && static_cast<std::size_t>(r) < sites.size() ? sites[r].id
                                                                : "radar " + std::to_string(r);
  };
  for (const EdgeTest& t : tests) {
    if (!t.alarm) continue;
    std::ostringstream os;
    os << toString(t.kind) << " test of " << name(t.a) << "-" << name(t.b);
    if (t.kind == EdgeTest::Kind::kChange) os << ": a change at " << t.time_s << " s";
    if (t.kind == EdgeTest::Kind::kFit) os << ": the pairs do not fit since " << t.time_s << " s";
    os << " (chi2 " << t.chi2 << " for " << t.dof << " dof, threshold " << t.threshold << ")";
    out.push_back(os.str());
  }
  for (RadarIndex r : suspects) out.push_back("suspect radar " + name(r));
  return out;
}

namespace {

PairMat pairBlock(const MatX& P, RadarIndex a, RadarIndex b) {
  constexpr int d = kBiasDim;
  PairMat out;
  out << P.block<d, d>(biasOffset(a), biasOffset(a)), P.block<d, d>(biasOffset(a), biasOffset(b)),
      P.block<d, d>(biasOffset(b), biasOffset(a)), P.block<d, d>(biasOffset(b), biasOffset(b));
  return out;
}

}  // namespace

ConsistencyReport EdgeMonitor::check(const NetworkEstimator& net) const {
  // What a pair's own solution leaves out: the components that are not estimated.
  return check(net.estimate(),
               unestimatedMask(net.options().priors, kBiasDim * static_cast<int>(sites_.size())),
               &net);
}

namespace {

using EdgeKey = std::pair<RadarIndex, RadarIndex>;
using RelativeMap = std::map<EdgeKey, Relative>;

// The fundamental cycles of the edges of `rel`, a subgraph of `g`: a spanning forest by
// breadth-first search (Boost.Graph, over `g` filtered to those edges; neighbours in radar order,
// so the forest depends on the radars only), every other edge closing one cycle
// a -> ... -> lca -> ... -> b, closed by b -> a.
std::vector<std::vector<RadarIndex>> cycleBasis(const RadarPairAdjacency& g,
                                                const RelativeMap& rel) {
  struct InRel {
    const RadarPairAdjacency* g = nullptr;
    const RelativeMap* rel = nullptr;
    bool operator()(RadarPairAdjacency::edge_descriptor e) const {
      return rel->count({(*g)[e].a, (*g)[e].b}) > 0;
    }
  };
  const boost::filtered_graph<RadarPairAdjacency, InRel> sub(g, InRel{&g, &rel});
  using Sub = decltype(sub);
  const std::size_t m = boost::num_vertices(g);
  std::vector<RadarIndex> parent(m, -1), depth(m, -1);
  std::set<EdgeKey> tree;
  struct Forest : boost::default_bfs_visitor {
    std::vector<RadarIndex>* parent;
    std::vector<RadarIndex>* depth;
    std::set<EdgeKey>* tree;
    void tree_edge(Sub::edge_descriptor e, const Sub& gr) const {
      const auto u = static_cast<RadarIndex>(boost::source(e, gr));
      const auto v = static_cast<RadarIndex>(boost::target(e, gr));
      (*depth)[v] = (*depth)[u] + 1;
      (*parent)[v] = u;
      tree->insert({std::min(u, v), std::max(u, v)});
    }
  };
  Forest visitor;
  visitor.parent = &parent;
  visitor.depth = &depth;
  visitor.tree = &tree;
  std::vector<boost::default_color_type> color(m, boost::white_color);
  const auto color_map =
      boost::make_iterator_property_map(color.begin(), boost::get(boost::vertex_index, g));
  for (std::size_t root = 0; root < m; ++root) {
    if (color[root] != boost::white_color) continue;
    depth[root] = 0;
    boost::breadth_first_visit(sub, root, boost::visitor(visitor).color_map(color_map));
  }
  std::vector<std::vector<RadarIndex>> cycles;
  for (const auto& [ab, r] : rel) {
    if (tree.count(ab)) continue;
    // Walk both ends up to their lowest common ancestor.
    std::vector<RadarIndex> up_a = {ab.first}, up_b = {ab.second};
    RadarIndex x = ab.first, y = ab.second;
    while (x != y) {
      if (depth[x] >= depth[y]) {
        x = parent[x];
        up_a.push_back(x);
      } else {
        y = parent[y];
        up_b.push_back(y);
      }
    }
    up_b.pop_back();  // the common ancestor is already the last of up_a
    std::vector<RadarIndex> cyc = up_a;
    cyc.insert(cyc.end(), up_b.rbegin(), up_b.rend());
    cycles.push_back(cyc);
  }
  return cycles;
}

// The closure of the relative biases around `cyc` (b_u - b_w summed over its edges), with its
// covariance (the pair-only edges' data are disjoint: independent) and pseudo-measurements.
struct Closure {
  BiasVec sum = BiasVec::Zero();
  MatB cov = MatB::Zero();
  std::int64_t pairs = 0;
};
Closure closureOf(const std::vector<RadarIndex>& cyc, const RelativeMap& rel) {
  Closure c;
  for (std::size_t i = 0; i < cyc.size(); ++i) {
    const RadarIndex u = cyc[i], w = cyc[(i + 1) % cyc.size()];
    const Relative& r = rel.at({std::min(u, w), std::max(u, w)});
    c.sum += u < w ? r.d : BiasVec(-r.d);
    c.cov += r.P;
    c.pairs += r.n;
  }
  return c;
}

// Rule (1) of EdgeMonitor::check: the radar on two or more failing stationarity, change or fit
// tests, more than any other; -1 when there is none.
RadarIndex radarOfFailingEdges(const ConsistencyReport& rep, std::size_t m) {
  std::vector<std::set<RadarIndex>> partners(m);
  for (const EdgeTest& t : rep.tests) {
    if (!t.alarm || t.kind == EdgeTest::Kind::kNetwork || t.kind == EdgeTest::Kind::kCycle)
      continue;
    partners[t.a].insert(t.b);
    partners[t.b].insert(t.a);
  }
  std::size_t most = 0, at_most = 0;
  RadarIndex best = -1;
  for (std::size_t r = 0; r < m; ++r) {
    if (partners[r].size() > most) {
      most = partners[r].size();
      best = static_cast<RadarIndex>(r);
      at_most = 1;
    } else if (partners[r].size() == most) {
      ++at_most;
    }
  }
  return most >= 2 && at_most == 1 ? best : -1;
}

// Rule (2): the radars whose removal (the network solved without every unit that holds them)
// leaves every other edge of `whole` consistent. The edge estimates then hold data the reduced
// solution lacks, so the difference is tested with the sum of both covariances (conservative).
std::vector<RadarIndex> radarsLeftOutCleanly(const NetworkEstimator& net,
                                             const std::vector<RadarSite>& sites,
                                             const RelativeMap& whole, double alpha_test,
                                             double variance_factor) {
  const std::size_t m = sites.size();
  MatBP D;
  D << MatB::Identity(), -MatB::Identity();
  std::vector<RadarIndex> clean;
  for (std::size_t r = 0; r < m; ++r) {
    const auto out = static_cast<RadarIndex>(r);
    BiasInformation reduced(static_cast<int>(m));
    for (const LocalInformation* li : net.graph().ordered())
      if (std::ranges::find(li->radars, out) == li->radars.end()) mergeLocal(*li, reduced);
    const BiasEstimate e = solveBias(net.withPriors(reduced), sites, net.fixed());
    if (e.status == SolveStatus::kNoData) continue;
    bool consistent = true;
    for (const auto& [ab, edge] : whole) {
      if (ab.first == out || ab.second == out || !edge.ok) continue;
      bool seen = true;
      for (int k = 0; k < kBiasDim; ++k)
        seen = seen && e.observable[biasOffset(ab.first) + k] &&
               e.observable[biasOffset(ab.second) + k];
      if (!seen) continue;
      const BiasVec delta = edge.d - D * pairBiases(e.mean, ab.first, ab.second);
      const MatB C = edge.P + D * pairBlock(e.covariance, ab.first, ab.second) * D.transpose();
      const auto [chi2, dof] = chi2Of(delta, C, biasScale(sites[ab.first]), variance_factor);
      if (dof > 0 && chi2 > chi2Quantile(dof, alpha_test)) consistent = false;
    }
    if (consistent) clean.push_back(out);
  }
  return clean;
}

}  // namespace

ConsistencyReport EdgeMonitor::check(const BiasEstimate& network,
                                     const std::vector<bool>& unestimated,
                                     const NetworkEstimator* net) const {
  ConsistencyReport rep;
  const double v = options_.variance_factor;
  auto fixedOf = [&](RadarIndex a, RadarIndex b) { return fixedMask(unestimated, a, b); };
  std::map<EdgeKey, std::pair<Acc, Acc>> edges;  // the halves of each edge's data
  for (const auto& [key, acc] : acc_) {
    auto& e = edges[{std::get<0>(key), std::get<1>(key)}];
    (std::get<2>(key) == 0 ? e.first : e.second) = acc;
  }
  // The cycle basis of the pair-only edges that give a testable relative bias.
  RelativeMap pair_rel;
  for (const auto& [ab, acc] : pair_only_) {
    Relative r =
        relativeOf(acc.Y, acc.y, sites_[ab.first], sites_[ab.second], fixedOf(ab.first, ab.second));
    r.n = acc.n;
    if (r.ok) pair_rel[ab] = r;
  }
  const std::vector<std::vector<RadarIndex>> cycles = cycleBasis(graph_, pair_rel);
  // Bonferroni: the number of tests is known before any is run.
  const bool halves = options_.split_time_s > 0.0;
  std::size_t n_tests = cycles.size() + changeTestCount();
  for (const auto& [ab, h] : edges) n_tests += 1 + (halves && h.first.n > 0 && h.second.n > 0);
  const double alpha_test = options_.alpha / static_cast<double>(std::max<std::size_t>(1, n_tests));
  auto test = [&](EdgeTest::Kind kind, RadarIndex a, RadarIndex b, std::int64_t pairs,
                  std::pair<double, int> chi2_dof, std::vector<RadarIndex> cycle = {}) {
    const auto [chi2, dof] = chi2_dof;
    if (dof == 0) return;
    EdgeTest t{
        kind, a, b, pairs, chi2, dof, chi2Quantile(dof, alpha_test), false, std::move(cycle)};
    t.alarm = chi2 > t.threshold;
    rep.tests.push_back(t);
  };
  MatBP D;
  D << MatB::Identity(), -MatB::Identity();
  RelativeMap whole;
  for (const auto& [ab, h] : edges) {
    const auto [a, b] = ab;
    const RadarSite& sa = sites_[a];
    const RadarSite& sb = sites_[b];
    const Relative edge =
        relativeOf(h.first.Y + h.second.Y, h.first.y + h.second.y, sa, sb, fixedOf(a, b));
    whole[ab] = edge;
    if (edge.ok) {
      // Hausman: for an efficient network estimate cov(edge - network) = cov(edge) - cov(network).
      const BiasVec delta = edge.d - D * pairBiases(network.mean, a, b);
      const MatB C = edge.P - D * pairBlock(network.covariance, a, b) * D.transpose();
      test(EdgeTest::Kind::kNetwork, a, b, h.first.n + h.second.n,
           chi2Of(delta, C, biasScale(sa), v));
    }
    if (halves && h.first.n > 0 && h.second.n > 0) {
      const Relative r0 = relativeOf(h.first.Y, h.first.y, sa, sb, fixedOf(a, b));
      const Relative r1 = relativeOf(h.second.Y, h.second.y, sa, sb, fixedOf(a, b));
      if (r0.ok && r1.ok)  // the halves are independent
        test(EdgeTest::Kind::kStationarity, a, b, h.first.n + h.second.n,
             chi2Of(r1.d - r0.d, r0.P + r1.P, biasScale(sa), v));
    }
  }
  for (const std::vector<RadarIndex>& cyc : cycles) {
    const Closure c = closureOf(cyc, pair_rel);
    test(EdgeTest::Kind::kCycle, cyc.front(), cyc.back(), c.pairs,
         chi2Of(c.sum, c.cov, biasScale(sites_[cyc[0]]), v), cyc);
  }
  changeTests(unestimated, alpha_test, rep);
  fitTests(network,
           options_.fit.alpha / static_cast<double>(std::max<std::size_t>(1, edges.size())), rep);
  for (const EdgeTest& t : rep.tests) rep.alarm = rep.alarm || t.alarm;
  if (!rep.alarm) return rep;
  if (const RadarIndex r = radarOfFailingEdges(rep, sites_.size()); r >= 0) {
    rep.suspects.push_back(r);
  } else if (net) {
    const std::vector<RadarIndex> clean = radarsLeftOutCleanly(*net, sites_, whole, alpha_test, v);
    if (clean.size() == 1) rep.suspects = clean;
  }
  return rep;
}

// Eq. 34 (docs/model.md sec. 10a): per edge, the relative bias from the blocks before each boundary
// against the one from the blocks after it (independent data). The boundary of the largest
// chi-square in p-value is reported; its threshold is at alpha_test over the boundaries tried
// (Bonferroni within the edge), so the edge's test keeps its false-alarm probability alpha_test.
std::size_t EdgeMonitor::changeTestCount() const {
  if (options_.split_time_s > 0.0 || block_s_ <= 0.0) return 0;
  std::size_t n = 0;
  for (const auto& [ab, blocks] : blocks_) {
    int filled = 0;
    for (const Acc& b : blocks) filled += b.n > 0 ? 1 : 0;
    n += filled >= 2 ? 1 : 0;
  }
  return n;
}

void EdgeMonitor::changeTests(const std::vector<bool>& unestimated, double alpha_test,
                              ConsistencyReport& rep) const {
  if (options_.split_time_s > 0.0 || block_s_ <= 0.0) return;
  for (const auto& [ab, blocks] : blocks_) {
    const std::size_t nb = blocks.size();
    std::vector<Acc> after(nb + 1);  // after[k]: blocks k .. nb - 1
    for (std::size_t k = nb; k-- > 0;) after[k] = after[k + 1], after[k] += blocks[k];
    std::vector<std::size_t> bounds;  // boundaries with data on both sides
    std::int64_t seen = 0;
    for (std::size_t k = 1; k < nb; ++k) {
      seen += blocks[k - 1].n;
      if (seen > 0 && after[k].n > 0 && blocks[k - 1].n + blocks[k].n > 0) bounds.push_back(k);
    }
    if (bounds.empty()) continue;
    const RadarSite& sa = sites_[ab.first];
    const RadarSite& sb = sites_[ab.second];
    const std::vector<bool> fixed = fixedMask(unestimated, ab.first, ab.second);
    const double alpha_k = alpha_test / static_cast<double>(bounds.size());
    EdgeTest best{EdgeTest::Kind::kChange, ab.first, ab.second, after[0].n, 0.0, 0, 0.0, false, {}};
    double best_p = 2.0;
    Acc before;
    std::size_t next = 0;
    for (std::size_t k = 1; k < nb && next < bounds.size(); ++k) {
      before += blocks[k - 1];
      if (bounds[next] != k) continue;
      ++next;
      const Relative r0 = relativeOf(before.Y, before.y, sa, sb, fixed);
      const Relative r1 = relativeOf(after[k].Y, after[k].y, sa, sb, fixed);
      if (!r0.ok || !r1.ok) continue;
      const auto [chi2, dof] =
          chi2Of(r1.d - r0.d, r0.P + r1.P, biasScale(sa), options_.variance_factor);
      if (dof == 0) continue;
      const double p =
          boost::math::cdf(boost::math::complement(boost::math::chi_squared(dof), chi2));
      if (p < best_p) {
        best_p = p;
        best.chi2 = chi2;
        best.dof = dof;
        best.threshold = chi2Quantile(dof, alpha_k);
        best.time_s = first_s_ + static_cast<double>(k) * block_s_;
      }
    }
    if (best.dof == 0) continue;
    best.alarm = best.chi2 > best.threshold;
    rep.tests.push_back(best);
  }
}

// Eq. 35 (sec. 10b): the residual chi-square of each edge's pseudo-measurements of the last
// fit_window_s at the estimate, cost - 2 b'y + b'Y b, against chi-square(3 n) at alpha_test
// and against the variance-factor bound.
void EdgeMonitor::fitTests(const BiasEstimate& est, double alpha_test,
                           ConsistencyReport& rep) const {
  const ResidualTestOptions& f = options_.fit;
  if (block_s_ <= 0.0 || (f.alpha <= 0.0 && std::isinf(f.max_variance_factor))) return;
  if (est.mean.size() != kBiasDim * static_cast<int>(sites_.size())) return;
  const VecX b = est.mean.unaryExpr([](double x) { return std::isfinite(x) ? x : 0.0; });
  const double from_s = options_.fit_window_s > 0.0 ? last_s_ - options_.fit_window_s
                                                    : -std::numeric_limits<double>::infinity();
  for (const auto& [ab, blocks] : blocks_) {
    Acc sum;
    std::size_t first = blocks.size();
    for (std::size_t k = 0; k < blocks.size(); ++k) {
      if (first_s_ + static_cast<double>(k + 1) * block_s_ <= from_s || blocks[k].n == 0) continue;
      sum += blocks[k];
      first = std::min(first, k);
    }
    if (sum.n == 0) continue;
    const PairVec bp = pairBiases(b, ab.first, ab.second);
    const double chi2 = std::max(0.0, sum.cost - 2.0 * bp.dot(sum.y) + bp.dot(sum.Y * bp));
    const auto dof = static_cast<int>(std::min<std::int64_t>(3 * sum.n, 1 << 30));
    double threshold = f.max_variance_factor * dof;
    if (f.alpha > 0.0) threshold = std::min(threshold, chi2Quantile(dof, alpha_test));
    EdgeTest t{EdgeTest::Kind::kFit, ab.first, ab.second, sum.n, chi2, dof, threshold,
               chi2 > threshold,     {}};
    t.time_s = first_s_ + static_cast<double>(first) * block_s_;
    rep.tests.push_back(t);
  }
}

}  // namespace radreg::graph
