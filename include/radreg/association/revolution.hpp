// One radar's plots in antenna revolutions, whatever their time stamps say (docs/model.md
// sec. 11c). A surveillance radar stamps either every plot of a scan with the scan's time (a
// simulator, many converters) or each plot with the time its beam passed it (ASTERIX CAT048
// I048/140, most recordings). A local tracker needs whole revolutions: a track is missed when
// the beam passed it without a plot, not when another plot came first.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "radreg/engine/network.hpp"

namespace radreg::association {

/// How a radar stamps its plots.
enum class TimeStamps {
  kUnknown,  ///< Not told: per plot until a scan shows itself (RevolutionOptions::scan_spread_deg).
  kPerScan,  ///< Every plot of one revolution at one time, the scan's.
  kPerPlot,  ///< Each plot at the time the beam passed it.
};
const char* toString(TimeStamps s);
/// "auto" (kUnknown), "scan" or "plot"; throws InputError naming `field` otherwise.
TimeStamps timeStampsFromString(const std::string& name, const std::string& field);

struct RevolutionOptions {
  /// The slowest and the fastest antenna expected, s per revolution. Two plots dt apart are of
  /// one revolution only if the beam can have turned from one to the other, forwards and not
  /// past north, at a rate between 360 / max_period_s and 360 / min_period_s deg/s.
  /// Defaults 15 s (en-route radars turn in 10-12 s) and 0.5 s.
  double max_period_s = 15.0;
  double min_period_s = 0.5;
  /// How far, deg, a plot may lie behind the one before it and still be of its revolution
  /// (beam-centre estimates, azimuth noise, plots of one dwell in either order); forwards, the
  /// same slack is given to the slowest rate. Default 3.
  double slack_deg = 3.0;
  /// Plots of one time spread over more than this in azimuth, deg, cannot be plots stamped as
  /// the beam passed them: such a radar stamps scans (kUnknown becomes kPerScan). Default 10.
  double scan_spread_deg = 10.0;
  /// Throws InputError naming the option and the value.
  void validate() const;
};

/// One revolution of one radar's plots, in time order.
struct Revolution {
  std::vector<Report> reports;
  std::vector<double> times;
  std::vector<std::uint64_t> labels;  ///< One per report (kNoLabel when unknown).
  /// All plots at one time, a scan-stamped radar's scan: give it to LocalTracker::scan at
  /// `times[0]`, which a scan-stamped path always did; otherwise LocalTracker::revolution.
  bool one_time = false;
};

/// Splits one radar's time-ordered plots into revolutions: at a north marker (CAT034), when the
/// azimuth passes north, or when the beam cannot have turned from one plot to the next within
/// a revolution (RevolutionOptions). A scan-stamped radar's every time is a revolution.
class RevolutionSplitter {
 public:
  explicit RevolutionSplitter(RevolutionOptions options = {},
                              TimeStamps stamps = TimeStamps::kUnknown);
  /// The plots of one time (times not decreasing across calls; `labels` empty or one per
  /// report). Appends to `done` the revolutions they complete, oldest first.
  void add(double time_s, std::span<const Report> reports, std::span<const std::uint64_t> labels,
           std::vector<Revolution>& done);
  /// A north marker: the open revolution, if any, is complete.
  void north(std::vector<Revolution>& done);
  /// The end of the data: the open revolution, if any, is complete.
  void close(std::vector<Revolution>& done) { north(done); }
  /// The time of the open revolution's first plot (+inf if none): no later revolution of this
  /// radar holds an earlier plot.
  double openSince() const;
  /// The plots of the open revolution.
  std::size_t openSize() const { return open_.reports.size(); }
  /// Ends the open revolution if its first plot is more than max_period_s before `time_s` (a
  /// radar that fell silent, or lost its north markers, holds nothing for longer than its
  /// slowest turn).
  void expire(double time_s, std::vector<Revolution>& done);
  TimeStamps stamps() const { return stamps_; }

  /// The splitter's data, as plain data (a saved state).
  struct State {
    TimeStamps stamps = TimeStamps::kUnknown;
    Revolution open;
  };
  State state() const { return {stamps_, open_}; }
  /// Throws InputError naming the field for sizes that differ or times not in order.
  void restore(const State& state);

 private:
  bool startsNew(double time_s, double azimuth_rad) const;
  RevolutionOptions options_;
  TimeStamps stamps_;
  Revolution open_;
};

}  // namespace radreg::association
