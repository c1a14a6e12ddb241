#include "radreg/graph/consistency.hpp"

#include <boost/graph/breadth_first_search.hpp>
#include <boost/property_map/property_map.hpp>

#include <boost/math/distributions/chi_squared.hpp>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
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
std::pair<double, int> chi2Of(const BiasVec& delta, const MatB& C, const BiasVec& scale) {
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
  return {chi2, dof};
}

}  // namespace

void ConsistencyOptions::validate() const {
  if (!(alpha > 0.0 && alpha < 1.0))
    throw InputError("consistency.alpha", "must be in (0, 1), got " + std::to_string(alpha));
}

const char* toString(EdgeTest::Kind k) {
  switch (k) {
    case EdgeTest::Kind::kNetwork:
      return "network";
    case EdgeTest::Kind::kStationarity:
      return "stationarity";
    case EdgeTest::Kind::kCycle:
      return "cycle";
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

EdgeMonitor::EdgeMonitor(std::vector<RadarSite> sites, std::shared_ptr<const BiasModel> model,
                         ConsistencyOptions options)
    : sites_(std::move(sites)), model_(std::move(model)), options_(options) {
  validateSites(sites_);
  options_.validate();
  if (!model_) throw InputError("model", "a bias model is required");
}

void EdgeMonitor::addScan(const Scan& scan, const VecX& b_lin) {
  groupTargetScans(scan, sites_, intake_, order_, target_scans_);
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
        PairMat dY = PairMat::Zero();
        PairVec dy = PairVec::Zero();
        addPseudoMeasurement(lin, bl, dY, dy);
        Acc& acc = acc_[{a.radar, b.radar, half}];
        acc.Y += dY;
        acc.y += dy;
        ++acc.n;
        if (reports.size() == 2 && !target_scans_.references[t]) {
          Acc& p = pair_only_[{a.radar, b.radar}];
          p.Y += dY;
          p.y += dy;
          ++p.n;
        }
      }
    }
  }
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
  const BiasEstimate network = net.estimate();
  ConsistencyReport rep;
  // What a pair's own solution leaves out: the components that are not estimated.
  const std::vector<bool> unestimated =
      unestimatedMask(net.options().priors, kBiasDim * static_cast<int>(sites_.size()));
  auto fixedOf = [&](RadarIndex a, RadarIndex b) {
    std::vector<bool> f(2 * kBiasDim);
    for (int k = 0; k < kBiasDim; ++k) {
      f[static_cast<std::size_t>(k)] = unestimated[static_cast<std::size_t>(biasOffset(a) + k)];
      f[static_cast<std::size_t>(kBiasDim + k)] =
          unestimated[static_cast<std::size_t>(biasOffset(b) + k)];
    }
    return f;
  };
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
  std::size_t n_tests = cycles.size();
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
      const auto [chi2, dof] = chi2Of(delta, C, biasScale(sa));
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
        const auto [chi2, dof] = chi2Of(r1.d - r0.d, r0.P + r1.P, biasScale(sa));  // independent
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
    const auto [chi2, dof] = chi2Of(sum, cov, biasScale(sites_[cyc[0]]));
    if (dof == 0) continue;
    EdgeTest t{EdgeTest::Kind::kCycle, cyc.front(), cyc.back(), pairs, chi2, dof,
               threshold(dof),         false,       cyc};
    t.alarm = chi2 > t.threshold;
    rep.tests.push_back(t);
  }
  for (const EdgeTest& t : rep.tests) rep.alarm = rep.alarm || t.alarm;
  if (!rep.alarm) return rep;

  // (1) A radar on two or more failing stationarity tests, more than any other.
  const std::size_t m = sites_.size();
  std::vector<std::set<RadarIndex>> partners(m);
  for (const EdgeTest& t : rep.tests) {
    if (!t.alarm || t.kind != EdgeTest::Kind::kStationarity) continue;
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
  // (2) Leave one radar out. The edge estimates then hold data the reduced solution lacks, so
  // the difference is tested with the sum of both covariances (conservative).
  std::vector<RadarIndex> clean;
  for (std::size_t r = 0; r < m; ++r) {
    const auto out = static_cast<RadarIndex>(r);
    BiasInformation reduced(static_cast<int>(m));
    for (const auto& [radars, li] : net.units())
      if (std::find(radars.begin(), radars.end(), out) == radars.end()) mergeLocal(li, reduced);
    const BiasEstimate e = solveBias(net.withPriors(reduced), sites_, net.fixed());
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
      const auto [chi2, dof] = chi2Of(delta, C, biasScale(sites_[ab.first]));
      if (dof > 0 && chi2 > threshold(dof)) consistent = false;
    }
    if (consistent) clean.push_back(out);
  }
  if (clean.size() == 1) rep.suspects = clean;
  return rep;
}

}  // namespace radreg::graph
