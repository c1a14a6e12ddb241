#include "radreg/sim/monte_carlo.hpp"

#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/task_arena.h>
#include <oneapi/tbb/task_group.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>

#include "radreg/engine/bounds.hpp"
#include "radreg/engine/compensation.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/engine/network_estimator.hpp"
#include "radreg/engine/solver.hpp"
#include "radreg/graph/graph_fusion.hpp"
#include "radreg/graph/radar_graph.hpp"
#include "radreg/sim/simulator.hpp"

namespace radreg::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct RunResult {
  BiasEstimate final_estimate;
  double nees = kNaN;
  MatX series;              // scans x dim, error / sigma, NaN where unobservable
  VecX raw_sq, comp_sq;     // per radar: sum of squared position errors
  Eigen::VectorXi reports;  // per radar
  IntakeCounts intake;
  graph::ConsistencyReport consistency;
  std::vector<EdgeReport> edges;  // run 0 only
  std::vector<int> component_of;  // run 0 only
  int components = 0;
};

Fusion resolve(Fusion f, const Scenario& sc) {
  if (f != Fusion::kAuto) return f;
  return sc.radars.size() == 2 && !sc.hasGauge() ? Fusion::kPairwise : Fusion::kGraph;
}

std::unique_ptr<RegistrationEstimator> makeEstimator(
    const Scenario& sc, Fusion fusion, const PairwiseOptions& po,
    const std::shared_ptr<const BiasModel>& model) {
  if (fusion == Fusion::kPairwise) {
    if (sc.radars.size() != 2)
      throw InputError("fusion", "pairwise registers exactly 2 radars, the scenario has " +
                                     std::to_string(sc.radars.size()) +
                                     "; use exact, graph or naive");
    if (sc.hasGauge())
      throw InputError("fusion",
                       "pairwise does not use priors, reference radars or cooperative "
                       "targets; use exact, graph or naive");
    return std::make_unique<PairwiseEstimator>(sc.sites(), std::pair<RadarIndex, RadarIndex>{0, 1},
                                               model, po);
  }
  std::shared_ptr<const ScanFusion> f;
  if (fusion == Fusion::kExact) f = std::make_shared<const ExactFusion>();
  if (fusion == Fusion::kGraph) f = std::make_shared<const graph::GraphFusion>();
  if (fusion == Fusion::kNaive) f = std::make_shared<const NaivePairsFusion>();
  NetworkOptions no;
  no.jacobian = po.jacobian;
  no.relinearize = po.relinearize;
  no.max_iterations = po.max_iterations;
  no.iteration_step = po.iteration_step;
  no.observability = po.observability;
  no.priors = sc.priors();
  return std::make_unique<NetworkEstimator>(sc.sites(), model, f, no);
}

RunResult runOnce(const Scenario& scenario, const MonteCarloOptions& options,
                  const std::shared_ptr<const BiasModel>& model, const VecX& truth,
                  const VecX& noise_sigma, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const SimulatedRun data = simulateRun(scenario, *model, rng);
  const auto sites = scenario.sites();
  const int m = static_cast<int>(sites.size());
  const Fusion fusion = resolve(options.fusion, scenario);
  const std::unique_ptr<RegistrationEstimator> est_ptr =
      makeEstimator(scenario, fusion, options.estimator, model);
  RegistrationEstimator& est = *est_ptr;
  RunResult out;
  const int dim = kBiasDim * m;
  if (options.time_series)
    out.series = MatX::Constant(static_cast<int>(data.scans.size()), dim, kNaN);
  const auto* net = dynamic_cast<const NetworkEstimator*>(&est);
  std::unique_ptr<graph::EdgeMonitor> monitor;
  if (net && options.consistency) {
    graph::ConsistencyOptions co;
    co.alpha = options.consistency_alpha;
    co.split_time_s = 0.5 * (scenario.scanTime(0) + scenario.scanTime(scenario.numScans() - 1));
    monitor = std::make_unique<graph::EdgeMonitor>(sites, model, co);
  }
  for (std::size_t k = 0; k < data.scans.size(); ++k) {
    est.addScan(data.scans[k]);
    if (monitor) monitor->addScan(data.scans[k], net->linearizationPoint());
    if (!options.time_series) continue;
    const BiasEstimate e = est.estimate();
    for (int i = 0; i < dim; ++i)
      if (e.observable[i])
        out.series(static_cast<int>(k), i) = (e.mean[i] - truth[i]) / noise_sigma[i];
  }
  out.final_estimate = est.estimate();
  out.intake = est.intake();
  if (out.final_estimate.status == SolveStatus::kObservable) {
    // Over the free components: a reference radar's bias is fixed, not estimated.
    std::vector<int> idx;
    for (int i = 0; i < dim; ++i)
      if (out.final_estimate.sigma[i] > 0.0) idx.push_back(i);
    VecX e(idx.size());
    MatX P(idx.size(), idx.size());
    for (std::size_t a = 0; a < idx.size(); ++a) {
      e[a] = out.final_estimate.mean[idx[a]] - truth[idx[a]];
      for (std::size_t b = 0; b < idx.size(); ++b)
        P(a, b) = out.final_estimate.covariance(idx[a], idx[b]);
    }
    out.nees = nees(e, P);
  }
  if (monitor) out.consistency = monitor->check(*net);
  if (net) {
    const graph::RadarGraph g = graph::buildRadarGraph(sites, net->units());
    out.component_of = graph::connectedComponents(g, &out.components);
    for (auto [it, end] = boost::edges(g); it != end; ++it) {
      const graph::EdgeInfo& ei = g[*it];
      out.edges.push_back({ei.a, ei.b, ei.common_target_scans, ei.min_eigenvalue});
    }
  } else {
    const bool linked = est.information().measurements > 0;
    out.component_of = {0, linked ? 0 : 1};
    out.components = linked ? 1 : 2;
    if (linked) out.edges.push_back({0, 1, est.information().measurements, 0.0});
  }

  // Position error of raw and compensated reports against truth, per radar.
  out.raw_sq = VecX::Zero(m);
  out.comp_sq = VecX::Zero(m);
  out.reports = Eigen::VectorXi::Zero(m);
  for (std::size_t k = 0; k < data.scans.size(); ++k) {
    const Scan& scan = data.scans[k];
    for (std::size_t i = 0; i < scan.reports.size(); ++i) {
      const Report& rep = scan.reports[i];
      const Vec3& p = data.truth[k].positions[i];
      const Vec3& s = sites[rep.radar].position;
      const Vec3 comp = compensateReport(*model, out.final_estimate, rep);
      out.raw_sq[rep.radar] += (s + enuFromPolar(rep.polar) - p).squaredNorm();
      out.comp_sq[rep.radar] += (s + enuFromPolar(comp) - p).squaredNorm();
      ++out.reports[rep.radar];
    }
  }
  return out;
}

}  // namespace

Bounds computeBounds(const Scenario& scenario, const BiasModel& model) {
  const auto sites = scenario.sites();
  const auto tracks = scenario.truthTracks();
  Bounds b;
  // The bounds see the same gauge as the estimator: priors added, references fixed.
  const std::vector<RadarPrior> priors = scenario.priors();
  BiasInformation st = staticCrlbInformation(sites, tracks, model);
  BiasInformation dy = dynamicCrlbInformation(sites, tracks, model);
  const VecX prior = priorInformation(priors, st.dim());
  st.Y.diagonal() += prior;
  dy.Y.diagonal() += prior;
  const std::vector<bool> fixed = referenceMask(priors, st.dim());
  const BiasEstimate s = solveBias(st, sites, fixed);
  const BiasEstimate d = solveBias(dy, sites, fixed);
  b.static_sigma = s.sigma;
  b.dynamic_sigma = d.sigma;
  b.static_status = s.status;
  b.dynamic_status = d.status;
  return b;
}

void MonteCarloOptions::validate() const {
  if (runs < 1) throw InputError("runs", "must be >= 1, got " + std::to_string(runs));
  if (threads < 0) throw InputError("threads", "must be >= 0, got " + std::to_string(threads));
  estimator.validate();
}

const char* toString(Fusion f) {
  switch (f) {
    case Fusion::kAuto:
      return "auto";
    case Fusion::kPairwise:
      return "pairwise";
    case Fusion::kExact:
      return "exact";
    case Fusion::kGraph:
      return "graph";
    case Fusion::kNaive:
      return "naive";
  }
  return "unknown";
}

Fusion parseFusion(const std::string& name) {
  for (Fusion f :
       {Fusion::kAuto, Fusion::kPairwise, Fusion::kExact, Fusion::kGraph, Fusion::kNaive})
    if (name == toString(f)) return f;
  throw InputError("--fusion", "must be auto, pairwise, exact, graph or naive, got '" + name + "'");
}

const char* toString(MonteCarloStatus s) {
  switch (s) {
    case MonteCarloStatus::kOk:
      return "ok";
    case MonteCarloStatus::kPartiallyObservable:
      return "partially-observable";
    case MonteCarloStatus::kUnobservable:
      return "unobservable";
  }
  return "unknown";
}

std::string MonteCarloSummary::briefReport() const {
  std::ostringstream os;
  os << scenario << ": " << toString(status) << ", " << runs << " runs, seed " << seed
     << ", jacobian " << toString(estimator.jacobian);
  if (nees_runs > 0) {
    os << ", NEES " << nees_mean << " (dof " << nees_dof << ", 95% [" << nees_interval95.lo << ", "
       << nees_interval95.hi << "] over " << nees_runs << " runs"
       << (nees_interval95.contains(nees_mean) ? ", consistent)" : ", INCONSISTENT)");
  } else {
    os << ", NEES n/a (no fully observable run)";
  }
  return os.str();
}

MonteCarloSummary runMonteCarlo(const Scenario& scenario, const MonteCarloOptions& options,
                                const ProgressFn& progress) {
  scenario.validate();
  options.validate();
  if (scenario.radars.size() < 2)
    throw InputError("radars", "registration needs at least 2 radars, got " +
                                   std::to_string(scenario.radars.size()));
  // Bad combinations fail here, not inside the parallel runs.
  (void)makeEstimator(scenario, resolve(options.fusion, scenario), options.estimator,
                      std::make_shared<const AdditivePolarBias>());
  auto model = std::make_shared<const AdditivePolarBias>();
  const auto sites = scenario.sites();
  const int m = static_cast<int>(sites.size());
  const int dim = kBiasDim * m;
  const VecX truth = scenario.trueBias();
  const VecX noise_sigma = noiseScale(sites);
  const std::uint64_t seed = options.seed.value_or(scenario.seed);

  std::vector<RunResult> results(static_cast<std::size_t>(options.runs));
  std::atomic<int> done{0};
  auto one = [&](int k) {
    results[static_cast<std::size_t>(k)] = runOnce(scenario, options, model, truth, noise_sigma,
                                                   runSeed(seed, static_cast<std::uint64_t>(k)));
    const int n = ++done;
    if (progress) progress(n, options.runs);
  };
  Bounds bounds;
  if (options.threads == 1) {
    for (int k = 0; k < options.runs; ++k) one(k);  // serial path, no scheduler
    bounds = computeBounds(scenario, *model);
  } else {
    tbb::task_arena arena(options.threads == 0 ? tbb::task_arena::automatic : options.threads);
    arena.execute([&] {
      // The bounds depend on the truth only: computed beside the runs, not after them.
      tbb::task_group group;
      group.run([&] { bounds = computeBounds(scenario, *model); });
      tbb::parallel_for(tbb::blocked_range<int>(0, options.runs),
                        [&](const tbb::blocked_range<int>& r) {
                          for (int k = r.begin(); k != r.end(); ++k) one(k);
                        });
      group.wait();
    });
  }

  // Reductions in run order: identical for any thread count.
  MonteCarloSummary sum;
  sum.scenario = scenario.name;
  sum.runs = options.runs;
  sum.seed = seed;
  sum.estimator = options.estimator;
  VecX sum_est = VecX::Zero(dim), sum_sq = VecX::Zero(dim), sum_sig = VecX::Zero(dim);
  Eigen::VectorXi n_obs = Eigen::VectorXi::Zero(dim), n_app = Eigen::VectorXi::Zero(dim);
  VecX raw_sq = VecX::Zero(m), comp_sq = VecX::Zero(m);
  Eigen::VectorXi reports = Eigen::VectorXi::Zero(m);
  double nees_sum = 0.0;
  std::vector<double> conditions;
  conditions.reserve(results.size());
  sum.rank_min = dim;
  for (const RunResult& r : results) {
    conditions.push_back(r.final_estimate.condition);
    sum.rank_min = std::min(sum.rank_min, r.final_estimate.rank);
    const BiasEstimate& e = r.final_estimate;
    ++sum.final_status_counts[static_cast<std::size_t>(e.status)];
    for (int i = 0; i < dim; ++i) {
      if (!e.observable[i]) continue;
      ++n_obs[i];
      sum_est[i] += e.mean[i];
      sum_sq[i] += (e.mean[i] - truth[i]) * (e.mean[i] - truth[i]);
      sum_sig[i] += e.sigma[i];
      n_app[i] += e.applied[i] ? 1 : 0;
    }
    if (std::isfinite(r.nees)) {
      nees_sum += r.nees;
      ++sum.nees_runs;
    }
    raw_sq += r.raw_sq;
    comp_sq += r.comp_sq;
    reports += r.reports;
    sum.intake += r.intake;
  }
  std::sort(conditions.begin(), conditions.end());
  sum.condition_median = conditions[conditions.size() / 2];
  sum.fusion = resolve(options.fusion, scenario);
  sum.nees_dof = 0;
  for (const RadarSpec& r : scenario.radars) sum.nees_dof += r.reference ? 0 : kBiasDim;
  if (sum.nees_runs > 0) {
    sum.nees_mean = nees_sum / sum.nees_runs;
    sum.nees_interval95 = meanNeesInterval(sum.nees_dof, sum.nees_runs);
  }
  for (int r = 0; r < m; ++r) {
    RadarStats rs;
    rs.id = sites[r].id;
    for (int k = 0; k < kBiasDim; ++k) {
      const int i = biasOffset(r) + k;
      ComponentStats& c = rs.components[k];
      c.truth = truth[i];
      c.observable_runs = n_obs[i];
      c.crlb_over_sigma = bounds.static_sigma[i] / noise_sigma[i];
      c.crlb_dynamic_over_sigma = bounds.dynamic_sigma[i] / noise_sigma[i];
      c.applied_fraction = static_cast<double>(n_app[i]) / options.runs;
      if (n_obs[i] > 0) {
        c.mean_estimate = sum_est[i] / n_obs[i];
        c.rms_error = std::sqrt(sum_sq[i] / n_obs[i]);
        c.rms_over_sigma = c.rms_error / noise_sigma[i];
        c.mean_sigma_over_sigma = sum_sig[i] / n_obs[i] / noise_sigma[i];
      } else {
        c.mean_estimate = c.rms_error = c.rms_over_sigma = c.mean_sigma_over_sigma = kNaN;
      }
    }
    rs.position_rms_raw_m = std::sqrt(raw_sq[r] / std::max(1, reports[r]));
    rs.position_rms_compensated_m = std::sqrt(comp_sq[r] / std::max(1, reports[r]));
    sum.radars.push_back(rs);
  }
  // The graph of run 0: components and edges.
  const RunResult& first = results.front();
  sum.components.resize(static_cast<std::size_t>(first.components));
  for (int r = 0; r < m; ++r) sum.components[first.component_of[r]].radars.push_back(r);
  for (ComponentReport& c : sum.components) {
    c.observable = true;
    for (RadarIndex r : c.radars)
      for (int k = 0; k < kBiasDim; ++k)
        c.observable = c.observable && n_obs[biasOffset(r) + k] == options.runs;
  }
  sum.edges = first.edges;
  for (int a = 0; a < m; ++a)
    for (int b = a + 1; b < m; ++b)
      if ((sites[a].position - sites[b].position).norm() < 1.0)
        sum.warnings.push_back(sites[a].id + " and " + sites[b].id +
                               " are at the same site: from each other only the difference "
                               "of their biases can be seen");
  for (const ComponentReport& c : sum.components)
    if (c.radars.size() == 1)
      sum.warnings.push_back(sites[c.radars[0]].id +
                             " shares no target with any other radar: its biases cannot be "
                             "estimated and are not applied");
  sum.consistency.enabled = options.consistency && sum.fusion != Fusion::kPairwise;
  if (sum.consistency.enabled) {
    sum.consistency.alpha = options.consistency_alpha;
    sum.consistency.suspect_rate.assign(static_cast<std::size_t>(m), 0.0);
    for (const RunResult& r : results) {
      sum.consistency.alarm_rate += r.consistency.alarm ? 1.0 : 0.0;
      if (r.consistency.suspects.size() == 1)
        sum.consistency.suspect_rate[r.consistency.suspects[0]] += 1.0;
    }
    sum.consistency.alarm_rate /= options.runs;
    for (double& v : sum.consistency.suspect_rate) v /= options.runs;
    sum.consistency.run0 = first.consistency;
  }
  const int full = sum.final_status_counts[static_cast<std::size_t>(SolveStatus::kObservable)];
  sum.status = full == options.runs        ? MonteCarloStatus::kOk
               : (n_obs.array() > 0).any() ? MonteCarloStatus::kPartiallyObservable
                                           : MonteCarloStatus::kUnobservable;

  if (options.time_series) {
    const int scans = scenario.numScans();
    for (int k = 0; k < scans; ++k) sum.scan_times_s.push_back(scenario.scanTime(k));
    sum.rms_over_sigma_series = MatX::Constant(scans, dim, kNaN);
    for (int k = 0; k < scans; ++k) {
      for (int i = 0; i < dim; ++i) {
        double s2 = 0.0;
        int n = 0;
        for (const RunResult& r : results) {
          const double v = r.series(k, i);
          if (std::isnan(v)) continue;
          s2 += v * v;
          ++n;
        }
        if (n > 0) sum.rms_over_sigma_series(k, i) = std::sqrt(s2 / n);
      }
    }
  }
  return sum;
}

}  // namespace radreg::sim
