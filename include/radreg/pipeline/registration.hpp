// A registration run over a feed: what `radreg register` does, as a library call. It decides
// the association from what the reports carry, makes the pipeline (resumed from a saved state,
// or seeded by a saved estimate), feeds every item in time order and says when the pipeline's
// time has moved on (for a live display or a time series).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "radreg/pipeline/feed.hpp"
#include "radreg/pipeline/pipeline.hpp"
#include "radreg/pipeline/sites.hpp"

namespace radreg::pipeline {

struct RegistrationOptions {
  /// The estimator, fusion, window and checks. Its association and direct_labels are decided
  /// by `association` and the data (RegistrationOptions::resolve).
  PipelineOptions pipeline;
  /// Who decides which reports are the same aircraft: kAuto (default) the labels when the
  /// reports carry them, else estimated association; kLabels the labels (an error without
  /// them); kEstimated and kNearest the front end's modes, labels or not.
  enum class Association { kAuto, kLabels, kEstimated, kNearest };
  Association association = Association::kAuto;
  /// Continue a run from its saved state (Pipeline::state); checked against the network
  /// before any report is read (Registration's constructor).
  std::optional<PipelineState> resume;
  /// Start a new run from a saved run's knowledge: its information and mean become the
  /// network's prior (posteriorPrior), in place of the sites' per-radar priors.
  std::optional<PipelineState> prior_from;
  /// Throws InputError naming the bad option: resume and prior_from both given, or a bad
  /// pipeline option.
  void validate() const;
};
/// Parses "labels", "estimated" or "nearest" (empty: kAuto); throws InputError otherwise.
RegistrationOptions::Association parseRegistrationAssociation(const std::string& text);

/// The pipeline's options for data that are `labelled` (or not) and whose radars scan
/// `together` (all at the same times, as scansTogether says): labels reach the estimator
/// directly when the radars scan together, or when the motion model takes them (it takes
/// reports at any times); otherwise they label the local tracks. Throws InputError
/// ("association") for kLabels without labels.
PipelineOptions resolveOptions(const RegistrationOptions& options, bool labelled, bool together);

/// The largest process noise a registration takes: about 10 g (sim::Limits caps a simulated
/// target's acceleration at the same).
inline constexpr double kMaxProcessNoiseMps2 = 100.0;

/// A registration's options as text, as `radreg register` and the Python module take them; each
/// field's name is the one its errors give ("estimator", "time_stamps", "process_noise"...).
struct RegistrationSettings {
  std::string estimator = "pseudo";  ///< pseudo or dynamic
  std::string association;           ///< labels, estimated, nearest; empty: kAuto
  std::string fusion = "auto";       ///< auto, pairwise, exact, graph or naive
  std::string time_stamps = "auto";  ///< auto, scan or plot
  std::string checks = "auto";       ///< auto, on or off
  double window_s = 0.0;             ///< 0: all information counts
  /// Every target's horizontal white acceleration std, m/s^2, in [0, kMaxProcessNoiseMps2];
  /// the dynamic estimator's only (an error with the pseudo estimator). Default 1.
  std::optional<double> process_noise;
};
/// The options `s` says (resume and prior_from left empty). Throws InputError naming the field.
RegistrationOptions registrationOptions(const RegistrationSettings& s);
/// The network `sites` describe, with the settings' process noise. Throws InputError ("sites")
/// for fewer than 2 radars.
Network registrationNetwork(const Sites& sites, const RegistrationSettings& s);

class Registration {
 public:
  /// Checks `options` and, with a resume, that its state was made on `network` (InputError
  /// "state..." naming the field). With prior_from, `network`'s prior becomes that run's
  /// knowledge.
  Registration(Network network, std::shared_ptr<const BiasModel> model,
               RegistrationOptions options);

  /// Makes the pipeline for data that are `labelled` and scan `together` (resolveOptions),
  /// and restores the resumed state into it. Throws InputError naming the option or the
  /// state's field. Called once, before feed(); run() calls it itself.
  Pipeline& start(bool labelled, bool together);
  /// Feeds every item of `feed` in its order, calling `on_time(pipeline)` whenever the
  /// pipeline's time has moved on (it has then decided everything before it) and
  /// `on_scan(scan)` for every radar scan, as given to the pipeline. `on_batch_complete`, if
  /// given, is called before an item later than the batch being collected is added: that
  /// batch is then complete, so a Pipeline::state() taken there (which processes it) changes
  /// nothing of the run, as one taken in on_time, on a batch still collecting, would. Needs
  /// start().
  void feed(Feed& feed, const std::function<void(const Pipeline&)>& on_time = {},
            const std::function<void(const RadarScan&)>& on_scan = {},
            const std::function<void(Pipeline&)>& on_batch_complete = {});
  /// start(feed.labelled(), together), then feed(feed, ...).
  void run(Feed& feed, bool together, const std::function<void(const Pipeline&)>& on_time = {},
           const std::function<void(const RadarScan&)>& on_scan = {});

  /// The pipeline (after start()).
  Pipeline& pipeline() { return *pipeline_; }
  const Pipeline& pipeline() const { return *pipeline_; }
  const Network& network() const { return network_; }

 private:
  Network network_;
  std::shared_ptr<const BiasModel> model_;
  RegistrationOptions options_;
  std::unique_ptr<Pipeline> pipeline_;
};

}  // namespace radreg::pipeline
