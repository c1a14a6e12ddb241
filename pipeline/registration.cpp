#include "radreg/pipeline/registration.hpp"

#include <utility>

#include "radreg/association/revolution.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/pipeline/state_io.hpp"

namespace radreg::pipeline {
namespace {

// An error of a saved state, under the option that gave it: `field` is "resume" or
// "prior_from", the message the state's own.
InputError underState(const char* field, const InputError& e) {
  return InputError(field, e.what(), InputError::Verbatim{});
}

}  // namespace

void RegistrationOptions::validate() const {
  pipeline.validate();
  if (resume && prior_from)
    throw InputError("prior_from",
                     "give resume (continue a run) or prior_from (a new run seeded by an old "
                     "estimate), not both");
}

RegistrationOptions::Association parseRegistrationAssociation(const std::string& text) {
  using A = RegistrationOptions::Association;
  if (text.empty()) return A::kAuto;
  if (text == "labels") return A::kLabels;
  if (text == "estimated") return A::kEstimated;
  if (text == "nearest") return A::kNearest;
  throw InputError("association", "must be labels, estimated or nearest, got '" + text + "'");
}

RegistrationOptions registrationOptions(const RegistrationSettings& s) {
  RegistrationOptions o;
  PipelineOptions& p = o.pipeline;
  p.estimator.kind = parseEstimatorKind(s.estimator);
  p.estimator.fusion = parseFusion(s.fusion);
  p.window_s = s.window_s;
  p.time_stamps = association::timeStampsFromString(s.time_stamps, "time_stamps");
  using Checks = PipelineOptions::Checks;
  if (s.checks != "auto" && s.checks != "on" && s.checks != "off")
    throw InputError("checks", "must be auto, on or off, got '" + s.checks + "'");
  p.checks = s.checks == "on" ? Checks::kOn : s.checks == "off" ? Checks::kOff : Checks::kAuto;
  if (s.process_noise) {
    if (p.estimator.kind == EstimatorKind::kPseudo)
      throw InputError("process_noise",
                       "only the dynamic estimator uses a process noise; the pseudo estimator "
                       "would ignore it");
    if (!(*s.process_noise >= 0.0 && *s.process_noise <= kMaxProcessNoiseMps2))
      throw InputError("process_noise", "must be in [0, " +
                                            std::to_string(int(kMaxProcessNoiseMps2)) +
                                            "] m/s^2, got " + std::to_string(*s.process_noise));
  }
  o.association = parseRegistrationAssociation(s.association);
  return o;
}

Network registrationNetwork(const Sites& sites, const RegistrationSettings& s) {
  if (sites.radars.size() < 2)
    throw InputError("sites", "registration needs at least 2 radars, the sites have " +
                                  std::to_string(sites.radars.size()));
  Network net = sites.network();
  net.process_noise = ProcessNoiseOptions{};
  net.process_noise.default_mps2 = s.process_noise.value_or(1.0);
  return net;
}

PipelineOptions resolveOptions(const RegistrationOptions& options, bool labelled, bool together) {
  using A = RegistrationOptions::Association;
  PipelineOptions p = options.pipeline;
  A mode = options.association;
  if (mode == A::kAuto) mode = labelled ? A::kLabels : A::kEstimated;
  if (mode == A::kLabels && !labelled)
    throw InputError("association",
                     "labels needs every report labelled: a target column in a reports CSV, a "
                     "Mode S address (I048/220) on every plot used of an ASTERIX recording; "
                     "use estimated association");
  p.association.mode = mode == A::kLabels    ? association::AssociationMode::kTruth
                       : mode == A::kNearest ? association::AssociationMode::kNearest
                                             : association::AssociationMode::kEstimated;
  // Labels reach the motion-model estimator as they are, whatever the scan times; the
  // pseudo-measurements need the radars' reports at one time.
  p.direct_labels = mode == A::kLabels && (together || p.estimator.kind == EstimatorKind::kDynamic);
  return p;
}

Registration::Registration(Network network, std::shared_ptr<const BiasModel> model,
                           RegistrationOptions options)
    : network_(std::move(network)), model_(std::move(model)), options_(std::move(options)) {
  options_.validate();
  if (options_.prior_from) {
    // The old run's pipeline, restored, says what it knew; the new run starts from that.
    const PipelineState& old = *options_.prior_from;
    PipelineOptions o = options_.pipeline;
    o.estimator.kind = old.kind;
    o.estimator.fusion = old.fusion;
    o.window_s = old.window_s;
    o.direct_labels = old.direct_labels;
    o.association.mode = old.direct_labels ? association::AssociationMode::kTruth
                                           : association::AssociationMode::kEstimated;
    try {
      Pipeline before(network_, model_, o);
      before.restore(old);
      network_.prior = posteriorPrior(before);
    } catch (const InputError& e) {
      throw underState("prior_from", e);
    }
    // The prior holds the sites' priors already: only the references are kept.
    for (RadarPrior& p : network_.priors) {
      RadarPrior kept;
      kept.reference = p.reference;
      p = kept;
    }
  }
  if (options_.resume) {
    try {
      checkStateNetwork(*options_.resume, network_);
    } catch (const InputError& e) {
      throw underState("resume", e);
    }
  }
}

Pipeline& Registration::start(bool labelled, bool together) {
  pipeline_ =
      std::make_unique<Pipeline>(network_, model_, resolveOptions(options_, labelled, together));
  if (options_.resume) {
    try {
      pipeline_->restore(*options_.resume);
    } catch (const InputError& e) {
      throw underState("resume", e);
    }
  }
  return *pipeline_;
}

void Registration::feed(Feed& feed, const std::function<void(const Pipeline&)>& on_time,
                        const std::function<void(const RadarScan&)>& on_scan,
                        const std::function<void(Pipeline&)>& on_batch_complete) {
  if (!pipeline_) throw Error("Registration::feed: start() was not called");
  Pipeline& p = *pipeline_;
  FeedItem item;
  while (feed.next(item)) {
    if (on_batch_complete && p.pendingTime() && item.time_s > *p.pendingTime())
      on_batch_complete(p);
    const double before = p.time();
    if (item.scan) {
      p.addRadarScan(*item.scan);
      if (on_scan) on_scan(*item.scan);
    } else if (item.north) {
      p.addNorthMarker(*item.north, item.time_s);
    } else {
      p.addReferences(item.time_s, std::move(item.references));
    }
    if (on_time && p.time() > before) on_time(p);
  }
}

void Registration::run(Feed& feed, bool together,
                       const std::function<void(const Pipeline&)>& on_time,
                       const std::function<void(const RadarScan&)>& on_scan) {
  start(feed.labelled(), together);
  this->feed(feed, on_time, on_scan);
}

}  // namespace radreg::pipeline
