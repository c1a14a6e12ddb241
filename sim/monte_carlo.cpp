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
#include "detail/run_result.hpp"
#include "radreg/sim/simulator.hpp"

namespace radreg::sim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using detail::RunResult;

// GOSPA (alpha = 2, p = 2, cut-off c) of `estimates` against `truths`: the optimal assignment
// with cost d^2 inside the cut-off and c^2 / 2 per miss or false track.
double gospa(const std::vector<Vec3>& estimates, const std::vector<Vec3>& truths, double c) {
  std::vector<association::GatedPair> pairs;
  for (const auto& [i, j] : association::nearbyPairs(estimates, truths, c)) {
    const double d2 = (estimates[static_cast<std::size_t>(i)] - truths[static_cast<std::size_t>(j)])
                          .squaredNorm();
    if (d2 < c * c) pairs.push_back({i, j, d2});
  }
  return std::sqrt(association::solveSparseAssignment(static_cast<int>(estimates.size()),
                                                      static_cast<int>(truths.size()), pairs,
                                                      0.5 * c * c)
                       .cost);
}

double duplicates(const std::vector<association::FusedTrack>& picture,
                  const association::TrackIdentity& truth) {
  std::map<std::uint64_t, int> per_target;
  for (const auto& f : picture)
    if (const std::uint64_t t = AssociationScorer::majority(f, truth); t != association::kNoLabel)
      ++per_target[t];
  double n = 0.0;
  for (const auto& [t, k] : per_target) n += k - 1;
  return n;
}

// The process noise the dynamics-aware estimators assume: one value for every target, or the
// scenario's true motion (scaled).
ProcessNoiseOptions assumedProcessNoise(const Scenario& sc, const MonteCarloOptions& o) {
  if (o.process_noise_mps2) {
    ProcessNoiseOptions p;
    p.default_mps2 = *o.process_noise_mps2;
    return p;
  }
  return sc.matchedProcessNoise(o.process_noise_scale);
}

// The run's final NEES (over the free components: a reference radar's bias is fixed, not
// estimated), and its radar graph: components and edges.
void finishRun(const RegistrationEstimator& est, const std::vector<RadarSite>& sites,
               const VecX& truth, RunResult& out) {
  out.final_estimate = est.estimate();
  out.intake = est.intake();
  if (out.final_estimate.status == SolveStatus::kObservable) {
    std::vector<int> free;
    for (int i = 0; i < static_cast<int>(truth.size()); ++i)
      if (out.final_estimate.sigma[i] > 0.0) free.push_back(i);
    VecX e(free.size());
    MatX P(free.size(), free.size());
    for (std::size_t a = 0; a < free.size(); ++a) {
      e[a] = out.final_estimate.mean[free[a]] - truth[free[a]];
      for (std::size_t b = 0; b < free.size(); ++b)
        P(a, b) = out.final_estimate.covariance(free[a], free[b]);
    }
    out.nees = nees(e, P);
  }
  if (const auto* net = dynamic_cast<const NetworkEstimator*>(&est)) {
    out.component_of = net->graph().components(&out.components);
    for (const graph::EdgeInfo& ei : graph::edgeReports(sites, net->graph()))
      out.edges.push_back({ei.a, ei.b, ei.common_target_scans, ei.min_eigenvalue});
  } else if (sites.size() == 2) {
    const bool linked = est.information().measurements > 0;
    out.component_of = {0, linked ? 0 : 1};
    out.components = linked ? 1 : 2;
    if (linked) out.edges.push_back({0, 1, est.information().measurements, 0.0});
  } else {
    // An estimator without pair units: two radars are linked where their information couples
    // them (targets they share); it does not count the shared target-scans.
    const BiasInformation info = est.information();
    const int m = static_cast<int>(sites.size());
    graph::RadarGraph g(static_cast<std::size_t>(m));
    for (int a = 0; a < m; ++a)
      for (int b = a + 1; b < m; ++b)
        if (info.Y.block<kBiasDim, kBiasDim>(biasOffset(a), biasOffset(b)).cwiseAbs().maxCoeff() >
            0.0) {
          boost::add_edge(static_cast<std::size_t>(a), static_cast<std::size_t>(b), g);
          out.edges.push_back({a, b, 0, 0.0});
        }
    out.component_of = graph::connectedComponents(g, &out.components);
  }
}

}  // namespace

bool usesAssociation(const Scenario& sc, const MonteCarloOptions& o) {
  return o.association.mode != association::AssociationMode::kTruth || !sc.synchronous();
}

pipeline::Network scenarioNetwork(const Scenario& sc, const MonteCarloOptions& o) {
  pipeline::Network n;
  n.sites = sc.sites();
  n.priors = sc.priors();
  n.process_noise = assumedProcessNoise(sc, o);
  for (const TargetSpec& t : sc.targets)
    if (t.reference_sigma_m > 0.0) n.has_references = true;
  if (const auto frame = sc.frame()) n.earth_centre_m = frame->earthCentre();
  return n;
}

pipeline::EstimatorChoice estimatorChoice(const MonteCarloOptions& o) {
  pipeline::EstimatorChoice c;
  c.kind = o.estimator_kind;
  c.fusion = o.fusion;
  c.pseudo = o.estimator;
  c.dynamic = o.dynamic;
  c.askf = o.askf;
  return c;
}

pipeline::PipelineOptions pipelineOptions(const Scenario& sc, const MonteCarloOptions& o,
                                          std::uint64_t seed) {
  pipeline::PipelineOptions p;
  p.estimator = estimatorChoice(o);
  p.association = o.association;
  p.direct_labels = !usesAssociation(sc, o);
  p.tracker = o.tracker;
  p.window_s = o.window_s;
  for (std::size_t r = 0; r < sc.radars.size(); ++r)  // local numbers that mean nothing
    p.first_track_id.push_back(1 + runSeed(seed, 77 + r) % 100000 * 1000);
  // The consistency checks of a labelled synchronous network run: one estimator followed over
  // the run (not with a window, whose estimator is replaced as it goes), its halves split at
  // mid-run.
  p.checks = pipeline::PipelineOptions::Checks::kOff;
  if (p.direct_labels && o.consistency && o.window_s == 0.0 &&
      p.estimator.kind == pipeline::EstimatorKind::kPseudo &&
      pipeline::resolveFusion(p.estimator.fusion, scenarioNetwork(sc, o)) !=
          pipeline::Fusion::kPairwise) {
    p.checks = pipeline::PipelineOptions::Checks::kOn;
    p.check_options = graph::ConsistencyOptions{};
    p.check_options.alpha = o.consistency_alpha;
    p.check_options.split_time_s = 0.5 * (sc.scanTime(0) + sc.scanTime(sc.numScans() - 1));
  }
  return p;
}

std::vector<pipeline::RadarScan> radarScansOf(const Scan& scan) {
  std::vector<pipeline::RadarScan> out;
  for (const Report& r : scan.reports) {
    if (out.empty() || out.back().radar != r.radar) {
      out.emplace_back();
      out.back().time_s = scan.time_s;
      out.back().radar = r.radar;
    }
    out.back().reports.push_back(r);
    out.back().labels.push_back(r.target);
  }
  return out;
}

namespace {

// The full chain a real network runs: each radar's own tracker, the track-to-track front end,
// and the estimator fed with the front end's time-aligned target-scans; the front end sees the
// estimator's information after every batch (joint association and registration).
RunResult runAssociated(const Scenario& scenario, const MonteCarloOptions& options,
                        const std::shared_ptr<const BiasModel>& model, const VecX& truth,
                        const VecX& noise_sigma, std::uint64_t seed, bool keep_picture) {
  const std::vector<SimulatedScan> scans = simulateRadarScans(scenario, *model, seed);
  const std::vector<TargetPath> paths = radarScanPaths(scenario, seed);
  const auto sites = scenario.sites();
  const int m = static_cast<int>(sites.size());
  const int dim = kBiasDim * m;
  const double half = 0.5 * scenario.duration_s;
  pipeline::Pipeline pl(scenarioNetwork(scenario, options), model,
                        pipelineOptions(scenario, options, seed));
  const association::AssociationFrontEnd& fe = *pl.frontEnd();
  AssociationScorer scorer(options.score_from_s < 0.0 ? half : options.score_from_s);
  RunResult out;
  if (options.time_series) out.series = MatX::Constant(scenario.numScans(), dim, kNaN);
  out.raw_sq = VecX::Zero(m);
  out.comp_sq = VecX::Zero(m);
  out.reports = Eigen::VectorXi::Zero(m);
  int next_picture = 0;
  auto pictures_until = [&](double t) {
    // Pictures and the time series at the scenario's scan times up to t.
    while (next_picture < scenario.numScans() && scenario.scanTime(next_picture) <= t) {
      const double tp = scenario.scanTime(next_picture);
      if (options.time_series) {
        const BiasEstimate e = pl.estimate();
        for (int i = 0; i < dim; ++i)
          if (e.observable[i])
            out.series(next_picture, i) = (e.mean[i] - truth[i]) / noise_sigma[i];
      }
      if (tp >= half) {
        std::vector<Vec3> truths;
        for (const TargetPath& path : paths) {
          const Vec3 p = path.positionAt(tp);
          for (const RadarSpec& r : scenario.radars)
            if (r.covers(p)) {
              truths.push_back(p);
              break;
            }
        }
        const auto after = fe.picture(tp, true), before = fe.picture(tp, false);
        std::vector<Vec3> pa, pb;
        for (const auto& f : after) pa.push_back(f.position);
        for (const auto& f : before) pb.push_back(f.position);
        out.gospa_after += gospa(pa, truths, options.gospa_cutoff_m);
        out.gospa_before += gospa(pb, truths, options.gospa_cutoff_m);
        out.dup_after += duplicates(after, pl.trackLabels());
        out.dup_before += duplicates(before, pl.trackLabels());
        ++out.pictures;
        if (keep_picture) {
          for (const auto& f : after)
            out.picture.push_back({tp, f.position.x(), f.position.y(), f.position.z(),
                                   static_cast<double>(f.members.size())});
          for (const auto& f : before)
            out.picture_before.push_back({tp, f.position.x(), f.position.y(), f.position.z(),
                                          static_cast<double>(f.members.size())});
        }
      }
      ++next_picture;
    }
  };
  for (std::size_t k = 0; k < scans.size();) {
    const double t = scans[k].time_s;
    pictures_until(t - 1e-9);
    for (; k < scans.size() && scans[k].time_s == t; ++k) {
      const SimulatedScan& s = scans[k];
      pl.addRadarScan(s);
      for (std::size_t i = 0; i < s.reports.size(); ++i) {
        if (s.labels[i] == association::kNoLabel) continue;
        const RadarSite& site = sites[static_cast<std::size_t>(s.radar)];
        out.raw_sq[s.radar] +=
            (commonFromPolar(site, s.reports[i].polar) - s.positions[i]).squaredNorm();
        ++out.reports[s.radar];
      }
    }
    pl.flush();
    scorer.observe(fe, pl.lastTrackBatch(), pl.trackLabels());
  }
  pictures_until(scenario.duration_s + 1.0);
  pl.finish();
  finishRun(pl.estimator(), sites, truth, out);
  out.intake = pl.intake();
  out.fe_counts = fe.counts();
  out.divergences = fe.divergences();
  out.pairs = scorer.pairScores();
  // Convergence: windows of 5 scan periods; the first from which every window has precision
  // >= 99 % and recall within 1 point of the steady state's (the second half's).
  {
    const double w = 5.0 * scenario.period_s;
    const int nw = static_cast<int>(std::ceil(scenario.duration_s / w)) + 1;
    std::vector<std::array<std::int64_t, 3>> win(static_cast<std::size_t>(nw), {0, 0, 0});
    std::array<std::int64_t, 3> steady{0, 0, 0};
    for (const auto& c : scorer.cycles()) {
      auto& x = win[static_cast<std::size_t>(std::min(nw - 1, static_cast<int>(c.time_s / w)))];
      x[0] += c.true_links;
      x[1] += c.false_links;
      x[2] += c.missed_links;
      if (c.time_s >= half) {
        steady[0] += c.true_links;
        steady[2] += c.missed_links;
      }
    }
    auto ratio = [](std::int64_t a, std::int64_t b, double none) {
      return a + b > 0 ? static_cast<double>(a) / static_cast<double>(a + b) : none;
    };
    const double recall_steady = ratio(steady[0], steady[2], 1.0);
    auto good = [&](const std::array<std::int64_t, 3>& x) {
      return ratio(x[0], x[1], 1.0) >= 0.99 && ratio(x[0], x[2], 1.0) >= recall_steady - 0.01;
    };
    int first = nw;
    for (int i = nw - 1; i >= 0 && good(win[static_cast<std::size_t>(i)]); --i) first = i;
    if (first < nw) out.convergence_scans = 5.0 * first;
  }
  // Compensated position error of the detections with the final estimate.
  for (const SimulatedScan& s : scans)
    for (std::size_t i = 0; i < s.reports.size(); ++i) {
      if (s.labels[i] == association::kNoLabel) continue;
      const RadarSite& site = sites[static_cast<std::size_t>(s.radar)];
      const Vec3 comp = compensateReport(*model, out.final_estimate, s.reports[i]);
      out.comp_sq[s.radar] += (commonFromPolar(site, comp) - s.positions[i]).squaredNorm();
    }
  return out;
}

RunResult runOnce(const Scenario& scenario, const MonteCarloOptions& options,
                  const std::shared_ptr<const BiasModel>& model, const VecX& truth,
                  const VecX& noise_sigma, std::uint64_t seed, bool first_run) {
  if (usesAssociation(scenario, options))
    return runAssociated(scenario, options, model, truth, noise_sigma, seed, first_run);
  std::mt19937_64 rng(seed);
  const SimulatedRun data = simulateRun(scenario, *model, rng);
  const auto sites = scenario.sites();
  const int m = static_cast<int>(sites.size());
  pipeline::Pipeline pl(scenarioNetwork(scenario, options), model,
                        pipelineOptions(scenario, options, seed));
  RunResult out;
  const int dim = kBiasDim * m;
  if (options.time_series)
    out.series = MatX::Constant(static_cast<int>(data.scans.size()), dim, kNaN);
  for (std::size_t k = 0; k < data.scans.size(); ++k) {
    for (const pipeline::RadarScan& rs : radarScansOf(data.scans[k])) pl.addRadarScan(rs);
    pl.addReferences(data.scans[k].time_s, data.scans[k].references);
    pl.flush();
    if (!options.time_series) continue;
    const BiasEstimate e = pl.estimate();
    for (int i = 0; i < dim; ++i)
      if (e.observable[i])
        out.series(static_cast<int>(k), i) = (e.mean[i] - truth[i]) / noise_sigma[i];
  }
  const RegistrationEstimator& est = pl.estimator();
  finishRun(est, sites, truth, out);
  out.intake = pl.intake();
  if (pl.options().checks == pipeline::PipelineOptions::Checks::kOn)
    out.consistency = pl.diagnostics().consistency;
  if (const auto* dyn = dynamic_cast<const DynamicEstimator*>(&est))
    out.motion = dyn->consistency();
  // Random accelerations make every run's geometry its own: the bound an efficient estimator
  // reaches over the runs is the mean of the runs' own bounds (as variances).
  if (scenario.randomPaths())
    out.run_bounds = computeBounds(scenario, scenario.truthTracks(data.paths), *model);
  // Position error of raw and compensated reports against truth, per radar.
  out.raw_sq = VecX::Zero(m);
  out.comp_sq = VecX::Zero(m);
  out.reports = Eigen::VectorXi::Zero(m);
  for (std::size_t k = 0; k < data.scans.size(); ++k) {
    const Scan& scan = data.scans[k];
    for (std::size_t i = 0; i < scan.reports.size(); ++i) {
      const Report& rep = scan.reports[i];
      const Vec3& p = data.truth[k].positions[i];
      const RadarSite& s = sites[rep.radar];
      const Vec3 comp = compensateReport(*model, out.final_estimate, rep);
      out.raw_sq[rep.radar] += (commonFromPolar(s, rep.polar) - p).squaredNorm();
      out.comp_sq[rep.radar] += (commonFromPolar(s, comp) - p).squaredNorm();
      ++out.reports[rep.radar];
    }
  }
  return out;
}

}  // namespace

Bounds computeBounds(const Scenario& scenario, const BiasModel& model) {
  return computeBounds(scenario, scenario.truthTracks(), model);
}

Bounds computeBounds(const Scenario& scenario, const std::vector<TruthTrack>& tracks,
                     const BiasModel& model) {
  const auto sites = scenario.sites();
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
  if (runs < 1 || runs > Limits::kMaxRuns)
    throw InputError("runs", "must be in [1, " + std::to_string(Limits::kMaxRuns) + "], got " +
                                 std::to_string(runs));
  if (threads < 0 || threads > Limits::kMaxThreads)
    throw InputError("threads", "must be in [0, " + std::to_string(Limits::kMaxThreads) +
                                    "], got " + std::to_string(threads));
  estimator.validate();
  association.validate();
  tracker.validate();
  if (!(window_s >= 0.0 && std::isfinite(window_s)))
    throw InputError("window_s", "must be a finite number of seconds >= 0 (0: no window), got " +
                                     std::to_string(window_s));
  if (!(gospa_cutoff_m > 0.0))
    throw InputError("gospa_cutoff_m", "must be > 0, got " + std::to_string(gospa_cutoff_m));
  if (process_noise_mps2 &&
      !(*process_noise_mps2 >= 0.0 && *process_noise_mps2 <= Limits::kMaxAccelerationMps2)) {
    std::ostringstream os;
    os << "must be in [0, " << Limits::kMaxAccelerationMps2
       << "] m/s^2 (no aircraft accelerates harder), got " << *process_noise_mps2;
    throw InputError("process_noise", os.str());
  }
  if (!(process_noise_scale >= 0.0 && process_noise_scale <= kMaxProcessNoiseScale)) {
    std::ostringstream os;
    os << "must be in [0, " << kMaxProcessNoiseScale << "], got " << process_noise_scale;
    throw InputError("process_noise_scale", os.str());
  }
  if (estimator_kind == EstimatorKind::kPseudo &&
      (process_noise_mps2 || process_noise_scale != 1.0))
    throw InputError(process_noise_mps2 ? "process_noise" : "process_noise_scale",
                     "only the dynamic and askf estimators use a process noise; the pseudo "
                     "estimator would ignore it");
}

const char* toString(MonteCarloStatus s) {
  switch (s) {
    case MonteCarloStatus::kOk:
      return "ok";
    case MonteCarloStatus::kPartiallyObservable:
      return "partially-observable";
    case MonteCarloStatus::kUnobservable:
      return "unobservable";
    case MonteCarloStatus::kDiverged:
      return "diverged";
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

namespace {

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

}  // namespace

struct MonteCarloStudy::Impl {
  Scenario scenario;
  MonteCarloOptions options;
  std::shared_ptr<const AdditivePolarBias> model = std::make_shared<const AdditivePolarBias>();
  VecX truth, noise_sigma;
  std::uint64_t seed = 0;
  std::vector<RunResult> results;
  std::vector<std::uint8_t> done;  // not vector<bool>: runs in parallel write their own flags
  // Runs done: each counted once, after its result and flag are written (release), so that a
  // thread that reads it (acquire) sees them.
  std::atomic<int> completed{0};
  bool released = false;
  std::optional<Bounds> bounds;
};

MonteCarloStudy::MonteCarloStudy(Scenario scenario, MonteCarloOptions options)
    : impl_(std::make_unique<Impl>()) {
  scenario.validate();
  options.validate();
  const double run_scans = options.runs * scenario.maxScansPerRadar();
  if (run_scans > Limits::kMaxRunScans) {
    std::ostringstream os;
    os << options.runs << " runs x " << scenario.maxScansPerRadar() << " scans = " << run_scans
       << " is over the limit of " << Limits::kMaxRunScans << " run-scans";
    throw InputError("runs", os.str());
  }
  if (scenario.radars.size() < 2)
    throw InputError("radars", "registration needs at least 2 radars, got " +
                                   std::to_string(scenario.radars.size()));
  // Bad combinations fail here, not inside the parallel runs: the pipeline of run 0 is made
  // once with no data.
  (void)pipeline::Pipeline(scenarioNetwork(scenario, options),
                           std::make_shared<const AdditivePolarBias>(),
                           pipelineOptions(scenario, options, 0));
  Impl& s = *impl_;
  s.truth = scenario.trueBias();
  s.noise_sigma = noiseScale(scenario.sites());
  s.seed = options.seed.value_or(scenario.seed);
  s.results.resize(static_cast<std::size_t>(options.runs));
  s.done.assign(static_cast<std::size_t>(options.runs), 0);
  s.scenario = std::move(scenario);
  s.options = std::move(options);
}

MonteCarloStudy::~MonteCarloStudy() = default;
MonteCarloStudy::MonteCarloStudy(MonteCarloStudy&&) noexcept = default;
MonteCarloStudy& MonteCarloStudy::operator=(MonteCarloStudy&&) noexcept = default;

const Scenario& MonteCarloStudy::scenario() const { return impl_->scenario; }
const MonteCarloOptions& MonteCarloStudy::options() const { return impl_->options; }
int MonteCarloStudy::runs() const { return impl_->options.runs; }
std::uint64_t MonteCarloStudy::seed() const { return impl_->seed; }

void MonteCarloStudy::run(int k) {
  Impl& s = *impl_;
  assert(k >= 0 && k < runs() && !s.released);
  RunResult r = runOnce(s.scenario, s.options, s.model, s.truth, s.noise_sigma,
                        runSeed(s.seed, static_cast<std::uint64_t>(k)), k == 0);
  r.final_estimate.covariance = MatX();  // as unpack() gives it (run_result.hpp)
  s.results[static_cast<std::size_t>(k)] = std::move(r);
  if (s.done[static_cast<std::size_t>(k)] == 0) {
    s.done[static_cast<std::size_t>(k)] = 1;
    s.completed.fetch_add(1, std::memory_order_release);
  }
}

int MonteCarloStudy::completed() const { return impl_->completed.load(std::memory_order_acquire); }

void MonteCarloStudy::release() {
  impl_->results = std::vector<RunResult>();
  impl_->released = true;
}

bool MonteCarloStudy::done(int k) const { return impl_->done.at(static_cast<std::size_t>(k)) != 0; }

std::string MonteCarloStudy::pack(const std::vector<int>& ks) const {
  std::string out;
  for (int k : ks) {
    assert(done(k));
    detail::appendRun(out, k, impl_->results[static_cast<std::size_t>(k)]);
  }
  return out;
}

void MonteCarloStudy::unpack(std::string_view bytes) {
  Impl& s = *impl_;
  const detail::RunShape shape{runs(), static_cast<int>(s.scenario.radars.size()),
                               s.options.time_series ? s.scenario.numScans() : 0};
  if (s.released) throw Error("Monte Carlo study: results came after it was reduced");
  for (auto& [k, r] : detail::readRuns(bytes, shape)) {
    s.results[static_cast<std::size_t>(k)] = std::move(r);
    if (s.done[static_cast<std::size_t>(k)] == 0) {
      s.done[static_cast<std::size_t>(k)] = 1;
      s.completed.fetch_add(1, std::memory_order_release);
    }
  }
}

void MonteCarloStudy::computeBounds() {
  if (!impl_->bounds) impl_->bounds = sim::computeBounds(impl_->scenario, *impl_->model);
}

MonteCarloSummary runMonteCarlo(const Scenario& scenario, const MonteCarloOptions& options,
                                const ProgressFn& progress) {
  MonteCarloStudy study(scenario, options);
  std::atomic<int> done{0};
  auto one = [&](int k) {
    study.run(k);
    const int n = ++done;
    if (progress) progress(n, options.runs);
  };
  // Item 0 is the bounds, which depend on the truth only: computed beside the runs (items 1 ..
  // runs), not after them.
  graph::makeExecutor(options.threads)
      ->forRange(static_cast<std::size_t>(options.runs) + 1, 1,
                 [&](std::size_t begin, std::size_t end) {
                   for (std::size_t i = begin; i < end; ++i) {
                     if (i == 0)
                       study.computeBounds();
                     else
                       one(static_cast<int>(i - 1));
                   }
                 });
  return study.summary();
}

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
  const VecX& truth = st.truth;
  const VecX& noise_sigma = st.noise_sigma;
  const std::uint64_t seed = st.seed;

  MonteCarloSummary sum;
  sum.scenario = scenario.name;
  sum.runs = options.runs;
  sum.seed = seed;
  sum.estimator = options.estimator;
  sum.estimator_kind = options.estimator_kind;
  if (options.estimator_kind != EstimatorKind::kPseudo) {
    std::ostringstream pn;
    if (options.process_noise_mps2)
      pn << *options.process_noise_mps2 << " m/s^2 for every target";
    else
      pn << "matched to the scenario's motion x " << options.process_noise_scale;
    sum.process_noise = pn.str();
  }
  sum.motion = reduceMotion(results);
  VecX sum_est = VecX::Zero(dim), sum_sq = VecX::Zero(dim), sum_sig = VecX::Zero(dim);
  Eigen::VectorXi n_obs = Eigen::VectorXi::Zero(dim), n_app = Eigen::VectorXi::Zero(dim);
  VecX raw_sq = VecX::Zero(m), comp_sq = VecX::Zero(m);
  Eigen::VectorXi reports = Eigen::VectorXi::Zero(m);
  double nees_sum = 0.0;
  std::vector<double> conditions;
  conditions.reserve(results.size());
  // The rank over the estimated components: the solver counts the fixed ones as known.
  int fixed = 0;
  for (const RadarSpec& r : scenario.radars)
    for (int k = 0; k < kBiasDim; ++k) fixed += r.estimated(k) ? 0 : 1;
  sum.rank_min = dim - fixed;
  for (const RunResult& r : results) {
    conditions.push_back(r.final_estimate.condition);
    sum.rank_min = std::min(sum.rank_min, std::max(0, r.final_estimate.rank - fixed));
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
  if (usesAssociation(scenario, options))
    sum.association = reduceAssociation(results, scenario, options);
  std::sort(conditions.begin(), conditions.end());
  sum.condition_median = conditions[conditions.size() / 2];
  sum.fusion = pipeline::resolveFusion(options.fusion, scenarioNetwork(scenario, options));
  sum.nees_dof = 0;
  for (const RadarSpec& r : scenario.radars)
    for (int k = 0; k < kBiasDim; ++k) sum.nees_dof += r.estimated(k) ? 1 : 0;
  if (sum.nees_runs > 0) {
    sum.nees_mean = nees_sum / sum.nees_runs;
    sum.nees_interval95 = meanNeesInterval(sum.nees_dof, sum.nees_runs);
  }
  if (results.front().run_bounds) reduceRunBounds(results, bounds);
  for (int r = 0; r < m; ++r) {
    RadarStats rs;
    rs.id = sites[r].id;
    rs.measures = sites[r].measures;
    for (int k = 0; k < kBiasDim; ++k)
      rs.estimated[static_cast<std::size_t>(k)] = scenario.radars[r].estimated(k);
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
  sum.warnings = siteWarnings(sites);
  for (const ComponentReport& c : sum.components)
    if (c.radars.size() == 1)
      sum.warnings.push_back(sites[c.radars[0]].id +
                             " shares no target with any other radar: its biases cannot be "
                             "estimated and are not applied");
  if (options.consistency && sum.fusion != Fusion::kPairwise && options.window_s == 0.0)
    sum.consistency = reduceConsistency(results, options.consistency_alpha, m);
  const int full = sum.final_status_counts[static_cast<std::size_t>(SolveStatus::kObservable)];
  // Partly observable if some estimated component was seen in some run (a fixed one is known).
  bool any_seen = false;
  for (int i = 0; i < dim; ++i)
    any_seen = any_seen || (n_obs[i] > 0 && scenario.radars[i / kBiasDim].estimated(i % kBiasDim));
  const int diverged = sum.final_status_counts[static_cast<std::size_t>(SolveStatus::kDiverged)];
  sum.status = diverged > 0           ? MonteCarloStatus::kDiverged
               : full == options.runs ? MonteCarloStatus::kOk
               : any_seen             ? MonteCarloStatus::kPartiallyObservable
                                      : MonteCarloStatus::kUnobservable;

  if (options.time_series) reduceTimeSeries(results, scenario, dim, sum);
  return sum;
}

}  // namespace radreg::sim
