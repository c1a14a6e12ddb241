// A radar's own local tracker, Stone-Soup-like: a constant-velocity Kalman predictor and
// updater in converted ENU coordinates, a chi-square gater, a 2-D assignment associator
// (Jonker-Volgenant), an M-of-N initiator and a deleter after consecutive misses. Its track
// numbers mean nothing outside the radar. It sees only its radar's (biased) reports.
#pragma once

#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "radreg/association/local_track.hpp"
#include "radreg/engine/network.hpp"

namespace radreg::association {

struct Assignment;

struct TrackerOptions {
  double process_noise = 1.0;  ///< White acceleration, m/s^2. Default 1.
  double gate = 16.27;         ///< Chi-square, 3 dof. Default 16.27 (0.999).
  int confirm_hits = 2;        ///< M of ...
  int confirm_window = 3;      ///< ... N scans to confirm a tentative track. Default 2 of 3.
  int delete_misses = 5;  ///< Consecutive misses that delete a track. Default 5 (0.2^5 at Pd 0.8).
  double initial_speed_sigma = 300.0;  ///< Velocity std of a new track, m/s. Default 300.
  void validate() const;
};

/// One local track's state (plain data).
struct LocalTrack {
  std::uint64_t id = 0;
  double time_s = 0.0;
  Vec6 x = Vec6::Zero();  ///< ENU position (m, common frame) and velocity (m/s).
  Mat6 P = Mat6::Identity();
  int hits = 0, misses = 0, age = 0;
  bool confirmed = false;
};

class LocalTracker {
 public:
  /// `first_id`: where this radar's track numbers start (each radar numbers its own tracks).
  LocalTracker(RadarSite site, TrackerOptions options, std::uint64_t first_id);
  /// One scan of this radar's reports at `time_s`. Returns the confirmed tracks updated by a
  /// report, with that report; `report_index[i]` is the index in `reports` that updated
  /// output i (for scoring against the simulator's truth).
  std::vector<LocalTrackReport> scan(double time_s, const std::vector<Report>& reports,
                                     std::vector<std::size_t>* report_index = nullptr);
  /// One antenna revolution of this radar's plots, each stamped when the beam passed it
  /// (`times[j]` for `reports[j]`, any order). Each track is predicted to the time of every
  /// plot it is gated against (docs/model.md sec. 11c), so one revolution is one scan for the
  /// initiator and the deleter however long the antenna took. The reports come out at their
  /// plots' times. Throws InputError unless there is one finite time per report.
  std::vector<LocalTrackReport> revolution(const std::vector<Report>& reports,
                                           std::span<const double> times,
                                           std::vector<std::size_t>* report_index = nullptr);
  const std::vector<LocalTrack>& tracks() const { return tracks_; }
  /// Exchanges the numbers of two tracks (a tracker fault, for robustness tests).
  void swapIds(std::uint64_t a, std::uint64_t b);

  /// The tracker's tracks and its next track number, as plain data (a saved state).
  struct State {
    std::uint64_t next_id = 0;
    std::vector<LocalTrack> tracks;
  };
  State state() const { return {next_id_, tracks_}; }
  /// Throws InputError naming the field for non-finite values, numbers given twice or not
  /// below next_id, or negative counts.
  void restore(const State& state);

 private:
  // The updater, initiator and deleter after an assignment; `times` empty: every report and
  // track at `time_s` (the tracks already predicted to it), else each report at its own time.
  std::vector<LocalTrackReport> update(const Assignment& sol, const std::vector<Vec3>& z,
                                       const std::vector<Mat3>& R,
                                       const std::vector<Report>& reports, double time_s,
                                       std::span<const double> times,
                                       std::vector<std::size_t>* report_index);

  RadarSite site_;
  TrackerOptions options_;
  std::uint64_t next_id_;
  std::vector<LocalTrack> tracks_;
};

}  // namespace radreg::association
