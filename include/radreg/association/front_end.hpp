// Track-to-track association in front of the registration estimator: decides which local tracks
// of different radars are the same aircraft while the biases are still being estimated, and
// turns the associated tracks' reports into time-aligned target-scans (docs/model.md, sec. 11).
#pragma once

#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "radreg/association/local_track.hpp"
#include "radreg/engine/bias_model.hpp"
#include "radreg/engine/information.hpp"
#include "radreg/engine/network.hpp"

namespace radreg::association {

enum class AssociationMode {
  kEstimated,  ///< Bias-compensated costs with the bias uncertainty, 2-D assignment, confirmation.
  kTruth,      ///< By the labels of a TrackIdentity (a simulator's truth): the reference.
  kNearest,    ///< Bias-unaware greedy nearest neighbour on raw positions: the naive baseline.
};
const char* toString(AssociationMode m);
/// "estimated" | "truth" | "nearest"; throws InputError naming `field` otherwise.
AssociationMode associationModeFromString(const std::string& name,
                                          const std::string& field = "association");

struct AssociationOptions {
  AssociationMode mode = AssociationMode::kEstimated;
  /// Chi-square gate on the 3-D track difference. Default 16.27 (3 dof, 0.999).
  double gate = 16.27;
  /// An assigned pair agrees only if every other candidate of either track costs at least this
  /// much more (chi-square units): in dense traffic, while the gates are still wide, an
  /// ambiguous assignment neither confirms nor releases a link. Default 9.
  double ambiguity_margin = 9.0;
  /// A pair must be assigned in this many consecutive cycles before it feeds the estimator.
  /// Default 3.
  int confirm_scans = 3;
  /// ... or this many, if in each of them neither track had any other candidate inside the
  /// gate, and the bias uncertainty added no more to the gate than the tracks' own: an
  /// isolated pair in a tight gate cannot be confused, and waiting only delays it. Default 1:
  /// a new local track is then linked in its first cycle (docs/results.md, "Association").
  int confirm_isolated_scans = 1;
  /// ... and is released after this many consecutive cycles without agreeing. Default 3.
  int release_scans = 3;
  /// Bias uncertainty before any data (range m, azimuth rad, elevation rad or height m, range
  /// gain, time offset s): it sets the first, wide gates. Default 1000 m, 2 deg, 1 deg, 1e-3,
  /// 1 s.
  BiasVec initial_bias_sigma =
      (BiasVec() << 1000.0, 2.0 * kPi / 180.0, 1.0 * kPi / 180.0, 1e-3, 1.0).finished();
  /// The atmosphere's uncertainty before any data, when the network estimates it (an
  /// atmosphere block, docs/model.md sec. 22): QNH hPa and temperature deviation K. Default
  /// 20 hPa and 15 K, about the spread of the weather at mid latitudes about the ISA.
  AtmosphereVec initial_atmosphere_sigma = AtmosphereVec(20.0, 15.0);
  /// Prior mean of the biases, radar-major (range m, azimuth rad, elevation rad, gain, s per
  /// radar); empty (default): zero. With initial_bias_sigma it is the prior the loop starts from.
  VecX prior_mean;
  /// The bias components that are not estimated (unestimatedMask), radar-major: kept at zero
  /// with no uncertainty. Empty (default): what each site does not estimate by default
  /// (defaultEstimate of its Measures), and the time offsets always (the front end predicts
  /// tracks, but its registration has no velocity term: they are the dynamic estimator's).
  std::vector<bool> fixed;
  /// Divergence test of the joint loop (docs/model.md sec. 11b): a radar whose bias solution
  /// lies farther from the prior than the chi-square quantile (3 dof) at 1 - divergence_alpha,
  /// in the prior's own metric, is a divergence. It is counted and reported, the links are
  /// dropped, and the loop restarts from the prior. Default 1e-6 per radar and cycle (the test
  /// runs every cycle); 0 turns it off.
  double divergence_alpha = 1e-6;
  /// White-acceleration intensity for predicting a track to another time, m/s^2. Default 1.
  double process_noise = 1.0;
  /// A track is dropped once this many of its radar's scan periods have passed without a
  /// report, plus half a period (the period is learned: the shortest interval between the
  /// radar's batches). A local tracker that keeps a track through a few missed detections
  /// keeps its links here as well; at Pd 0.8, 5 periods lose a live track with probability
  /// 0.2^5. Default 5.
  int max_missed_scans = 5;
  /// The fused picture shows a track while at most this many of its radar's scans (plus half
  /// a period) have passed without a report. Default 1: on association-dense, 1 gives GOSPA
  /// 2887 m and 6.7 duplicates per scan, 5 gives 4723 m and 26.5 (8 runs).
  int picture_missed_scans = 1;
  /// A partner report older than this is not aligned to a newer report, s. Default 15.
  double max_align_s = 15.0;
  /// Throws InputError naming the option and the value.
  void validate() const;
};

/// What became of every local track report received.
struct FrontEndCounts {
  std::int64_t received = 0;
  std::int64_t used = 0;          ///< In a time-aligned target-scan.
  std::int64_t unassociated = 0;  ///< Its track had no confirmed partner when it reported.
  std::int64_t not_aligned = 0;   ///< Partners, but none with an unused, recent report.
  /// Dropped from a target-scan: the reports disagree beyond the gate under the current bias
  /// estimate (a misassociation the confirmation has not caught yet).
  std::int64_t rejected_inconsistent = 0;
  std::int64_t rejected_invalid = 0;   ///< Non-finite or non-positive range.
  std::int64_t rejected_geometry = 0;  ///< Near the radar's site, zenith or nadir (ReportFault).
  std::int64_t rejected_unknown_radar = 0;
  std::int64_t rejected_out_of_order = 0;  ///< Older than data already processed.
  std::int64_t rejected_duplicate = 0;     ///< The same track twice at one time.
  std::int64_t rejected() const {
    return rejected_invalid + rejected_geometry + rejected_unknown_radar + rejected_out_of_order +
           rejected_duplicate + rejected_inconsistent;
  }
  std::int64_t pending = 0;  ///< Latest reports not yet decided (until finish()).
};

/// A divergence of the joint association-registration loop (see divergence_alpha).
struct Divergence {
  double time_s = 0.0;
  RadarIndex radar = 0;    ///< The radar whose solution left the prior by the most.
  double statistic = 0.0;  ///< (b - b0)' P0^-1 (b - b0) of that radar.
  double threshold = 0.0;  ///< The chi-square quantile it exceeded.
};

/// One entry of the fused air picture.
struct FusedTrack {
  Vec3 position = Vec3::Zero();
  std::vector<std::pair<RadarIndex, std::uint64_t>> members;  ///< (radar, local id)
};

class AssociationFrontEnd {
 public:
  /// `identity` is what the kTruth mode associates by (required for it, unused otherwise);
  /// the caller keeps it up to date before each process().
  AssociationFrontEnd(std::vector<RadarSite> sites, std::shared_ptr<const BiasModel> model,
                      AssociationOptions options = {},
                      std::shared_ptr<const TrackIdentity> identity = nullptr);

  /// Processes a batch of local track reports (one or several radars). `info` is the
  /// registration's data information so far. Returns the time-aligned target-scans this batch
  /// completes, labelled by cluster, for the estimator.
  /// Without `time_s` the reports share one time, the batch's. With it, each report is at its
  /// own time, at most `time_s` (a radar's revolution of plots stamped as the beam passed them):
  /// the association cycle predicts every track to `time_s`, and a report's partners are moved
  /// to the report's own time (docs/model.md sec. 11c). Batch times must not decrease.
  Scan process(std::span<const LocalTrackReport> batch, const BiasInformation& info,
               double time_s = std::numeric_limits<double>::quiet_NaN());
  /// Decides the reports still pending (counts them unassociated or not aligned).
  void finish();

  /// The aircraft label of each report of the last batch given to process(), kNoLabel for a
  /// report it refused (so a report was accepted exactly when its label is not kNoLabel): the
  /// radars' own plots labelled this way are what the dynamic estimator takes. Labels are stable: a
  /// track keeps its label while its cluster lasts; when clusters merge, the merged one keeps the
  /// label of its most-populated part, and when one splits, the larger part keeps it and the others
  /// take new ones, so that one label is never two aircraft at once. A track seen by no other radar
  /// has a label of its own.
  const std::vector<std::uint64_t>& batchLabels() const { return batch_labels_; }

  /// The fused picture at `time_s`: tracks predicted to it; with `registered`, positions are
  /// bias-compensated and clusters are the confirmed associations, otherwise raw positions
  /// grouped by bias-unaware gating (what the network shows without registration).
  std::vector<FusedTrack> picture(double time_s, bool registered) const;

  /// What the front end has decided, for a scorer: whether `radar`'s track `local_id` is live,
  /// the live tracks of `radar` (ascending local ids), and the confirmed links between radars
  /// `a` and `b` as (local id in a, local id in b), ascending.
  bool hasTrack(RadarIndex radar, std::uint64_t local_id) const;
  std::vector<std::uint64_t> trackIds(RadarIndex radar) const;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> confirmedLinks(RadarIndex a,
                                                                      RadarIndex b) const;
  int numRadars() const { return static_cast<int>(sites_.size()); }

  /// Every divergence noticed so far, in time order.
  const std::vector<Divergence>& divergences() const { return divergences_; }
  /// After a divergence the front end works from the prior alone and ignores the information
  /// it is given until the caller has restarted its estimator (with no data) and said so with
  /// restarted(): information from the diverged solution must not come back.
  bool restartPending() const { return restart_pending_; }
  void restarted() { restart_pending_ = false; }

  /// Everything the front end holds, as plain data (a saved state). Times and periods not yet
  /// known are -inf and +inf.
  struct State {
    struct TrackEntry {
      LocalTrackReport latest;
      bool used = false, partner = false;
    };
    struct LinkEntry {
      RadarIndex ra = 0, rb = 0;
      std::uint64_t ia = 0, ib = 0;
      int hits = 0, misses = 0, isolated_hits = 0;
      bool confirmed = false;
    };
    std::vector<TrackEntry> tracks;  ///< By radar, then local id.
    /// Each track's aircraft label (batchLabels()), by radar and local id, and the next new one.
    std::vector<std::pair<std::pair<RadarIndex, std::uint64_t>, std::uint64_t>> labels;
    std::uint64_t next_label = 0;
    std::vector<double> last_batch_s, period_s;
    std::vector<LinkEntry> links;
    VecX b_hat, b0;
    MatX P_b;
    std::vector<Divergence> divergences;
    bool restart_pending = false;
    double last_time_s = -std::numeric_limits<double>::infinity();
    FrontEndCounts counts;
  };
  State state() const;
  /// Replaces what the front end holds by `state`; throws InputError naming the field when it
  /// does not fit the network (sizes, radar indices, non-finite values).
  void restore(const State& state);

  const FrontEndCounts& counts() const { return counts_; }
  const AssociationOptions& options() const { return options_; }

 private:
  struct Track {
    LocalTrackReport latest;
    bool used = false;     // the latest report went into a target-scan
    bool partner = false;  // the latest report's track had a confirmed partner
  };
  struct LinkKey {  // ordered by radar pair first, so that a pair's links are contiguous
    RadarIndex ra;
    RadarIndex rb;
    std::uint64_t ia;
    std::uint64_t ib;
    auto operator<=>(const LinkKey&) const = default;
  };
  struct Link {
    int hits = 0, misses = 0;
    int isolated_hits = 0;  // consecutive agreeing cycles without any other candidate
    bool confirmed = false;
  };
  using TrackKey = std::pair<RadarIndex, std::uint64_t>;

  void updateBias(const BiasInformation& info);
  /// A batch's valid reports, stored as their tracks' latest: their tracks, their indices in
  /// the batch, and the tracks by radar.
  struct Accepted {
    std::vector<TrackKey> keys;
    std::vector<std::size_t> index;
    std::map<RadarIndex, std::vector<std::uint64_t>> by_radar;
  };
  Accepted accept(std::span<const LocalTrackReport> batch, double t, bool own_times);
  void dropStaleTracks(double t, const std::vector<TrackKey>* accepted);
  /// The target-scans of this batch's clustered tracks, into `out`.
  void alignTargetScans(const std::vector<TrackKey>& accepted,
                        const std::map<TrackKey, std::uint64_t>& clusters, Scan& out);
  /// d(compensated position)/d(biases) of one report or track: its radar's block and, for a
  /// 2-D radar's flight level, the atmosphere block's (`atm`; zero otherwise).
  struct Sensitivity {
    RadarIndex radar = 0;
    Mat3B D = Mat3B::Zero();
    Mat3B D_atm = Mat3B::Zero();
    bool atm = false;
  };
  /// The covariance that the bias uncertainty (P_b_) gives one compensated position (`b`
  /// null) or the difference of two.
  Mat3 biasSpread(const Sensitivity& a, const Sensitivity* b = nullptr) const;
  /// The compensated point of `polar` of radar `r` and its Sensitivity; the sites' (ISA)
  /// reading of a flight level becomes the current atmosphere estimate's.
  Vec3 compensate(RadarIndex r, const Vec3& polar, Mat3* J_p_polar, Sensitivity& D) const;
  /// A report's compensated position, its covariance and d(position)/d(bias).
  void compensatedPoint(const Report& rep, Vec3& p, Mat3& P, Sensitivity& D) const;
  /// Whether two reports of one target-scan are within the gate of each other.
  bool agrees(const Report& mine, const Report& partner) const;
  void associatePair(RadarIndex a, RadarIndex b, double time_s,
                     const std::vector<std::uint64_t>& b_ids);
  /// The pairs of one cycle of radars a and b, (id in a, id in b); ambiguous and isolated
  /// pairs are among the assigned ones.
  struct PairAssignment {
    std::vector<std::pair<std::uint64_t, std::uint64_t>> assigned;
    std::set<std::pair<std::uint64_t, std::uint64_t>> ambiguous;  // assigned, but not clearly
    std::set<std::pair<std::uint64_t, std::uint64_t>> isolated;   // no other candidate at all
  };
  /// A pair of tracks (indices into the A and B sides) inside the gate.
  struct GateCandidate {
    int i, j;
    double d2;
    bool tight;  // the bias uncertainty adds no more to S than the tracks themselves
  };
  PairAssignment assignByLabel(RadarIndex a, RadarIndex b,
                               const std::vector<std::uint64_t>& b_ids) const;
  PairAssignment assignByGate(RadarIndex a, RadarIndex b, double time_s,
                              const std::vector<std::uint64_t>& b_ids) const;
  std::vector<GateCandidate> gatedCandidates(double time_s, const std::vector<const Track*>& ta,
                                             const std::vector<const Track*>& tb) const;
  void confirmLinks(RadarIndex a, RadarIndex b, const std::vector<std::uint64_t>& b_ids,
                    const PairAssignment& pa);
  std::uint64_t labelOf(RadarIndex r, std::uint64_t id) const;  // kTruth mode
  /// Position (compensated if `registered`) and position covariance of a track at `time_s`,
  /// and d(compensated position)/d(radar bias).
  void predict(const Track& t, double time_s, bool registered, Vec3& p, Mat3& P,
               Sensitivity& D) const;
  std::map<TrackKey, std::uint64_t> clusters() const;  // track -> cluster label
  void retire(Track& t);  // count the latest report of t before it is replaced or dropped

  std::vector<RadarSite> sites_;
  std::shared_ptr<const BiasModel> model_;
  AssociationOptions options_;
  std::shared_ptr<const TrackIdentity> identity_;
  std::vector<std::map<std::uint64_t, Track>> tracks_;  // per radar, by local id
  /// Per radar: the time of its last batch and its scan period (infinite until known).
  std::vector<double> last_batch_s_, period_s_;
  /// The age of a track of radar r after `missed_scans` of its scan periods plus a half.
  double ageLimit(RadarIndex r, int missed_scans) const;
  std::map<LinkKey, Link> links_;
  VecX b_hat_;           // bias estimate with the initial uncertainty as prior
  MatX P_b_;             // its covariance
  VecX b0_;              // the prior mean
  VecX sigma0_;          // the initial uncertainty, per component
  RadarIndex atm_ = -1;  // the atmosphere block (atmosphereIndex), or -1
  // sites_ with the flight levels read in the current atmosphere estimate (followAtmosphere).
  std::vector<RadarSite> current_;
  void followAtmosphere();
  std::vector<Divergence> divergences_;
  bool restart_pending_ = false;
  void restartFromPrior();
  double last_time_ = -std::numeric_limits<double>::infinity();
  FrontEndCounts counts_;
  // Stable aircraft labels (batchLabels()).
  void relabel(const std::map<TrackKey, std::uint64_t>& clusters);
  std::map<TrackKey, std::uint64_t> label_;
  std::uint64_t next_label_ = 0;
  std::vector<std::uint64_t> batch_labels_;
};

}  // namespace radreg::association
