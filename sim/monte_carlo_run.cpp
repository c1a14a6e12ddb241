// One Monte Carlo run: a scenario simulated and registered through the pipeline, on the direct
// path (labelled target-scans) or the tracked one (local trackers and the association front
// end), and what the summary needs of it.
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
    RadarPairAdjacency g(static_cast<std::size_t>(m));
    for (int a = 0; a < m; ++a)
      for (int b = a + 1; b < m; ++b)
        if (info.Y.block<kBiasDim, kBiasDim>(biasOffset(a), biasOffset(b)).cwiseAbs().maxCoeff() >
            0.0) {
          addPair(g, a, b);
          out.edges.push_back({a, b, 0, 0.0});
        }
    out.component_of = connectedComponents(g, &out.components);
  }
}

// The fused pictures at time `tp` with and without the bias estimate against the targets some
// radar covers: GOSPA, duplicated aircraft and, with `keep`, the picture itself.
void scorePicture(const Scenario& scenario, const std::vector<TargetPath>& paths,
                  const pipeline::Pipeline& pl, double tp, double cutoff_m, bool keep,
                  RunResult& out) {
  const association::AssociationFrontEnd& fe = *pl.frontEnd();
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
  out.gospa_after += gospa(pa, truths, cutoff_m);
  out.gospa_before += gospa(pb, truths, cutoff_m);
  out.dup_after += duplicates(after, pl.trackLabels());
  out.dup_before += duplicates(before, pl.trackLabels());
  ++out.pictures;
  if (!keep) return;
  for (const auto& f : after)
    out.picture.push_back({tp, f.position.x(), f.position.y(), f.position.z(),
                           static_cast<double>(f.members.size())});
  for (const auto& f : before)
    out.picture_before.push_back({tp, f.position.x(), f.position.y(), f.position.z(),
                                  static_cast<double>(f.members.size())});
}

// Convergence: windows of 5 scan periods; the scans from which every window has precision
// >= 99 % and recall within 1 point of the steady state's (the second half's), or NaN.
double convergenceScans(const AssociationScorer& scorer, const Scenario& scenario) {
  const double half = 0.5 * scenario.duration_s;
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
  return first < nw ? 5.0 * first : kNaN;
}

// The squared position errors of the detections (raw, or compensated with `estimate`) per radar.
void addPositionErrors(const std::vector<RadarSite>& sites, const SimulatedScan& s,
                       const BiasModel* model, const BiasEstimate* estimate, VecX& sq,
                       Eigen::VectorXi* count) {
  for (std::size_t i = 0; i < s.reports.size(); ++i) {
    if (s.labels[i] == association::kNoLabel) continue;
    const RadarSite& site = sites[static_cast<std::size_t>(s.radar)];
    const Vec3 polar =
        estimate ? compensateReport(*model, *estimate, s.reports[i]) : s.reports[i].polar;
    sq[s.radar] += (commonFromPolar(site, polar) - s.positions[i]).squaredNorm();
    if (count) ++(*count)[s.radar];
  }
}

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
      if (tp >= half)
        scorePicture(scenario, paths, pl, tp, options.gospa_cutoff_m, keep_picture, out);
      ++next_picture;
    }
  };
  for (std::size_t k = 0; k < scans.size();) {
    const double t = scans[k].time_s;
    pictures_until(t - 1e-9);
    for (; k < scans.size() && scans[k].time_s == t; ++k) {
      pl.addRadarScan(scans[k]);
      addPositionErrors(sites, scans[k], nullptr, nullptr, out.raw_sq, &out.reports);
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
  out.convergence_scans = convergenceScans(scorer, scenario);
  // Compensated position error of the detections with the final estimate (the flight levels
  // read in the atmosphere it found).
  const auto found = sitesInEstimatedAtmosphere(sites, out.final_estimate);
  for (const SimulatedScan& s : scans)
    addPositionErrors(found, s, model.get(), &out.final_estimate, out.comp_sq, nullptr);
  return out;
}

}  // namespace

namespace detail {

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
  // Position error of raw and compensated reports against truth, per radar (compensated: the
  // flight levels read in the atmosphere the estimate found).
  const auto found = sitesInEstimatedAtmosphere(sites, out.final_estimate);
  out.raw_sq = VecX::Zero(m);
  out.comp_sq = VecX::Zero(m);
  out.reports = Eigen::VectorXi::Zero(m);
  for (std::size_t k = 0; k < data.scans.size(); ++k) {
    const Scan& scan = data.scans[k];
    for (std::size_t i = 0; i < scan.reports.size(); ++i) {
      const Report& rep = scan.reports[i];
      const Vec3& p = data.truth[k].positions[i];
      const Vec3 comp = compensateReport(*model, out.final_estimate, rep);
      out.raw_sq[rep.radar] += (commonFromPolar(sites[rep.radar], rep.polar) - p).squaredNorm();
      out.comp_sq[rep.radar] += (commonFromPolar(found[rep.radar], comp) - p).squaredNorm();
      ++out.reports[rep.radar];
    }
  }
  return out;
}

}  // namespace detail
}  // namespace radreg::sim
