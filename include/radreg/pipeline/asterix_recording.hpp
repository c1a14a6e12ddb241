// An ASTERIX recording as radreg's reports: CAT048 plots of the sites' radars (matched by
// SAC/SIC), their elevation recovered from the 3-D radar's height (I048/110), labelled by the
// Mode S aircraft address (I048/220) where present; CAT021 ADS-B reports as cooperative
// reference positions (the `reference` gauge), labelled by their target address, with the
// sigma their NACp stands for. And the way back, for `radreg simulate --asterix`.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <limits>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "radreg/engine/network.hpp"
#include "radreg/pipeline/asterix.hpp"
#include "radreg/pipeline/asterix_source.hpp"
#include "radreg/pipeline/capture.hpp"
#include "radreg/pipeline/geodesy.hpp"
#include "radreg/pipeline/pipeline.hpp"

namespace radreg::pipeline {

/// What became of every record: each plot and each ADS-B report is used or counted with its
/// reason.
struct RecordingCounts {
  asterix::Framing framing = asterix::Framing::kRaw;  ///< How the file was stored.
  std::int64_t envelopes = 0;                         ///< Final envelopes (kFinal only).
  std::int64_t plots = 0;
  std::int64_t plots_used = 0;
  std::int64_t plots_unknown_source = 0;  ///< SAC/SIC of no radar of the sites
  std::int64_t plots_no_position = 0;     ///< no I048/040
  /// No 3-D height (I048/110): a 2-D radar's plot, whose flight level (I048/090) is the
  /// aircraft's barometric altitude, not a measurement of the radar's.
  std::int64_t plots_no_height = 0;
  std::int64_t plots_height_unreachable = 0;  ///< no elevation gives that height at that range
  std::int64_t adsb = 0;
  std::int64_t references_used = 0;
  std::int64_t adsb_no_address = 0;   ///< no I021/080: cannot be linked to radar plots
  std::int64_t adsb_no_position = 0;  ///< no time, position or geometric height
  std::int64_t adsb_no_accuracy = 0;  ///< no NACp (I021/090) nor NUCp of MOPS version 0, or 0
  std::int64_t adsb_flat_sites = 0;   ///< the sites are not on WGS-84: no frame for lat/lon
  /// CAT034 service messages: north markers (and crossings of sector 0) of the sites' radars
  /// used; of another radar; without a time of day; of another kind (sector crossings,
  /// filters, jamming strobes), read and not needed.
  std::int64_t services = 0;
  std::int64_t north_markers = 0;
  std::int64_t services_unknown_source = 0;
  std::int64_t services_no_time = 0;
  std::int64_t services_other = 0;
  std::int64_t tracks_not_read = 0;                 ///< CAT001 track reports (radreg takes plots)
  std::int64_t other_blocks = 0;                    ///< data blocks of other categories
  std::map<int, asterix::SkippedCategory> skipped;  ///< the same by category
  /// A capture file's packets (pcap, pcapng), when the recording came in one.
  std::optional<CaptureCounts> capture;
  std::int64_t plotsRejected() const {
    return plots_unknown_source + plots_no_position + plots_no_height + plots_height_unreachable;
  }
  std::int64_t adsbRejected() const {
    return adsb_no_address + adsb_no_position + adsb_no_accuracy + adsb_flat_sites;
  }
};

struct Recording {
  /// One RadarScan per radar and time, in time order (then radar), labelled by aircraft
  /// address (association::kNoLabel without one).
  std::vector<RadarScan> scans;
  std::vector<TimedReference> references;  ///< In time order.
  std::vector<NorthMarker> north;          ///< In time order.
  bool labelled = false;                   ///< Every plot used has an aircraft address.
  RecordingCounts counts;
};

/// Converts decoded ASTERIX into radreg's reports piece by piece: the blocks of a live feed as
/// they arrive. Times of day become one continuous time across the pieces: each is put within
/// half a day of the one before (a feed that crosses midnight goes on the next day); the
/// ADS-B reports' day is that of the plots around them (their clock starts with the plots').
class RecordingConverter {
 public:
  /// As recordingFromAsterix. Throws InputError naming the field for two radars with one
  /// SAC/SIC, or a SAC/SIC list of another length than the sites'.
  RecordingConverter(std::vector<RadarSite> sites, const std::vector<AsterixSource>& sources,
                     const GeodeticFrame* frame);
  /// Appends `decoded`'s plots to `out.scans` and its ADS-B reports to `out.references`, each
  /// piece in time order, and sets `out.counts` and `out.labelled` to the totals so far.
  void add(const asterix::Decoded& decoded, Recording& out);
  const RecordingCounts& counts() const { return counts_; }

 private:
  // A plot's report in the radar's measurement (none, counted, when it has no position or
  // height, or a height its radar cannot see).
  std::optional<Report> plotReport(const asterix::Cat048Plot& plot, RadarIndex radar);
  // The plots in scans of one radar and time, and the ADS-B reports as references, into `out`.
  void addPlots(const std::vector<asterix::Cat048Plot>& plots, Recording& out);
  void addReferences(const std::vector<asterix::Cat021Report>& adsb, Recording& out);
  void addServices(const std::vector<asterix::ServiceMessage>& services, Recording& out);
  std::vector<RadarSite> sites_;
  const GeodeticFrame* frame_;
  std::map<std::pair<int, int>, RadarIndex> radar_of_;
  double last_plot_ = std::numeric_limits<double>::quiet_NaN();
  double last_adsb_ = std::numeric_limits<double>::quiet_NaN();
  bool all_addressed_ = true;
  RecordingCounts counts_;
};

/// A live ASTERIX feed (`radreg register --asterix - --follow`): data blocks, or final
/// envelopes, read one at a time from a stream as they arrive and converted at once, so that a
/// block is registered before the next has come.
class AsterixFeed {
 public:
  /// `framing` cannot be detected on a stream before its first unit has arrived: give it.
  AsterixFeed(std::istream& in, std::string source, std::vector<RadarSite> sites,
              const std::vector<AsterixSource>& sources, const GeodeticFrame* frame,
              asterix::Framing framing);
  /// The next unit's scans and references (none if it held no plot of the sites' radars), and
  /// the counts so far; false once the stream ends cleanly between units. Throws InputError
  /// naming the source and the byte of a unit that is malformed or cut short.
  bool next(Recording& out);
  /// Octets read so far.
  std::size_t offset() const { return offset_; }

 private:
  // Reads n octets of the unit at offset_ (`done` of its `whole` already read; 0: its header).
  bool readExactly(std::uint8_t* into, std::size_t n, bool may_end, std::size_t done,
                   std::size_t whole);

  std::istream& in_;
  std::string source_;
  asterix::Framing framing_;
  RecordingConverter convert_;
  std::size_t offset_ = 0;
  std::int64_t envelopes_ = 0;
};

/// The most octets readRecording() reads, and the most plots and ADS-B reports it keeps.
inline constexpr std::size_t kMaxRecordingBytes = std::size_t{1} << 30;
inline constexpr std::int64_t kMaxRecordingReports = 20'000'000;

/// A whole recording read from `in`, unit by unit (AsterixFeed), in `framing` (nullopt:
/// detected from its first 64 KiB): only the plots and ADS-B reports used are kept, so that
/// memory follows what is used, not the file's size (docs/performance.md). The same scans and
/// references as recordingFromAsterix on the whole file. Throws InputError naming `source` for
/// an empty or malformed recording, one past kMaxRecordingBytes, or one with more than
/// kMaxRecordingReports used.
Recording readRecording(std::istream& in, const std::string& source,
                        const std::vector<RadarSite>& sites,
                        const std::vector<AsterixSource>& sources, const GeodeticFrame* frame,
                        std::optional<asterix::Framing> framing = std::nullopt);

/// `sources[r]` is radar r's SAC/SIC; `frame` the sites' GeodeticFrame, or null for sites in
/// a flat position_m frame (heights are then z in it, and ADS-B cannot be used). Times of day
/// become a continuous time (a wrap past midnight adds a day). Throws InputError naming the
/// field for two radars with one SAC/SIC.
Recording recordingFromAsterix(const asterix::Decoded& decoded, const std::vector<RadarSite>& sites,
                               const std::vector<AsterixSource>& sources,
                               const GeodeticFrame* frame);

}  // namespace radreg::pipeline
