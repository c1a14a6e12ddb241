#include "radreg/pipeline/asterix_recording.hpp"

#include <algorithm>
#include <cmath>
#include <istream>
#include <limits>
#include <map>
#include <sstream>

#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"

namespace radreg::pipeline {
namespace {

constexpr double kDay = 86400.0;
// A NACp bound is a 95 % circle: for an isotropic Gaussian error in the plane it is 2.4477
// sigma (the chi-square(2) 0.95 quantile's square root).
constexpr double kCircle95 = 2.4477;

// `prefix` and then the rest of `rest`: the octets read to detect a framing, served again.
class PrefixedBuf final : public std::streambuf {
 public:
  PrefixedBuf(std::vector<char> prefix, std::streambuf* rest)
      : prefix_(std::move(prefix)), rest_(rest) {
    setg(prefix_.data(), prefix_.data(), prefix_.data() + prefix_.size());
  }

 protected:
  int_type underflow() override {
    if (gptr() < egptr()) return traits_type::to_int_type(*gptr());
    const std::streamsize n = rest_->sgetn(buf_, sizeof buf_);
    if (n <= 0) return traits_type::eof();
    setg(buf_, buf_, buf_ + n);
    return traits_type::to_int_type(*gptr());
  }

 private:
  std::vector<char> prefix_;
  std::streambuf* rest_;
  char buf_[1 << 16];
};

// The time of day `tod` as a continuous time: within half a day of `last` (a recording that
// crosses midnight goes on the next day), which it then becomes; the first is taken as it is.
double continued(double& last, double tod) {
  last = std::isfinite(last) ? tod + kDay * std::round((last - tod) / kDay) : tod;
  return last;
}

}  // namespace

RecordingConverter::RecordingConverter(std::vector<RadarSite> sites,
                                       const std::vector<AsterixSource>& sources,
                                       const GeodeticFrame* frame)
    : sites_(std::move(sites)), frame_(frame) {
  // An atmosphere block (the last site) is no radar and has no SAC/SIC.
  const std::size_t radars = sites_.size() - (atmosphereIndex(sites_) >= 0 ? 1 : 0);
  if (sources.size() != radars)
    throw InputError("sac_sic", "one SAC/SIC per radar (" + std::to_string(radars) + "), got " +
                                    std::to_string(sources.size()));
  for (std::size_t r = 0; r < sources.size(); ++r)
    if (!radar_of_
             .emplace(std::pair{int{sources[r].sac}, int{sources[r].sic}},
                      static_cast<RadarIndex>(r))
             .second)
      throw InputError("radars[" + std::to_string(r) + "].sac_sic",
                       "SAC " + std::to_string(sources[r].sac) + " SIC " +
                           std::to_string(sources[r].sic) + " is another radar's too");
}

std::optional<Report> RecordingConverter::plotReport(const asterix::Cat048Plot& p,
                                                     RadarIndex radar) {
  RecordingCounts& c = counts_;
  if (!p.range_m || !p.azimuth_rad) {
    ++c.plots_no_position;
    return std::nullopt;
  }
  const RadarSite& site = sites_[static_cast<std::size_t>(radar)];
  if (site.flight_level) {  // a 2-D radar: the Mode C / Mode S flight level (sec. 22)
    if (!p.flight_level) {
      ++c.plots_no_height;
      return std::nullopt;
    }
    Report rep;
    rep.radar = radar;
    rep.polar = Vec3(*p.range_m, wrapAngle(*p.azimuth_rad), *p.flight_level * kFlightLevelM);
    return rep;
  }
  if (!p.height_m) {
    ++c.plots_no_height;
    return std::nullopt;
  }
  const double az = wrapAngle(*p.azimuth_rad);
  Report rep;
  rep.radar = radar;
  if (site.measures == Measures::kRangeAzimuthHeight) {
    // The height is the measurement itself, with the radar's own height sigma.
    rep.polar = Vec3(*p.range_m, az, *p.height_m);
  } else {
    const double el = elevationForHeight(site, frame_, *p.range_m, az, *p.height_m);
    if (!std::isfinite(el)) {
      ++c.plots_height_unreachable;
      return std::nullopt;
    }
    rep.polar = Vec3(*p.range_m, az, el);
  }
  return rep;
}

void RecordingConverter::addPlots(const std::vector<asterix::Cat048Plot>& decoded, Recording& out) {
  RecordingCounts& c = counts_;
  struct Plot {
    double time_s;
    RadarIndex radar;
    Report report;
    std::uint64_t label;
  };
  std::vector<Plot> plots;
  for (const asterix::Cat048Plot& p : decoded) {
    ++c.plots;
    if (p.category == 1) {
      // A legacy radar's plot: a Mode C flight level at most, no 3-D height (and a time of day
      // truncated to 512 s).
      if (!radar_of_.count({p.sac, p.sic}))
        ++c.plots_unknown_source;
      else if (!p.range_m || !p.azimuth_rad)
        ++c.plots_no_position;
      else
        ++c.plots_no_height;
      continue;
    }
    if (!std::isfinite(last_adsb_) && !std::isfinite(last_plot_))
      last_adsb_ = p.time_of_day_s;  // the ADS-B clock starts with the plots
    const double t = continued(last_plot_, p.time_of_day_s);
    const auto it = radar_of_.find({p.sac, p.sic});
    if (it == radar_of_.end()) {
      ++c.plots_unknown_source;
      continue;
    }
    std::optional<Report> rep = plotReport(p, it->second);
    if (!rep) continue;
    const std::uint64_t label =
        p.aircraft_address ? std::uint64_t{*p.aircraft_address} : association::kNoLabel;
    all_addressed_ = all_addressed_ && p.aircraft_address.has_value();
    rep->target = label;
    plots.push_back({t, it->second, *rep, label});
    ++c.plots_used;
  }
  std::stable_sort(plots.begin(), plots.end(), [](const Plot& a, const Plot& b) {
    return a.time_s != b.time_s ? a.time_s < b.time_s : a.radar < b.radar;
  });
  const std::size_t first_scan = out.scans.size();
  for (const Plot& p : plots) {
    if (out.scans.size() == first_scan || out.scans.back().time_s != p.time_s ||
        out.scans.back().radar != p.radar) {
      out.scans.emplace_back();
      out.scans.back().time_s = p.time_s;
      out.scans.back().radar = p.radar;
    }
    out.scans.back().reports.push_back(p.report);
    out.scans.back().labels.push_back(p.label);
  }
}

void RecordingConverter::addReferences(const std::vector<asterix::Cat021Report>& decoded,
                                       Recording& out) {
  RecordingCounts& c = counts_;
  const std::size_t first_reference = out.references.size();
  for (const asterix::Cat021Report& a : decoded) {
    ++c.adsb;
    if (!a.target_address) {
      ++c.adsb_no_address;
      continue;
    }
    if (!a.time_of_day_s || !a.lat_deg || !a.lon_deg || !a.geometric_height_m) {
      ++c.adsb_no_position;
      continue;
    }
    // NACp, or NUCp where the aircraft gives that instead (MOPS version 0).
    double bound = a.nacp ? asterix::nacpBound95(*a.nacp) : 0.0;
    if (!(bound > 0.0) && a.nucp) bound = asterix::nucpBound95(*a.nucp);
    if (!(bound > 0.0)) {
      ++c.adsb_no_accuracy;
      continue;
    }
    if (!frame_) {
      ++c.adsb_flat_sites;
      continue;
    }
    TimedReference ref;
    ref.time_s = continued(last_adsb_, *a.time_of_day_s);
    ref.reference.target = *a.target_address;
    ref.reference.position = frame_->position({*a.lat_deg, *a.lon_deg, *a.geometric_height_m});
    ref.reference.sigma_m = bound / kCircle95;
    out.references.push_back(ref);
    ++c.references_used;
  }
  std::stable_sort(
      out.references.begin() + static_cast<std::ptrdiff_t>(first_reference), out.references.end(),
      [](const TimedReference& a, const TimedReference& b) { return a.time_s < b.time_s; });
}

void RecordingConverter::addServices(const std::vector<asterix::ServiceMessage>& decoded,
                                     Recording& out) {
  RecordingCounts& c = counts_;
  const std::size_t first = out.north.size();
  for (const asterix::ServiceMessage& m : decoded) {
    ++c.services;
    if (!m.north()) {
      ++c.services_other;
      continue;
    }
    const auto it = radar_of_.find({m.sac, m.sic});
    if (it == radar_of_.end()) {
      ++c.services_unknown_source;
      continue;
    }
    if (!m.time_of_day_s) {
      ++c.services_no_time;
      continue;
    }
    out.north.push_back({continued(last_plot_, *m.time_of_day_s), it->second});  // radar time
    ++c.north_markers;
  }
  std::stable_sort(out.north.begin() + static_cast<std::ptrdiff_t>(first), out.north.end(),
                   [](const NorthMarker& a, const NorthMarker& b) { return a.time_s < b.time_s; });
}

void RecordingConverter::add(const asterix::Decoded& decoded, Recording& out) {
  counts_.other_blocks += decoded.other_blocks;
  counts_.tracks_not_read += decoded.tracks_not_read;
  for (const auto& [cat, k] : decoded.skipped) {
    asterix::SkippedCategory& mine = counts_.skipped[cat];
    mine.blocks += k.blocks;
    mine.octets += k.octets;
  }
  addPlots(decoded.plots, out);
  addReferences(decoded.adsb, out);
  addServices(decoded.services, out);
  out.labelled = all_addressed_ && counts_.plots_used > 0;
  out.counts = counts_;
}

Recording readRecording(std::istream& in, const std::string& source,
                        const std::vector<RadarSite>& sites,
                        const std::vector<AsterixSource>& sources, const GeodeticFrame* frame,
                        std::optional<asterix::Framing> framing) {
  // A final envelope is at most 65535 octets: the first 64 KiB tell the framing.
  std::vector<char> prefix(std::size_t{1} << 16);
  in.read(prefix.data(), static_cast<std::streamsize>(prefix.size()));
  prefix.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw InputError("(file)", source + ": cannot be read", InputError::Verbatim{});
  if (prefix.empty()) throw InputError("(file)", source + ": is empty", InputError::Verbatim{});
  const asterix::Framing f =
      framing ? *framing
              : asterix::detectFraming(std::span<const std::uint8_t>(
                    reinterpret_cast<const std::uint8_t*>(prefix.data()), prefix.size()));
  PrefixedBuf buf(std::move(prefix), in.rdbuf());
  std::istream stream(&buf);
  AsterixFeed feed(stream, source, sites, sources, frame, f);
  Recording out, piece;
  bool labelled = false;
  while (feed.next(piece)) {
    labelled = piece.labelled;  // the converter's, over every piece so far
    if (feed.offset() > kMaxRecordingBytes)
      throw InputError("(file)", source + ": more than 1 GiB of ASTERIX (the limit of one run)",
                       InputError::Verbatim{});
    out.scans.insert(out.scans.end(), std::make_move_iterator(piece.scans.begin()),
                     std::make_move_iterator(piece.scans.end()));
    out.references.insert(out.references.end(), piece.references.begin(), piece.references.end());
    out.north.insert(out.north.end(), piece.north.begin(), piece.north.end());
    if (piece.counts.plots_used + piece.counts.references_used > kMaxRecordingReports)
      throw InputError("(file)",
                       source + ": uses more than " + std::to_string(kMaxRecordingReports) +
                           " plots and ADS-B reports, the most read at once; stream it "
                           "(--follow)",
                       InputError::Verbatim{});
  }
  if (stream.bad()) throw InputError("(file)", source + ": cannot be read", InputError::Verbatim{});
  out.counts = piece.counts;
  out.labelled = labelled;
  // The pieces are each in time order; the recording as a whole is, as recordingFromAsterix
  // makes it: a stable sort (file order among equal times), then one scan per radar and time.
  std::stable_sort(out.scans.begin(), out.scans.end(), [](const RadarScan& a, const RadarScan& b) {
    return a.time_s != b.time_s ? a.time_s < b.time_s : a.radar < b.radar;
  });
  std::size_t kept = 0;
  for (std::size_t i = 0; i < out.scans.size(); ++i) {
    if (kept > 0 && out.scans[kept - 1].time_s == out.scans[i].time_s &&
        out.scans[kept - 1].radar == out.scans[i].radar) {
      RadarScan& into = out.scans[kept - 1];
      into.reports.insert(into.reports.end(), out.scans[i].reports.begin(),
                          out.scans[i].reports.end());
      into.labels.insert(into.labels.end(), out.scans[i].labels.begin(), out.scans[i].labels.end());
    } else {
      if (kept != i) out.scans[kept] = std::move(out.scans[i]);
      ++kept;
    }
  }
  out.scans.resize(kept);
  std::stable_sort(
      out.references.begin(), out.references.end(),
      [](const TimedReference& a, const TimedReference& b) { return a.time_s < b.time_s; });
  std::stable_sort(out.north.begin(), out.north.end(),
                   [](const NorthMarker& a, const NorthMarker& b) { return a.time_s < b.time_s; });
  return out;
}

Recording recordingFromAsterix(const asterix::Decoded& decoded, const std::vector<RadarSite>& sites,
                               const std::vector<AsterixSource>& sources,
                               const GeodeticFrame* frame) {
  RecordingConverter convert(sites, sources, frame);
  Recording out;
  convert.add(decoded, out);
  return out;
}

AsterixFeed::AsterixFeed(std::istream& in, std::string source, std::vector<RadarSite> sites,
                         const std::vector<AsterixSource>& sources, const GeodeticFrame* frame,
                         asterix::Framing framing)
    : in_(in),
      source_(std::move(source)),
      framing_(framing),
      convert_(std::move(sites), sources, frame) {}

bool AsterixFeed::readExactly(std::uint8_t* into, std::size_t n, bool may_end, std::size_t done,
                              std::size_t whole) {
  std::size_t got = 0;
  while (got < n) {
    in_.read(reinterpret_cast<char*>(into + got), static_cast<std::streamsize>(n - got));
    const auto k = static_cast<std::size_t>(in_.gcount());
    got += k;
    if (k == 0) break;
  }
  if (got == n) return true;
  if (got == 0 && may_end) return false;
  std::ostringstream os;
  os << source_ << ": byte " << offset_ + done + got << ": the feed ended inside a "
     << (framing_ == asterix::Framing::kFinal ? "final envelope" : "data block")
     << " that began at byte " << offset_ << " (" << done + got << " of its ";
  if (whole > 0)
    os << whole << " octets)";
  else
    os << "header's " << n << " octets)";
  throw InputError("asterix", os.str(), InputError::Verbatim{});
}

bool AsterixFeed::next(Recording& out) {
  out.scans.clear();
  out.references.clear();
  out.north.clear();
  const bool final_framing = framing_ == asterix::Framing::kFinal;
  if (framing_ == asterix::Framing::kGps && offset_ == 0) {  // the file's header, once
    std::vector<std::uint8_t> header(asterix::kGpsHeader);
    if (!readExactly(header.data(), header.size(), true, 0, header.size())) {
      out.counts = convert_.counts();
      out.counts.framing = framing_;
      return false;
    }
    offset_ += header.size();
  }
  // A data block's header (CAT, LEN) or an envelope's (LEN, board, line, day, time): the
  // length is in octets 1-2 of a block and 0-1 of an envelope, and counts the header.
  const std::size_t header = final_framing ? 8 : 3;
  std::vector<std::uint8_t> unit(header);
  if (!readExactly(unit.data(), header, true, 0, 0)) {
    out.counts = convert_.counts();
    out.counts.framing = framing_;
    out.counts.envelopes = envelopes_;
    return false;
  }
  const std::size_t len = final_framing ? (static_cast<std::size_t>(unit[0]) << 8) | unit[1]
                                        : (static_cast<std::size_t>(unit[1]) << 8) | unit[2];
  if (len < header + (final_framing ? 4 : 1)) {
    std::ostringstream os;
    os << source_ << ": byte " << offset_ << ": "
       << (final_framing ? "a final envelope" : "a CAT" + std::to_string(unit[0]) + " data block")
       << " of length " << len << " (shorter than its header and "
       << (final_framing ? "footer" : "one record") << ")";
    throw InputError("asterix", os.str(), InputError::Verbatim{});
  }
  unit.resize(len);
  readExactly(unit.data() + header, len - header, false, header, len);
  // Decoded on its own, its errors naming the feed and the unit's first byte.
  const std::string where = source_ + " (the unit at byte " + std::to_string(offset_) + ")";
  std::vector<std::uint8_t> blocks;
  if (final_framing) {
    std::int64_t envelopes = 0;
    blocks = asterix::unwrapFinal(unit, where, &envelopes);
    envelopes_ += envelopes;
  } else {
    blocks = std::move(unit);
  }
  offset_ += len;
  if (framing_ == asterix::Framing::kGps) {  // the block's 10 GPS octets, unused
    std::uint8_t post[asterix::kGpsPost];
    readExactly(post, sizeof post, false, len, len + sizeof post);
    offset_ += sizeof post;
  }
  convert_.add(asterix::decode(blocks, where), out);
  out.counts.framing = framing_;
  out.counts.envelopes = envelopes_;
  return true;
}

}  // namespace radreg::pipeline
