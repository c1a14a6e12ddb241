// The reduction of a study's runs into its summary: RMS errors against the bounds, NEES and
// its interval, consistency and association scores, in run order (the same numbers for any
// number of threads).
#include "radreg/sim/monte_carlo.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <cassert>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string_view>

#include "detail/run_result.hpp"
#include "radreg/association/assignment.hpp"
#include "radreg/engine/bounds.hpp"
#include "radreg/engine/compensation.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"
#include "radreg/engine/network_estimator.hpp"
#include "radreg/engine/solver.hpp"
#include "radreg/graph/executor.hpp"
#include "radreg/graph/graph_fusion.hpp"
#include "radreg/graph/radar_graph.hpp"
#include "radreg/sim/simulator.hpp"

namespace radreg::sim {

using detail::RunResult;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Each summary is reduced from the runs in run order: identical for any thread count.

MotionConsistencySummary reduceMotion(const std::vector<RunResult>& results) {
  MotionConsistencySummary mc;
  for (const RunResult& r : results) {
    if (!r.motion) continue;
    if (!mc.enabled) mc.run0 = *r.motion;
    mc.enabled = true;
    mc.alpha = r.motion->alpha;
    mc.flagged_rate += r.motion->flagged ? 1.0 : 0.0;
    mc.mean_chi2_over_dof += r.motion->dof > 0.0 ? r.motion->chi2 / r.motion->dof : 0.0;
    mc.targets_flagged_rate +=
        r.motion->targets > 0 ? static_cast<double>(r.motion->targets_flagged) / r.motion->targets
                              : 0.0;
  }
  if (mc.enabled) {
    const double runs = static_cast<double>(results.size());
    mc.flagged_rate /= runs;
    mc.mean_chi2_over_dof /= runs;
    mc.targets_flagged_rate /= runs;
  }
  return mc;
}

AssociationSummary reduceAssociation(const std::vector<RunResult>& results,
                                     const Scenario& scenario, const MonteCarloOptions& options) {
  AssociationSummary as;
  as.enabled = true;
  as.mode = options.association.mode;
  as.score_from_s = options.score_from_s < 0.0 ? 0.5 * scenario.duration_s : options.score_from_s;
  std::map<std::pair<RadarIndex, RadarIndex>, PairScore> pairs;
  std::vector<double> conv;
  int pictures = 0;
  for (const RunResult& r : results) {
    for (const auto& p : r.pairs) {
      auto& q = pairs[{p.a, p.b}];
      q.a = p.a;
      q.b = p.b;
      q.true_links += p.true_links;
      q.false_links += p.false_links;
      q.missed_links += p.missed_links;
    }
    conv.push_back(std::isfinite(r.convergence_scans) ? r.convergence_scans
                                                      : std::numeric_limits<double>::infinity());
    as.gospa_before += r.gospa_before;
    as.gospa_after += r.gospa_after;
    as.duplicates_before += r.dup_before;
    as.duplicates_after += r.dup_after;
    pictures += r.pictures;
    const auto& c = r.fe_counts;
    as.counts.received += c.received;
    as.counts.used += c.used;
    as.counts.unassociated += c.unassociated;
    as.counts.not_aligned += c.not_aligned;
    as.counts.rejected_invalid += c.rejected_invalid;
    as.counts.rejected_geometry += c.rejected_geometry;
    as.counts.rejected_unknown_radar += c.rejected_unknown_radar;
    as.counts.rejected_out_of_order += c.rejected_out_of_order;
    as.counts.rejected_duplicate += c.rejected_duplicate;
    as.counts.rejected_inconsistent += c.rejected_inconsistent;
    as.counts.pending += c.pending;
  }
  for (const auto& [k, p] : pairs) as.pairs.push_back(p);
  std::sort(conv.begin(), conv.end());
  as.convergence_scans = std::isfinite(conv[conv.size() / 2]) ? conv[conv.size() / 2] : kNaN;
  if (pictures > 0) {
    as.gospa_before /= pictures;
    as.gospa_after /= pictures;
    as.duplicates_before /= pictures;
    as.duplicates_after /= pictures;
  }
  for (const RunResult& r : results) {
    as.divergences += static_cast<double>(r.divergences.size());
    as.runs_diverged += r.divergences.empty() ? 0 : 1;
  }
  as.divergences /= options.runs;
  as.divergences_run0 = results.front().divergences;
  as.picture_run0 = results.front().picture;
  as.picture_before_run0 = results.front().picture_before;
  return as;
}

// With random accelerations each run has its own bound: the root mean of their variances.
void reduceRunBounds(const std::vector<RunResult>& results, Bounds& bounds) {
  const int dim = static_cast<int>(results.front().run_bounds->static_sigma.size());
  // sqrt of the mean over runs of each run's bound variance (reduced in run order).
  VecX vs = VecX::Zero(dim), vd = VecX::Zero(dim);
  for (const RunResult& r : results) {
    vs += r.run_bounds->static_sigma.cwiseAbs2();
    vd += r.run_bounds->dynamic_sigma.cwiseAbs2();
    if (r.run_bounds->static_status != SolveStatus::kObservable)
      bounds.static_status = r.run_bounds->static_status;
    if (r.run_bounds->dynamic_status != SolveStatus::kObservable)
      bounds.dynamic_status = r.run_bounds->dynamic_status;
  }
  bounds.static_sigma = (vs / static_cast<double>(results.size())).cwiseSqrt();
  bounds.dynamic_sigma = (vd / static_cast<double>(results.size())).cwiseSqrt();
}

// One warning per site: radars within 1 m of each other, grouped through a grid of 1 m cells
// (linear in the radars, so 300 radars at one site give one line, fast).
std::vector<std::string> siteWarnings(const std::vector<RadarSite>& sites) {
  const int m = static_cast<int>(sites.size());
  std::vector<std::string> out;
  std::map<std::array<std::int64_t, 3>, std::vector<int>> cells;
  for (int a = 0; a < m; ++a) {
    std::array<std::int64_t, 3> key{};
    for (int k = 0; k < 3; ++k)
      key[static_cast<std::size_t>(k)] =
          static_cast<std::int64_t>(std::floor(sites[a].position[k]));  // |x| <= 1e7 m
    cells[key].push_back(a);
  }
  std::vector<int> site_of(static_cast<std::size_t>(m));
  for (int a = 0; a < m; ++a) site_of[static_cast<std::size_t>(a)] = a;
  auto root = [&](int a) {
    while (site_of[static_cast<std::size_t>(a)] != a) a = site_of[static_cast<std::size_t>(a)];
    return a;
  };
  for (const auto& [key, members] : cells)
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find({key[0] + dx, key[1] + dy, key[2] + dz});
          if (it == cells.end()) continue;
          for (int a : members)
            for (int b : it->second)
              if (a < b && (sites[a].position - sites[b].position).norm() < 1.0)
                site_of[static_cast<std::size_t>(std::max(root(a), root(b)))] =
                    std::min(root(a), root(b));
        }
  std::map<int, std::vector<int>> groups;
  for (int a = 0; a < m; ++a) groups[root(a)].push_back(a);
  for (const auto& [site, members] : groups) {
    if (members.size() < 2) continue;
    std::string names;
    for (std::size_t i = 0; i < members.size(); ++i)
      names += (i == 0 ? "" : i + 1 == members.size() ? " and " : ", ") + sites[members[i]].id;
    out.push_back(names +
                  " are at the same site: from each other only the difference "
                  "of their biases can be seen");
  }
  return out;
}

ConsistencySummary reduceConsistency(const std::vector<RunResult>& results, double alpha,
                                     int radars) {
  ConsistencySummary c;
  c.enabled = true;
  c.alpha = alpha;
  c.suspect_rate.assign(static_cast<std::size_t>(radars), 0.0);
  for (const RunResult& r : results) {
    c.alarm_rate += r.consistency.alarm ? 1.0 : 0.0;
    if (r.consistency.suspects.size() == 1) c.suspect_rate[r.consistency.suspects[0]] += 1.0;
  }
  const double runs = static_cast<double>(results.size());
  c.alarm_rate /= runs;
  for (double& v : c.suspect_rate) v /= runs;
  c.run0 = results.front().consistency;
  return c;
}

// The RMS over runs of error / sigma at every scan time.
void reduceTimeSeries(const std::vector<RunResult>& results, const Scenario& scenario, int dim,
                      MonteCarloSummary& sum) {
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

// Sums over the runs, per bias component and per radar.
struct RunSums {
  VecX est, sq, sig;  // estimate, squared error and sigma, over the observable runs
  Eigen::VectorXi observed, applied;
  VecX raw_sq, comp_sq;  // per radar: squared position errors, raw and compensated
  Eigen::VectorXi reports;
  double nees = 0.0;
  std::vector<double> conditions;
};

// Adds every run's final estimate into a RunSums and the summary's counts; `fixed` is the
// number of components not estimated.
RunSums sumRuns(const std::vector<RunResult>& results, const VecX& truth, int m, int fixed,
                MonteCarloSummary& sum) {
  const int dim = kBiasDim * m;
  RunSums t{VecX::Zero(dim),
            VecX::Zero(dim),
            VecX::Zero(dim),
            Eigen::VectorXi::Zero(dim),
            Eigen::VectorXi::Zero(dim),
            VecX::Zero(m),
            VecX::Zero(m),
            Eigen::VectorXi::Zero(m),
            0.0,
            {}};
  t.conditions.reserve(results.size());
  for (const RunResult& r : results) {
    t.conditions.push_back(r.final_estimate.condition);
    sum.rank_min = std::min(sum.rank_min, std::max(0, r.final_estimate.rank - fixed));
    const BiasEstimate& e = r.final_estimate;
    ++sum.final_status_counts[static_cast<std::size_t>(e.status)];
    for (int i = 0; i < dim; ++i) {
      if (!e.observable[i]) continue;
      ++t.observed[i];
      t.est[i] += e.mean[i];
      t.sq[i] += (e.mean[i] - truth[i]) * (e.mean[i] - truth[i]);
      t.sig[i] += e.sigma[i];
      t.applied[i] += e.applied[i] ? 1 : 0;
    }
    if (std::isfinite(r.nees)) {
      t.nees += r.nees;
      ++sum.nees_runs;
    }
    t.raw_sq += r.raw_sq;
    t.comp_sq += r.comp_sq;
    t.reports += r.reports;
    sum.intake += r.intake;
  }
  return t;
}

// Whether component k of site r is estimated: a radar's own choice, or the atmosphere block's
// (after the radars) QNH and temperature.
bool componentEstimated(const Scenario& scenario, std::size_t r, int k) {
  if (r < scenario.radars.size()) return scenario.radars[r].estimated(k);
  return defaultEstimate(Measures::kAtmosphere)[static_cast<std::size_t>(k)];
}

// Radar r's statistics over the runs.
RadarStats radarStats(const Scenario& scenario, const RadarSite& site, int r, const RunSums& t,
                      const Bounds& bounds, const VecX& truth, const VecX& noise_sigma, int runs) {
  RadarStats rs;
  rs.id = site.id;
  rs.measures = site.measures;
  for (int k = 0; k < kBiasDim; ++k)
    rs.estimated[static_cast<std::size_t>(k)] =
        componentEstimated(scenario, static_cast<std::size_t>(r), k);
  for (int k = 0; k < kBiasDim; ++k) {
    const int i = biasOffset(r) + k;
    ComponentStats& c = rs.components[k];
    c.truth = truth[i];
    c.observable_runs = t.observed[i];
    c.crlb_over_sigma = bounds.static_sigma[i] / noise_sigma[i];
    c.crlb_dynamic_over_sigma = bounds.dynamic_sigma[i] / noise_sigma[i];
    c.applied_fraction = static_cast<double>(t.applied[i]) / runs;
    if (t.observed[i] > 0) {
      c.mean_estimate = t.est[i] / t.observed[i];
      c.rms_error = std::sqrt(t.sq[i] / t.observed[i]);
      c.rms_over_sigma = c.rms_error / noise_sigma[i];
      c.mean_sigma_over_sigma = t.sig[i] / t.observed[i] / noise_sigma[i];
    } else {
      c.mean_estimate = c.rms_error = c.rms_over_sigma = c.mean_sigma_over_sigma = kNaN;
    }
  }
  rs.position_rms_raw_m = std::sqrt(t.raw_sq[r] / std::max(1, t.reports[r]));
  rs.position_rms_compensated_m = std::sqrt(t.comp_sq[r] / std::max(1, t.reports[r]));
  return rs;
}

// The graph of run 0: components (observable when every run saw every component of theirs)
// and edges, and a warning per radar alone.
void reduceGraph(const RunResult& first, const std::vector<RadarSite>& sites,
                 const Eigen::VectorXi& observed, int runs, MonteCarloSummary& sum) {
  const int m = static_cast<int>(sites.size());
  sum.components.resize(static_cast<std::size_t>(first.components));
  for (int r = 0; r < m; ++r) sum.components[first.component_of[r]].radars.push_back(r);
  for (ComponentReport& c : sum.components) {
    c.observable = true;
    for (RadarIndex r : c.radars)
      for (int k = 0; k < kBiasDim; ++k)
        c.observable = c.observable && observed[biasOffset(r) + k] == runs;
  }
  sum.edges = first.edges;
  sum.warnings = siteWarnings(sites);
  for (const ComponentReport& c : sum.components)
    if (c.radars.size() == 1)
      sum.warnings.push_back(sites[c.radars[0]].id +
                             " shares no target with any other radar: its biases cannot be "
                             "estimated and are not applied");
}

MonteCarloStatus overallStatus(const Scenario& scenario, const MonteCarloSummary& sum,
                               const Eigen::VectorXi& observed, int runs) {
  const int full = sum.final_status_counts[static_cast<std::size_t>(SolveStatus::kObservable)];
  // Partly observable if some estimated component was seen in some run (a fixed one is known).
  bool any_seen = false;
  for (int i = 0; i < static_cast<int>(observed.size()); ++i)
    any_seen = any_seen ||
               (observed[i] > 0 &&
                componentEstimated(scenario, static_cast<std::size_t>(i / kBiasDim), i % kBiasDim));
  const int diverged = sum.final_status_counts[static_cast<std::size_t>(SolveStatus::kDiverged)];
  return diverged > 0   ? MonteCarloStatus::kDiverged
         : full == runs ? MonteCarloStatus::kOk
         : any_seen     ? MonteCarloStatus::kPartiallyObservable
                        : MonteCarloStatus::kUnobservable;
}

std::string processNoiseText(const MonteCarloOptions& options) {
  std::ostringstream pn;
  if (options.process_noise_mps2)
    pn << *options.process_noise_mps2 << " m/s^2 for every target";
  else
    pn << "matched to the scenario's motion x " << options.process_noise_scale;
  return pn.str();
}

}  // namespace

MonteCarloSummary MonteCarloStudy::summary() const {
  const Impl& st = *impl_;
  if (st.released) throw Error("Monte Carlo summary: the study's results were released");
  for (int k = 0; k < runs(); ++k)
    if (!done(k)) throw Error("Monte Carlo summary: run " + std::to_string(k) + " was not run");
  const Scenario& scenario = st.scenario;
  const MonteCarloOptions& options = st.options;
  const std::vector<RunResult>& results = st.results;
  Bounds bounds = st.bounds ? *st.bounds : sim::computeBounds(scenario, *st.model);
  const auto sites = scenario.sites();
  const int m = static_cast<int>(sites.size());
  const int dim = kBiasDim * m;

  MonteCarloSummary sum;
  sum.scenario = scenario.name;
  sum.runs = options.runs;
  sum.seed = st.seed;
  sum.estimator = options.estimator;
  sum.estimator_kind = options.estimator_kind;
  if (options.estimator_kind != EstimatorKind::kPseudo)
    sum.process_noise = processNoiseText(options);
  sum.motion = reduceMotion(results);
  // The rank over the estimated components: the solver counts the fixed ones as known.
  int fixed = 0;
  for (std::size_t r = 0; r < sites.size(); ++r)
    for (int k = 0; k < kBiasDim; ++k) fixed += componentEstimated(scenario, r, k) ? 0 : 1;
  sum.rank_min = dim - fixed;
  RunSums t = sumRuns(results, st.truth, m, fixed, sum);
  if (usesAssociation(scenario, options))
    sum.association = reduceAssociation(results, scenario, options);
  std::sort(t.conditions.begin(), t.conditions.end());
  sum.condition_median = t.conditions[t.conditions.size() / 2];
  sum.fusion = pipeline::resolveFusion(options.fusion, scenarioNetwork(scenario, options));
  sum.nees_dof = dim - fixed;
  if (sum.nees_runs > 0) {
    sum.nees_mean = t.nees / sum.nees_runs;
    sum.nees_interval95 = meanNeesInterval(sum.nees_dof, sum.nees_runs);
  }
  if (results.front().run_bounds) reduceRunBounds(results, bounds);
  for (int r = 0; r < m; ++r)
    sum.radars.push_back(
        radarStats(scenario, sites[r], r, t, bounds, st.truth, st.noise_sigma, options.runs));
  reduceGraph(results.front(), sites, t.observed, options.runs, sum);
  if (options.consistency && sum.fusion != Fusion::kPairwise && options.window_s == 0.0)
    sum.consistency = reduceConsistency(results, options.consistency_alpha, m);
  sum.status = overallStatus(scenario, sum, t.observed, options.runs);
  if (options.time_series) reduceTimeSeries(results, scenario, dim, sum);
  return sum;
}

}  // namespace radreg::sim
