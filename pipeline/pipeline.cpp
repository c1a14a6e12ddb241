#include "radreg/pipeline/pipeline.hpp"

#include <Eigen/QR>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>
#include <utility>

#include "radreg/engine/compensation.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/engine/prior.hpp"
#include "radreg/graph/graph_fusion.hpp"

namespace radreg::pipeline {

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
  return "?";
}

Fusion parseFusion(const std::string& name) {
  for (Fusion f :
       {Fusion::kAuto, Fusion::kPairwise, Fusion::kExact, Fusion::kGraph, Fusion::kNaive})
    if (name == toString(f)) return f;
  throw InputError("fusion", "must be auto, pairwise, exact, graph or naive, got '" + name + "'");
}

const char* toString(EstimatorKind k) {
  switch (k) {
    case EstimatorKind::kPseudo:
      return "pseudo";
    case EstimatorKind::kDynamic:
      return "dynamic";
    case EstimatorKind::kAskf:
      return "askf";
  }
  return "?";
}

EstimatorKind parseEstimatorKind(const std::string& name) {
  if (name == "pseudo") return EstimatorKind::kPseudo;
  if (name == "dynamic") return EstimatorKind::kDynamic;
  if (name == "askf") return EstimatorKind::kAskf;
  throw InputError("estimator", "must be pseudo, dynamic or askf, got '" + name + "'");
}

namespace {

// The priors' combined mean: where their information is, the minimiser of their cost; zero
// where they say nothing.
VecX priorMean(const Network& n) {
  const int dim = kBiasDim * static_cast<int>(n.sites.size());
  const BiasInformation p = priorTerm(n.priors, n.prior, dim);
  const Eigen::CompleteOrthogonalDecomposition<MatX> cod(p.Y);
  VecX mean = cod.solve(p.y);
  return mean.allFinite() ? mean : VecX::Zero(dim);
}

}  // namespace

bool Network::hasGauge() const {
  if (has_references || !prior.empty()) return true;
  for (const RadarPrior& p : priors) {
    if (p.reference || p.sigma) return true;
    for (int k = 0; k < kPolarDim; ++k)  // an offset known to be zero (a gain fixes no frame)
      if (!p.estimate[static_cast<std::size_t>(k)]) return true;
  }
  return false;
}

void Network::validate() const {
  validateSites(sites);
  validatePriors(priors, sites.size(), &sites);
  prior.validate(kBiasDim * static_cast<int>(sites.size()));
  process_noise.validate();
}

void EstimatorChoice::validate() const {
  pseudo.validate();
  if (threads < 0 || threads > 1024)
    throw InputError("estimator.threads", "must be in [0, 1024] (0: the caller's arena), got " +
                                              std::to_string(threads));
}

void PipelineOptions::validate() const {
  estimator.validate();
  if (!(window_s >= 0.0 && std::isfinite(window_s))) {
    std::ostringstream os;
    os << "must be a finite number of seconds >= 0 (0: no window), got " << window_s;
    throw InputError("window_s", os.str());
  }
  association.validate();
  tracker.validate();
  revolution.validate();
  tracked_residuals.validate();
  check_options.validate();
  if (estimator.kind == EstimatorKind::kAskf && !direct_labels)
    throw InputError("estimator",
                     "askf needs the radars' own reports with labels (--association truth, or "
                     "labels); use dynamic, which also takes the front end's labels");
  if (direct_labels && association.mode != association::AssociationMode::kTruth)
    throw InputError("direct_labels",
                     std::string("needs the labels as the association (truth), got ") +
                         association::toString(association.mode));
}

// The pairwise estimator takes two radars and nothing known beforehand, with the default
// components (it has no priors, so no estimate list either).
bool pairwiseFits(const Network& network) {
  if (network.sites.size() != 2 || network.hasGauge()) return false;
  for (const RadarPrior& p : network.priors)
    if (p.estimate != RadarPrior{}.estimate) return false;
  return true;
}

Fusion resolveFusion(Fusion fusion, const Network& network) {
  if (fusion != Fusion::kAuto) return fusion;
  return pairwiseFits(network) ? Fusion::kPairwise : Fusion::kGraph;
}

std::unique_ptr<RegistrationEstimator> makeEstimator(const Network& network,
                                                     const std::shared_ptr<const BiasModel>& model,
                                                     const EstimatorChoice& choice) {
  const PairwiseOptions& po = choice.pseudo;
  // A time offset moves a target along its velocity (eq. 4c): only the dynamic estimator
  // carries the velocities.
  if (choice.kind != EstimatorKind::kDynamic)
    for (std::size_t r = 0; r < network.priors.size(); ++r)
      if (network.priors[r].estimate[kTimeOffset] && !network.priors[r].reference)
        throw InputError("radars[" + std::to_string(r) + "].estimate",
                         std::string("lists time_offset_s, which needs the targets' velocity: "
                                     "use the dynamic estimator (--estimator dynamic), got ") +
                             toString(choice.kind));
  if (choice.kind == EstimatorKind::kDynamic && !network.earth_centre_m)
    for (std::size_t r = 0; r < network.sites.size(); ++r)
      if (!network.sites[r].datum.flat())
        // Without the centre the targets would fly straight lines in the tangent frame, not
        // level over the earth: elevation biases come out about 0.1 deg off at 200 km.
        throw InputError("earth_centre_m",
                         "radar " + network.sites[r].id +
                             " stands on the WGS-84 ellipsoid (its height datum): the motion "
                             "model needs the frame's earth centre (GeodeticFrame::earthCentre())");
  if (choice.kind == EstimatorKind::kDynamic) {
    DynamicOptions d = choice.dynamic;
    d.process_noise = network.process_noise;
    d.observability = po.observability;
    d.priors = network.priors;
    d.prior = network.prior;
    d.earth_centre_m = network.earth_centre_m;
    return std::make_unique<DynamicEstimator>(network.sites, model, d);
  }
  if (choice.kind == EstimatorKind::kAskf) {
    AskfOptions a = choice.askf;
    a.process_noise = network.process_noise;
    a.observability = po.observability;
    a.priors = network.priors;
    if (!network.prior.empty())
      throw InputError("prior", "the ASKF takes per-radar zero-mean priors only");
    return std::make_unique<AskfEstimator>(network.sites, model, a);
  }
  const Fusion fusion = resolveFusion(choice.fusion, network);
  if (fusion == Fusion::kPairwise) {
    if (network.sites.size() != 2)
      throw InputError("fusion", "pairwise registers exactly 2 radars, the network has " +
                                     std::to_string(network.sites.size()) +
                                     "; use exact, graph or naive");
    if (!pairwiseFits(network))
      throw InputError("fusion",
                       "pairwise does not use priors, reference radars, cooperative targets "
                       "or estimate lists other than the default; use exact, graph or naive");
    return std::make_unique<PairwiseEstimator>(network.sites,
                                               std::pair<RadarIndex, RadarIndex>{0, 1}, model, po);
  }
  std::shared_ptr<const ScanFusion> f;
  if (fusion == Fusion::kExact) f = std::make_shared<const ExactFusion>();
  if (fusion == Fusion::kGraph)
    f = std::make_shared<const graph::GraphFusion>(graph::makeExecutor(choice.threads));
  if (fusion == Fusion::kNaive) f = std::make_shared<const NaivePairsFusion>();
  NetworkOptions no;
  no.jacobian = po.jacobian;
  no.relinearize = po.relinearize;
  no.max_iterations = po.max_iterations;
  no.iteration_step = po.iteration_step;
  no.observability = po.observability;
  no.residuals = po.residuals;
  no.priors = network.priors;
  no.prior = network.prior;
  return std::make_unique<NetworkEstimator>(network.sites, model, f, no);
}

Pipeline::Pipeline(Network network, std::shared_ptr<const BiasModel> model, PipelineOptions options)
    : network_(std::move(network)),
      model_(std::move(model)),
      options_(std::move(options)),
      pending_time_(-std::numeric_limits<double>::infinity()),
      last_time_(-std::numeric_limits<double>::infinity()) {
  if (!model_) throw InputError("model", "a bias model is required");
  track_labels_ = std::make_shared<association::TrackLabels>();
  network_.validate();
  options_.validate();
  // The tracked path's reports are the local tracks', correlated in time: eq. 33d's test.
  if (!options_.direct_labels) options_.estimator.pseudo.residuals = options_.tracked_residuals;
  const std::size_t m = network_.sites.size();
  if (!options_.first_track_id.empty() && options_.first_track_id.size() != m)
    throw InputError("first_track_id", "must have one entry per radar (" + std::to_string(m) +
                                           "), got " +
                                           std::to_string(options_.first_track_id.size()));
  fusion_ = options_.estimator.kind == EstimatorKind::kPseudo
                ? resolveFusion(options_.estimator.fusion, network_)
                : Fusion::kAuto;
  if (!options_.direct_labels && !network_.process_noise.per_target.empty()) {
    // Per-target profiles are keyed by the reports' labels; the front end's aircraft labels
    // are others, so every target is assumed to move as the most agile profile does.
    ProcessNoiseOptions& p = network_.process_noise;
    for (const auto& [label, profile] : p.per_target) {
      p.default_mps2 = std::max(p.default_mps2, profile.base_mps2);
      for (const NoiseWindow& w : profile.windows)
        p.default_mps2 = std::max(p.default_mps2, w.sigma_mps2);
    }
    p.per_target.clear();
  }
  estimator_ = makeEstimator(network_, model_, options_.estimator);
  if (!options_.direct_labels) {
    // The joint loop starts from the priors' mean, unless told otherwise.
    if (options_.association.prior_mean.size() == 0 &&
        hasGeneralPrior(network_.priors, network_.prior))
      options_.association.prior_mean = priorMean(network_);
    front_end_ = std::make_unique<association::AssociationFrontEnd>(
        network_.sites, model_, options_.association, track_labels_);
    for (std::size_t r = 0; r < m; ++r) {
      trackers_.emplace_back(
          network_.sites[r], options_.tracker,
          options_.first_track_id.empty() ? 1000 * (r + 1) : options_.first_track_id[r]);
      splitters_.emplace_back(options_.revolution, options_.time_stamps);
    }
  }
  // The network checks compare pairwise estimates, which have no atmosphere block: with one,
  // every edge of 2-D radars fails them (their pair sees the atmosphere's error). Not run then.
  const bool checks =
      atmosphereIndex(network_.sites) < 0 &&
      (options_.checks == PipelineOptions::Checks::kOn ||
       (options_.checks == PipelineOptions::Checks::kAuto && m >= 3 && options_.window_s == 0.0));
  if (checks) {
    graph::ConsistencyOptions c = options_.check_options;
    if (!options_.direct_labels) {
      c.variance_factor =
          std::max(c.variance_factor, std::isfinite(options_.tracked_residuals.max_variance_factor)
                                          ? options_.tracked_residuals.max_variance_factor
                                          : 1.0);
      c.fit = options_.tracked_residuals;
    }
    monitor_ = std::make_unique<graph::EdgeMonitor>(network_.sites, model_, c);
  }
}

void Pipeline::monitor(const Scan& scan) {
  if (monitor_) monitor_->addScan(scan, estimator_->biasLinearization());
}

NetworkDiagnostics Pipeline::diagnostics() const {
  NetworkDiagnostics d;
  if (!monitor_) return d;
  d.enabled = true;
  const BiasEstimate e = estimator_->estimate();
  const int dim = kBiasDim * static_cast<int>(network_.sites.size());
  // Leaving a radar out needs the network estimator's work units.
  const NetworkEstimator* net =
      options_.estimator.kind == EstimatorKind::kPseudo && fusion_ != Fusion::kPairwise
          ? static_cast<const NetworkEstimator*>(estimator_.get())
          : nullptr;
  const std::vector<bool> unestimated = unestimatedMask(network_.priors, dim);
  d.consistency = monitor_->check(e, unestimated, net);
  d.component_of = connectedComponents(monitor_->graph(), &d.components);
  d.edges = monitor_->edges();
  d.component_observable.assign(static_cast<std::size_t>(d.components), true);
  for (std::size_t r = 0; r < network_.sites.size(); ++r)
    for (int k = 0; k < kBiasDim; ++k) {
      const auto i = static_cast<std::size_t>(biasOffset(static_cast<RadarIndex>(r)) + k);
      if (!unestimated[i] && !e.observable[i])
        d.component_observable[static_cast<std::size_t>(d.component_of[r])] = false;
    }
  if (d.consistency.alarm) {
    std::set<RadarIndex> out(d.consistency.suspects.begin(), d.consistency.suspects.end());
    if (out.empty())
      for (const graph::EdgeTest& t : d.consistency.tests) {
        if (!t.alarm) continue;
        out.insert(t.a);
        out.insert(t.b);
        out.insert(t.cycle.begin(), t.cycle.end());
      }
    d.withheld.assign(out.begin(), out.end());
  }
  return d;
}

BiasEstimate Pipeline::withheld(BiasEstimate estimate, const NetworkDiagnostics& diagnostics) {
  for (RadarIndex r : diagnostics.withheld)
    for (int k = 0; k < kBiasDim; ++k) {
      const auto i = static_cast<std::size_t>(biasOffset(r) + k);
      if (i < estimate.applied.size()) estimate.applied[i] = false;
    }
  return estimate;
}

void Pipeline::addRadarScan(const RadarScan& scan) {
  counts_.received += static_cast<std::int64_t>(scan.reports.size());
  if (!scan.labels.empty() && scan.labels.size() != scan.reports.size())
    throw InputError("labels", "a scan of radar " + std::to_string(scan.radar) + " has " +
                                   std::to_string(scan.reports.size()) + " reports and " +
                                   std::to_string(scan.labels.size()) + " labels");
  if (scan.radar < 0 || static_cast<std::size_t>(scan.radar) >= network_.sites.size())
    throw InputError("radar", "radar index " + std::to_string(scan.radar) +
                                  " is outside the network (" +
                                  std::to_string(network_.sites.size()) + " radars)");
  if (!std::isfinite(scan.time_s)) {
    std::ostringstream os;
    os << "must be finite, got " << scan.time_s;
    throw InputError("time_s", os.str());
  }
  if (scan.time_s <= last_time_ || scan.time_s < pending_time_) {
    counts_.rejected_out_of_order += static_cast<std::int64_t>(scan.reports.size());
    return;
  }
  if (scan.time_s > pending_time_) flush();
  pending_time_ = scan.time_s;
  pending_batch_ = true;
  // A value no radar can have measured is counted and dropped here, before it can move a
  // track or an estimate (docs/model.md sec. 21).
  const RadarSite& site = network_.sites[static_cast<std::size_t>(scan.radar)];
  bool all_plausible = true;
  for (const Report& r : scan.reports)
    all_plausible = all_plausible && plausiblePolar(site, r.polar);
  if (!all_plausible) {
    RadarScan kept;
    kept.time_s = scan.time_s;
    kept.radar = scan.radar;
    for (std::size_t i = 0; i < scan.reports.size(); ++i) {
      if (!plausiblePolar(site, scan.reports[i].polar)) {
        ++counts_.rejected_implausible;
        continue;
      }
      kept.reports.push_back(scan.reports[i]);
      if (!scan.labels.empty()) kept.labels.push_back(scan.labels[i]);
    }
    addPlausible(kept);
    return;
  }
  addPlausible(scan);
}

void Pipeline::addPlausible(const RadarScan& scan) {
  // A radar's reports of one time are one scan, however they arrive; a part without labels
  // has unknown ones.
  for (RadarScan& p : pending_) {
    if (p.radar != scan.radar) continue;
    const bool labels = !p.labels.empty() || !scan.labels.empty();
    if (labels) p.labels.resize(p.reports.size(), association::kNoLabel);
    p.reports.insert(p.reports.end(), scan.reports.begin(), scan.reports.end());
    if (labels) {
      p.labels.insert(p.labels.end(), scan.labels.begin(), scan.labels.end());
      p.labels.resize(p.reports.size(), association::kNoLabel);
    }
    return;
  }
  pending_.push_back(scan);
}

void Pipeline::addReferences(double time_s, std::vector<ReferenceReport> references) {
  if (!std::isfinite(time_s)) {
    std::ostringstream os;
    os << "must be finite, got " << time_s;
    throw InputError("time_s", os.str());
  }
  if (time_s <= last_time_ || time_s < pending_time_) {
    counts_.rejected_out_of_order_references += static_cast<std::int64_t>(references.size());
    return;
  }
  if (time_s > pending_time_) flush();
  pending_time_ = time_s;
  pending_batch_ = true;  // a scan at this time, even without reports, reaches the estimator
  for (ReferenceReport& r : references) pending_references_.push_back(std::move(r));
}

void Pipeline::addNorthMarker(RadarIndex radar, double time_s) {
  ++counts_.north_markers;
  if (radar < 0 || static_cast<std::size_t>(radar) >= network_.sites.size())
    throw InputError("radar", "radar index " + std::to_string(radar) + " is outside the network (" +
                                  std::to_string(network_.sites.size()) + " radars)");
  if (!std::isfinite(time_s)) {
    std::ostringstream os;
    os << "must be finite, got " << time_s;
    throw InputError("time_s", os.str());
  }
  if (time_s <= last_time_ || time_s < pending_time_) {
    ++counts_.rejected_out_of_order_markers;
    return;
  }
  if (time_s > pending_time_) flush();
  pending_time_ = time_s;
  pending_batch_ = true;
  pending_north_.push_back(radar);
}

void Pipeline::flush() {
  if (!pending_batch_) return;
  process();
  pending_.clear();
  pending_references_.clear();
  pending_north_.clear();
  pending_batch_ = false;
  last_time_ = pending_time_;
}

void Pipeline::finish() {
  flush();
  if (front_end_) finishTracked();
}

void Pipeline::process() {
  const double t = pending_time_;
  if (options_.direct_labels) {
    // The reports of this time in arrival order, labelled: one Scan, grouped by the estimator.
    Scan scan;
    scan.time_s = t;
    for (const RadarScan& s : pending_) {
      for (std::size_t i = 0; i < s.reports.size(); ++i) {
        Report r = s.reports[i];
        r.radar = s.radar;
        if (!s.labels.empty()) r.target = s.labels[i];
        scan.reports.push_back(r);
      }
      counts_.direct += static_cast<std::int64_t>(s.reports.size());
    }
    scan.references = pending_references_;
    feed(scan);
    monitor(scan);
    return;
  }
  processTracked(t);
}

void Pipeline::feed(const Scan& scan) {
  const double w = options_.window_s;
  if (w > 0.0) {
    if (!started_) {
      started_ = true;
      started_s_ = scan.time_s;
    }
    if (younger_ && scan.time_s - started_s_ >= w) {
      // The older estimator's data reach the window: the younger, with half of it, takes over.
      intake_replaced_ += intake_before_younger_;
      estimator_ = std::move(younger_);
      started_s_ = younger_started_s_;
      ++counts_.window_replacements;
    }
    if (!younger_ && scan.time_s - started_s_ >= 0.5 * w) {
      younger_ = makeEstimator(network_, model_, options_.estimator);
      younger_started_s_ = scan.time_s;
      intake_before_younger_ = estimator_->intake();
    }
  }
  estimator_->addScan(scan);
  if (younger_) younger_->addScan(scan);
}

IntakeCounts Pipeline::intake() const {
  // Each report once: the replaced estimators' share before their successor started, then the
  // current one's.
  IntakeCounts c = intake_replaced_;
  c += estimator_->intake();
  return c;
}

Vec3 Pipeline::compensate(const Report& report, const BiasEstimate& estimate) const {
  return compensateReport(*model_, estimate, report);
}

}  // namespace radreg::pipeline
