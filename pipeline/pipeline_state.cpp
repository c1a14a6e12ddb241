// A pipeline's state as plain data (PipelineState): what it has learnt, saved, and checked
// against the network and options before it is restored.
#include "radreg/pipeline/pipeline.hpp"

#include <algorithm>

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

namespace {

// `s` into `e`, every refusal named under `field` ("state.estimator.units[0].radars").
void restoreEstimator(RegistrationEstimator& e, const StateNode& s, const std::string& field) {
  const StateNode* type = s.find("type");
  if (type && type->isString() && type->stringValue() != e.stateKind())
    throw InputError(field + ".type", "holds a " + type->stringValue() +
                                          " estimator's state, this pipeline runs a " +
                                          e.stateKind());
  try {
    e.restoreState(StateReader(s, ""));
  } catch (const InputError& err) {
    if (err.field().empty()) throw InputError(field, err.what());
    throw InputError(field + "." + err.field(), field + "." + err.what(), InputError::Verbatim{});
  }
}

}  // namespace

void checkStateNetwork(const PipelineState& s, const Network& network) {
  if (s.sites.size() != network.sites.size())
    throw InputError("state.sites", "the state has " + std::to_string(s.sites.size()) +
                                        " radars, the network " +
                                        std::to_string(network.sites.size()));
  for (std::size_t r = 0; r < s.sites.size(); ++r) {
    const RadarSite &a = s.sites[r], &b = network.sites[r];
    const std::string f = "state.sites[" + std::to_string(r) + "]";
    if (a.id != b.id)
      throw InputError(f + ".id", "the state was made with radar '" + a.id +
                                      "' here, the network has '" + b.id + "'");
    if (a.position != b.position || a.sigma != b.sigma || a.axes != b.axes ||
        a.measures != b.measures || a.refraction_k != b.refraction_k ||
        a.datum.site_height_m != b.datum.site_height_m ||
        a.datum.meridian_radius_m != b.datum.meridian_radius_m ||
        a.datum.normal_radius_m != b.datum.normal_radius_m)
      throw InputError(f, "radar '" + a.id +
                              "': the state was made with another position, axes, sigma, "
                              "measures, refraction or height datum than the network gives");
  }
}

PipelineState Pipeline::state() {
  flush();
  PipelineState s;
  s.sites = network_.sites;
  s.kind = options_.estimator.kind;
  s.fusion = fusion_;
  s.window_s = options_.window_s;
  s.direct_labels = options_.direct_labels;
  s.estimator = estimator_->saveState();
  if (younger_) s.younger = younger_->saveState();
  s.started = started_;
  s.started_s = started_s_;
  s.younger_started_s = younger_started_s_;
  s.intake_before_younger = intake_before_younger_;
  s.intake_replaced = intake_replaced_;
  for (const auto& t : trackers_) s.trackers.push_back(t.state());
  if (front_end_) s.front_end = front_end_->state();
  s.track_labels = track_labels_->entries();
  for (const auto& sp : splitters_) s.revolutions.push_back(sp.state());
  s.held_plots = held_plots_;
  s.counts = counts_;
  s.last_time_s = last_time_;
  if (monitor_) s.monitor = monitor_->state();
  return s;
}

namespace {

// The state's options against the pipeline's: the same estimator, fusion, window and path.
void checkStateOptions(const PipelineState& s, const PipelineOptions& options, Fusion fusion) {
  if (s.kind != options.estimator.kind)
    throw InputError("state.estimator", std::string("the state is of the ") + toString(s.kind) +
                                            " estimator, the options ask for " +
                                            toString(options.estimator.kind));
  if (s.fusion != fusion)
    throw InputError("state.fusion", std::string("the state was made with fusion ") +
                                         toString(s.fusion) + ", this pipeline uses " +
                                         toString(fusion));
  if (s.window_s != options.window_s) {
    std::ostringstream os;
    os << "the state was made with a window of " << s.window_s << " s, the options give "
       << options.window_s << " s";
    throw InputError("state.window_s", os.str());
  }
  if (s.direct_labels != options.direct_labels)
    throw InputError("state.direct_labels", std::string("the state was made on the ") +
                                                (s.direct_labels ? "direct" : "tracked") +
                                                " path, this pipeline runs the " +
                                                (options.direct_labels ? "direct" : "tracked") +
                                                " path");
  if (s.younger && !(options.window_s > 0.0))
    throw InputError("state.younger", "a younger estimator needs a window");
}

// The state's own numbers: times finite, counts >= 0 and consistent.
void checkStateCounts(const PipelineState& s) {
  if (!std::isfinite(s.last_time_s) && !(s.last_time_s < 0.0))
    throw InputError("state.last_time_s", "must be finite (or -inf before the first batch)");
  for (const double t : {s.started_s, s.younger_started_s})
    if (!std::isfinite(t)) throw InputError("state.started_s", "must be finite");
  s.intake_before_younger.validate("state.intake_before_younger");
  s.intake_replaced.validate("state.intake_replaced");
  const PipelineCounts& c = s.counts;
  const std::pair<const char*, std::int64_t> counts[] = {
      {"received", c.received},
      {"rejected_out_of_order", c.rejected_out_of_order},
      {"rejected_out_of_order_references", c.rejected_out_of_order_references},
      {"rejected_implausible", c.rejected_implausible},
      {"untracked", c.untracked},
      {"tracked", c.tracked},
      {"direct", c.direct},
      {"restarts", c.restarts},
      {"window_replacements", c.window_replacements},
      {"references_not_used", c.references_not_used}};
  for (const auto& [name, value] : counts)
    if (value < 0)
      throw InputError(std::string("state.counts.") + name,
                       "must be >= 0, got " + std::to_string(value));
  if (c.rejected_out_of_order + c.rejected_implausible + c.untracked + c.tracked + c.direct >
      c.received)
    throw InputError("state.counts.received",
                     "is less than the reports it counts as used or rejected (" +
                         std::to_string(c.received) + ")");
}

}  // namespace

void Pipeline::restoreTrackedPath(const PipelineState& s,
                                  std::vector<association::LocalTracker>& trackers,
                                  std::vector<association::RevolutionSplitter>& splitters,
                                  std::unique_ptr<association::AssociationFrontEnd>& front_end,
                                  association::TrackLabels& labels) const {
  if (!front_end_) {
    if (s.front_end || !s.trackers.empty() || !s.track_labels.empty() || !s.revolutions.empty() ||
        !s.held_plots.empty())
      throw InputError("state.front_end", "the direct path has no trackers or front end");
    return;
  }
  if (!s.front_end || s.trackers.size() != trackers.size())
    throw InputError("state.trackers",
                     "the tracked path needs one tracker per radar and the "
                     "front end's state");
  std::string field = "front_end";
  try {
    for (std::size_t r = 0; r < trackers.size(); ++r) {
      field = "trackers[" + std::to_string(r) + "]";
      trackers[r].restore(s.trackers[r]);
    }
    field = "front_end";
    front_end = std::make_unique<association::AssociationFrontEnd>(
        network_.sites, model_, options_.association, track_labels_);
    front_end->restore(*s.front_end);
    field = "revolutions";
    // States written before revolutions were kept have none: every revolution starts afresh.
    if (!s.revolutions.empty() && s.revolutions.size() != splitters.size())
      throw InputError("size", "must have one entry per radar (" +
                                   std::to_string(splitters.size()) + "), got " +
                                   std::to_string(s.revolutions.size()));
    for (std::size_t r = 0; r < s.revolutions.size(); ++r) {
      field = "revolutions[" + std::to_string(r) + "]";
      splitters[r].restore(s.revolutions[r]);
    }
    field = "held_plots";
    for (const auto& [t, p] : s.held_plots)
      if (!std::isfinite(t) || p.radar < 0 ||
          static_cast<std::size_t>(p.radar) >= network_.sites.size())
        throw InputError("time_s", "a held plot needs a finite time and a radar of the network");
    field = "track_labels";
    labels.restore(s.track_labels);
    for (const auto& [k, l] : s.track_labels)
      if (!front_end->hasTrack(k.first, k.second))
        throw InputError("track_labels", "radar " + std::to_string(k.first) + "'s track " +
                                             std::to_string(k.second) + " is not a live track");
  } catch (const InputError& e) {
    throw InputError("state." + field + "." + e.field(), "state." + field + "." + e.what(),
                     InputError::Verbatim{});
  }
}

void Pipeline::restore(const PipelineState& s) {
  if (pending_batch_ || std::isfinite(last_time_))
    throw InputError("state", "can only be restored into a pipeline that has processed nothing");
  checkStateNetwork(s, network_);
  checkStateOptions(s, options_, fusion_);
  checkStateCounts(s);
  // Everything is restored into new objects first, so that a bad state changes nothing.
  auto est = makeEstimator(network_, model_, options_.estimator);
  restoreEstimator(*est, s.estimator, "state.estimator");
  std::unique_ptr<RegistrationEstimator> younger;
  if (s.younger) {
    younger = makeEstimator(network_, model_, options_.estimator);
    restoreEstimator(*younger, *s.younger, "state.younger");
  }
  std::vector<association::LocalTracker> trackers = trackers_;
  std::vector<association::RevolutionSplitter> splitters = splitters_;
  std::unique_ptr<association::AssociationFrontEnd> front_end;
  association::TrackLabels labels;
  restoreTrackedPath(s, trackers, splitters, front_end, labels);
  std::unique_ptr<graph::EdgeMonitor> monitor;
  if (monitor_ && s.monitor) {
    monitor = std::make_unique<graph::EdgeMonitor>(*monitor_);
    monitor->restore(*s.monitor);
  }
  trackers_ = std::move(trackers);
  splitters_ = std::move(splitters);
  held_plots_ = s.held_plots;  // in time order, as the pipeline keeps them
  std::stable_sort(held_plots_.begin(), held_plots_.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  *track_labels_ = std::move(labels);
  if (front_end) front_end_ = std::move(front_end);
  if (monitor) monitor_ = std::move(monitor);
  estimator_ = std::move(est);
  younger_ = std::move(younger);
  started_ = s.started;
  started_s_ = s.started_s;
  younger_started_s_ = s.younger_started_s;
  intake_before_younger_ = s.intake_before_younger;
  intake_replaced_ = s.intake_replaced;
  counts_ = s.counts;
  last_time_ = s.last_time_s;
  pending_time_ = s.last_time_s;
}

}  // namespace radreg::pipeline
