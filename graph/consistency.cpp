#include "radreg/graph/consistency.hpp"

#include <boost/graph/breadth_first_search.hpp>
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
std::pair<double, int> chi2Of(const BiasVec& delta, const MatB& C, const BiasVec& scale,
                              double v) {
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
    throw InputError("consistency.block_s", "must be in [0, 1e9) s, got " + std::to_string(block_s));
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

EdgeMonitor::Acc& EdgeMonitor::Acc::operator+=(const Acc& o) {
  Y += o.Y;
  y += o.y;
  cost += o.cost;
  n += o.n;
  return *this;
}

EdgeMonitor::EdgeMonitor(std::vector<RadarSite> sites, std::shared_ptr<const BiasModel> model,
                         ConsistencyOptions options)
    : sites_(std::move(sites)),
      model_(std::move(model)),
      options_(options),
      block_s_(options.block_s) {
  validateSites(sites_);
  options_.validate();
  if (!model_) throw InputError("model", "a bias model is required");
}

void EdgeMonitor::mergeBlocks() {
  // Neighbours merge: the blocks double in length, and their count halves.
  for (auto& [edge, blocks] : blocks_) {
    std::vector<Acc> merged((blocks.size() + 1) / 2);
    for (std::size_t i = 0; i < blocks.size(); ++i) merged[i / 2] += blocks[i];
    blocks = std::move(merged);
  }
  block_s_ *= 2.0;
}

void EdgeMonitor::addToBlock(const Edge& e, double time_s, const Acc& add) {
  auto index = [&] { return static_cast<std::size_t>(std::floor((time_s - first_s_) / block_s_)); };
  std::size_t k = index();
  while (k >= static_cast<std::size_t>(options_.max_blocks)) {
    mergeBlocks();
    k = index();
  }
  std::vector<Acc>& blocks = blocks_[e];
  if (blocks.size() <= k) blocks.resize(k + 1);
  blocks[k] += add;
}

void EdgeMonitor::addScan(const Scan& scan, const VecX& b_lin) {
  groupTargetScans(scan, sites_, intake_, order_, target_scans_);
  if (std::isnan(first_s_)) first_s_ = scan.time_s;
  last_s_ = scan.time_s;
  const int half = options_.split_time_s > 0.0 && scan.time_s >= options_.split_time_s ? 1 : 0;
  for (std::size_t t = 0; t < target_scans_.size(); ++t) {
    const auto reports = target_scans_.reportsOf(t);
    for (std::size_t i = 0; i < reports.size(); ++i) {
      for (std::size_t j = i + 1; j < reports.size(); ++j) {
        const Report& a = *reports[i];
        const Report& b = *reports[j];
        const PairVec bl = pairBiases(b_lin, a.radar, b.radar);
        const PairLinearization lin = linearizePair(
            sites_[a.radar], sites_[b.radar], *model_, a.polar, b.polar, bl, JacobianPoint::kFused,
            true, a.extra_sigma_m * a.extra_sigma_m, b.extra_sigma_m * b.extra_sigma_m);
        Acc add;
        addPseudoMeasurement(lin, bl, add.Y, add.y, &add.cost);
        add.n = 1;
        acc_[{a.radar, b.radar, half}] += add;
        if (reports.size() == 2 && !target_scans_.references[t]) pair_only_[{a.radar, b.radar}] += add;
        if (block_s_ > 0.0) addToBlock({a.radar, b.radar}, scan.time_s, add);
      }
    }
  }
}

EdgeMonitor::State EdgeMonitor::state(std::size_t max_records) const {
  using Part = State::Part;
  State st;
  st.first_s = first_s_;
  st.last_s = last_s_;
  auto fixed = [&] {
    std::vector<State::Record> out;
    for (const auto& [key, acc] : acc_)
      out.push_back({std::get<2>(key) == 0 ? Part::kFirstHalf : Part::kSecondHalf,
                     std::get<0>(key), std::get<1>(key), 0, acc});
    for (const auto& [ab, acc] : pair_only_) out.push_back({Part::kPairOnly, ab.first, ab.second, 0, acc});
    return out;
  };
  EdgeMonitor coarse = *this;  // merged on a copy when the blocks are too many
  for (;;) {
    st.records = fixed();
    for (const auto& [ab, blocks] : coarse.blocks_)
      for (std::size_t k = 0; k < blocks.size(); ++k)
        if (blocks[k].n > 0)
          st.records.push_back({Part::kBlock, ab.first, ab.second, static_cast<int>(k), blocks[k]});
    st.block_s = coarse.block_s_;
    if (st.records.size() <= max_records || coarse.block_s_ <= 0.0) return st;
    std::size_t most = 0;
    for (const auto& [ab, blocks] : coarse.blocks_) most = std::max(most, blocks.size());
    if (most <= 1) return st;  // one block per edge: nothing left to merge
    coarse.mergeBlocks();
  }
}

void EdgeMonitor::restore(const State& st) {
  using Part = State::Part;
  const auto m = static_cast<RadarIndex>(sites_.size());
  if (!st.records.empty() && !(std::isfinite(st.first_s) && std::isfinite(st.last_s) &&
                               st.first_s <= st.last_s))
    throw InputError("monitor.first_s", "must be finite and at most last_s when data are held");
  const bool blocks = options_.block_s > 0.0;
  if (blocks && !(st.block_s >= options_.block_s && std::isfinite(st.block_s)))
    throw InputError("monitor.block_s", "must be at least the block length of the options (" +
                                            std::to_string(options_.block_s) + " s), got " +
                                            std::to_string(st.block_s));
  decltype(acc_) acc;
  decltype(pair_only_) pair_only;
  decltype(blocks_) block_map;
  for (std::size_t i = 0; i < st.records.size(); ++i) {
    const State::Record& r = st.records[i];
    const std::string field = "monitor.records[" + std::to_string(i) + "]";
    if (!(r.a >= 0 && r.a < r.b && r.b < m))
      throw InputError(field, "must join radars a < b of the network's " + std::to_string(m) +
                                  ", got " + std::to_string(r.a) + " and " + std::to_string(r.b));
    if (!(r.acc.Y.allFinite() && r.acc.y.allFinite() && std::isfinite(r.acc.cost) && r.acc.n >= 0))
      throw InputError(field, "must hold finite values and a count >= 0");
    switch (r.part) {
      case Part::kFirstHalf:
      case Part::kSecondHalf:
        acc[{r.a, r.b, r.part == Part::kFirstHalf ? 0 : 1}] += r.acc;
        break;
      case Part::kPairOnly:
        pair_only[{r.a, r.b}] += r.acc;
        break;
      case Part::kBlock: {
        if (!blocks || r.block < 0 || r.block >= options_.max_blocks)
          throw InputError(field, "a block must be in [0, " + std::to_string(options_.max_blocks) +
                                      ") with blocks on, got " + std::to_string(r.block));
        std::vector<Acc>& v = block_map[{r.a, r.b}];
        if (v.size() <= static_cast<std::size_t>(r.block)) v.resize(static_cast<std::size_t>(r.block) + 1);
        v[static_cast<std::size_t>(r.block)] += r.acc;
        break;
      }
    }
  }
  acc_ = std::move(acc);
  pair_only_ = std::move(pair_only);
  blocks_ = std::move(block_map);
  block_s_ = blocks ? st.block_s : options_.block_s;
  first_s_ = st.first_s;
  last_s_ = st.last_s;
}

RadarGraph EdgeMonitor::graph() const {
  std::map<Edge, Acc> whole;
  for (const auto& [key, acc] : acc_) whole[{std::get<0>(key), std::get<1>(key)}] += acc;
  RadarGraph g(sites_.size());
  for (const auto& [ab, acc] : whole) {
    // Over the offsets (range, azimuth, elevation) of the pair, whatever else is estimated.
    Mat6 Y;
    Y << acc.Y.block<3, 3>(0, 0), acc.Y.block<3, 3>(0, kBiasDim), acc.Y.block<3, 3>(kBiasDim, 0),
        acc.Y.block<3, 3>(kBiasDim, kBiasDim);
    Vec6 s;
    s << sites_[ab.first].sigma, sites_[ab.second].sigma;
    Eigen::SelfAdjointEigenSolver<Mat6> eig(s.asDiagonal() * Y * s.asDiagonal(),
                                            Eigen::EigenvaluesOnly);
    EdgeInfo e;
    e.a = ab.first;
    e.b = ab.second;
    e.common_target_scans = acc.n;
    e.min_eigenvalue = eig.eigenvalues()[0];
    e.max_eigenvalue = eig.eigenvalues()[5];
    boost::add_edge(static_cast<std::size_t>(ab.first), static_cast<std::size_t>(ab.second), e, g);
  }
  return g;
}

namespace {

struct EdgeData {
  PairMat Y = PairMat::Zero();
  PairVec y = PairVec::Zero();
  std::int64_t n = 0;
};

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

ConsistencyReport EdgeMonitor::check(const BiasEstimate& network,
                                     const std::vector<bool>& unestimated,
                                     const NetworkEstimator* net) const {
  ConsistencyReport rep;
  auto fixedOf = [&](RadarIndex a, RadarIndex b) { return fixedMask(unestimated, a, b); };
  std::map<std::pair<RadarIndex, RadarIndex>, std::pair<EdgeData, EdgeData>> edges;
  for (const auto& [key, acc] : acc_) {
    auto& e = edges[{std::get<0>(key), std::get<1>(key)}];
    EdgeData& h = std::get<2>(key) == 0 ? e.first : e.second;
    h.Y = acc.Y;
    h.y = acc.y;
    h.n = acc.n;
  }
  // The cycle basis: a BFS spanning forest of the pair-only edges that give a testable
  // relative bias; every other such edge closes one fundamental cycle.
  std::map<std::pair<RadarIndex, RadarIndex>, Relative> pair_rel;
  for (const auto& [ab, acc] : pair_only_) {
    const Relative r =
        relativeOf(acc.Y, acc.y, sites_[ab.first], sites_[ab.second], fixedOf(ab.first, ab.second));
    if (r.ok) pair_rel[ab] = r;
  }
  // The spanning forest by breadth-first search over the radar-pair graph of these edges
  // (Boost.Graph; out-edges in insertion order, so the forest depends on the data only).
  const std::size_t m_radars = sites_.size();
  RadarGraph g(m_radars);
  for (const auto& [ab, r] : pair_rel) {
    EdgeInfo e;
    e.a = ab.first;
    e.b = ab.second;
    boost::add_edge(static_cast<std::size_t>(ab.first), static_cast<std::size_t>(ab.second), e, g);
  }
  std::vector<RadarIndex> parent(m_radars, -1), depth(m_radars, -1);
  std::set<std::pair<RadarIndex, RadarIndex>> tree;
  struct Forest : boost::default_bfs_visitor {
    std::vector<RadarIndex>* parent;
    std::vector<RadarIndex>* depth;
    std::set<std::pair<RadarIndex, RadarIndex>>* tree;
    void tree_edge(RadarGraph::edge_descriptor e, const RadarGraph& gr) const {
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
  std::vector<boost::default_color_type> color(m_radars, boost::white_color);
  const auto color_map =
      boost::make_iterator_property_map(color.begin(), boost::get(boost::vertex_index, g));
  for (std::size_t root = 0; root < m_radars; ++root) {
    if (color[root] != boost::white_color) continue;
    depth[root] = 0;
    boost::breadth_first_visit(g, root, boost::visitor(visitor).color_map(color_map));
  }
  std::vector<std::vector<RadarIndex>> cycles;
  for (const auto& [ab, r] : pair_rel) {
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
    cycles.push_back(cyc);  // a -> ... -> lca -> ... -> b, closed by b -> a
  }

  // Bonferroni: the number of tests is known before any is run.
  std::size_t n_tests = cycles.size() + changeTestCount();
  for (const auto& [ab, halves] : edges)
    n_tests +=
        1 + (options_.split_time_s > 0.0 && halves.first.n > 0 && halves.second.n > 0 ? 1 : 0);
  const double alpha_test = options_.alpha / static_cast<double>(std::max<std::size_t>(1, n_tests));
  auto threshold = [&](int dof) {
    return boost::math::quantile(
        boost::math::complement(boost::math::chi_squared(dof), alpha_test));
  };
  MatBP D;
  D << MatB::Identity(), -MatB::Identity();
  std::map<std::pair<RadarIndex, RadarIndex>, Relative> whole;
  for (const auto& [ab, halves] : edges) {
    const auto [a, b] = ab;
    const RadarSite& sa = sites_[a];
    const RadarSite& sb = sites_[b];
    const Relative edge = relativeOf(halves.first.Y + halves.second.Y,
                                     halves.first.y + halves.second.y, sa, sb, fixedOf(a, b));
    whole[ab] = edge;
    if (edge.ok) {
      // Hausman: for an efficient network estimate cov(edge - network) = cov(edge) - cov(network).
      const BiasVec delta = edge.d - D * pairBiases(network.mean, a, b);
      const MatB C = edge.P - D * pairBlock(network.covariance, a, b) * D.transpose();
      const auto [chi2, dof] = chi2Of(delta, C, biasScale(sa), options_.variance_factor);
      if (dof > 0) {
        EdgeTest t{EdgeTest::Kind::kNetwork, a,     b, halves.first.n + halves.second.n, chi2, dof,
                   threshold(dof),           false, {}};
        t.alarm = chi2 > t.threshold;
        rep.tests.push_back(t);
      }
    }
    if (options_.split_time_s > 0.0 && halves.first.n > 0 && halves.second.n > 0) {
      const Relative r0 = relativeOf(halves.first.Y, halves.first.y, sa, sb, fixedOf(a, b));
      const Relative r1 = relativeOf(halves.second.Y, halves.second.y, sa, sb, fixedOf(a, b));
      if (r0.ok && r1.ok) {
        const auto [chi2, dof] =  // the halves are independent
            chi2Of(r1.d - r0.d, r0.P + r1.P, biasScale(sa), options_.variance_factor);
        if (dof > 0) {
          EdgeTest t{EdgeTest::Kind::kStationarity,
                     a,
                     b,
                     halves.first.n + halves.second.n,
                     chi2,
                     dof,
                     threshold(dof),
                     false,
                     {}};
          t.alarm = chi2 > t.threshold;
          rep.tests.push_back(t);
        }
      }
    }
  }
  for (const std::vector<RadarIndex>& cyc : cycles) {
    BiasVec sum = BiasVec::Zero();
    MatB cov = MatB::Zero();
    std::int64_t pairs = 0;
    for (std::size_t i = 0; i < cyc.size(); ++i) {
      const RadarIndex u = cyc[i], v = cyc[(i + 1) % cyc.size()];
      const std::pair<RadarIndex, RadarIndex> key{std::min(u, v), std::max(u, v)};
      const Relative& r = pair_rel.at(key);
      sum += u < v ? r.d : BiasVec(-r.d);  // b_u - b_v
      cov += r.P;                          // disjoint data: independent
      pairs += pair_only_.at(key).n;
    }
    const auto [chi2, dof] = chi2Of(sum, cov, biasScale(sites_[cyc[0]]), options_.variance_factor);
    if (dof == 0) continue;
    EdgeTest t{EdgeTest::Kind::kCycle, cyc.front(), cyc.back(), pairs, chi2, dof,
               threshold(dof),         false,       cyc};
    t.alarm = chi2 > t.threshold;
    rep.tests.push_back(t);
  }
  changeTests(unestimated, alpha_test, rep);
  fitTests(network, options_.fit.alpha / static_cast<double>(std::max<std::size_t>(1, edges.size())),
           rep);
  for (const EdgeTest& t : rep.tests) rep.alarm = rep.alarm || t.alarm;
  if (!rep.alarm) return rep;

  // (1) A radar on two or more failing tests of its own edges over time, more than any other.
  const std::size_t m = sites_.size();
  std::vector<std::set<RadarIndex>> partners(m);
  for (const EdgeTest& t : rep.tests) {
    if (!t.alarm || t.kind == EdgeTest::Kind::kNetwork || t.kind == EdgeTest::Kind::kCycle) continue;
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
  if (most >= 2 && at_most == 1) {
    rep.suspects.push_back(best);
    return rep;
  }
  if (!net) return rep;
  // (2) Leave one radar out. The edge estimates then hold data the reduced solution lacks, so
  // the difference is tested with the sum of both covariances (conservative).
  std::vector<RadarIndex> clean;
  for (std::size_t r = 0; r < m; ++r) {
    const auto out = static_cast<RadarIndex>(r);
    BiasInformation reduced(static_cast<int>(m));
    for (const auto& [radars, li] : net->units())
      if (std::find(radars.begin(), radars.end(), out) == radars.end()) mergeLocal(li, reduced);
    const BiasEstimate e = solveBias(net->withPriors(reduced), sites_, net->fixed());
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
      const auto [chi2, dof] = chi2Of(delta, C, biasScale(sites_[ab.first]), options_.variance_factor);
      if (dof > 0 && chi2 > threshold(dof)) consistent = false;
    }
    if (consistent) clean.push_back(out);
  }
  if (clean.size() == 1) rep.suspects = clean;
  return rep;
}

// Eq. 34 (docs/model.md sec. 10a): per edge, the relative bias from the blocks before each boundary against the one
// from the blocks after it (independent data). The boundary of the largest chi-square in
// p-value is reported; its threshold is at alpha_test over the boundaries tried (Bonferroni
// within the edge), so the edge's test keeps its false-alarm probability alpha_test.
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
      const double p = boost::math::cdf(boost::math::complement(boost::math::chi_squared(dof), chi2));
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
  const double from_s =
      options_.fit_window_s > 0.0 ? last_s_ - options_.fit_window_s : -std::numeric_limits<double>::infinity();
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
               chi2 > threshold, {}};
    t.time_s = first_s_ + static_cast<double>(first) * block_s_;
    rep.tests.push_back(t);
  }
}

}  // namespace radreg::graph
