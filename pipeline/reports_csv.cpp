#include "radreg/pipeline/reports_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <istream>
#include <limits>
#include <ostream>
#include <set>
#include <sstream>

#include "radreg/engine/error.hpp"
#include "radreg/engine/geometry.hpp"

namespace radreg::pipeline {
namespace {

// The last three are alternatives: a radar's third value is its elevation, its height or, for
// a 2-D radar, the aircraft's flight level (hundreds of feet of pressure altitude).
constexpr const char* kColumns[] = {"time_s",        "radar",    "range_m",     "azimuth_deg",
                                    "elevation_deg", "height_m", "flight_level"};
constexpr std::size_t kElevationColumn = 4, kHeightColumn = 5, kFlightLevelColumn = 6;
constexpr std::size_t kThirdColumns[] = {kElevationColumn, kHeightColumn, kFlightLevelColumn};

// The column of a radar's third value.
std::size_t thirdColumn(const RadarSite& site) {
  if (site.flight_level) return kFlightLevelColumn;
  return site.measures == Measures::kRangeAzimuthHeight ? kHeightColumn : kElevationColumn;
}
const char* thirdName(std::size_t column) {
  return column == kFlightLevelColumn ? "flight level"
         : column == kHeightColumn    ? "height"
                                      : "elevation";
}
constexpr std::uint64_t kTextLabelBase = std::uint64_t{1} << 63;

// A value as it can be shown in a message: printable ASCII, cut short.
std::string shown(const std::string& text) {
  std::string out;
  for (char c : text.substr(0, 80)) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7f) {
      out += c;
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", u);
      out += hex;
    }
  }
  if (text.size() > 80) out += "...";
  return out;
}

void split(const std::string& line, std::vector<std::string>& fields) {
  fields.clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string::npos ? comma : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  for (std::string& f : fields) {  // spaces around a value are not part of it
    const auto b = f.find_first_not_of(" \t");
    const auto e = f.find_last_not_of(" \t");
    f = b == std::string::npos ? std::string() : f.substr(b, e - b + 1);
  }
}

// Reads one line into `out` (without its '\n'), never holding more than `limit` characters:
// an endless line is refused as it arrives, not after it was read whole. Returns false at the
// end of the input with nothing read; `too_long` when the line passed `limit`. A read error of
// the stream (not its end) throws.
bool readBoundedLine(std::istream& in, std::string& out, std::size_t limit, bool& too_long,
                     const std::string& source) {
  out.clear();
  too_long = false;
  std::streambuf* sb = in.rdbuf();
  bool any = false;
  for (;;) {
    int c = 0;
    try {
      c = sb->sbumpc();
    } catch (...) {
      throw InputError("(file)", source + ": reading the input failed", InputError::Verbatim{});
    }
    if (c == std::char_traits<char>::eof()) {
      if (in.bad())
        throw InputError("(file)", source + ": reading the input failed", InputError::Verbatim{});
      return any;
    }
    any = true;
    if (c == '\n') return true;
    if (out.size() >= limit) {
      too_long = true;
      return true;
    }
    out.push_back(static_cast<char>(c));
  }
}

}  // namespace

ReportsCsvReader::ReportsCsvReader(std::istream& in, std::string source,
                                   const std::vector<RadarSite>& sites)
    : in_(in),
      source_(std::move(source)),
      last_time_(sites.size(), -std::numeric_limits<double>::infinity()) {
  for (std::size_t r = 0; r < sites.size(); ++r) {
    if (sites[r].measures == Measures::kAtmosphere) continue;  // not a radar: no reports
    radar_index_.emplace(sites[r].id, static_cast<RadarIndex>(r));
    radar_ids_.push_back(sites[r].id);
    third_.push_back(thirdColumn(sites[r]));
  }
  // The header: the five columns and an optional `target`, in any order.
  for (;;) {
    bool too_long = false;
    if (!readBoundedLine(in_, buffer_, kMaxCsvLineChars + 1, too_long, source_)) {
      line_ = std::max<std::int64_t>(line_, 1);
      fail("(header)", "the input is empty; the first line must be the header", "");
    }
    ++line_;
    if (!buffer_.empty() && buffer_.back() == '\r') buffer_.pop_back();
    if (too_long || buffer_.size() > kMaxCsvLineChars)
      fail("(header)", "is longer than " + std::to_string(kMaxCsvLineChars) + " characters", "");
    if (line_ == 1 && buffer_.rfind("\xef\xbb\xbf", 0) == 0) buffer_.erase(0, 3);  // a BOM
    if (buffer_.find_first_not_of(" \t") != std::string::npos) break;
  }
  split(buffer_, fields_);
  columns_ = fields_.size();
  column_of_.assign(std::size(kColumns), -1);
  for (std::size_t c = 0; c < fields_.size(); ++c) {
    bool known = false;
    for (std::size_t k = 0; k < std::size(kColumns); ++k)
      if (fields_[c] == kColumns[k]) {
        if (column_of_[k] >= 0) fail("(header)", "names a column twice", fields_[c]);
        column_of_[k] = static_cast<int>(c);
        known = true;
      }
    if (fields_[c] == "target") {
      if (target_column_ >= 0) fail("(header)", "names a column twice", fields_[c]);
      target_column_ = static_cast<int>(c);
      known = true;
    }
    if (!known)
      fail("(header)",
           "unknown column (the columns are time_s, radar, range_m, azimuth_deg, "
           "elevation_deg, height_m or flight_level (one or more), and an optional target)",
           fields_[c]);
  }
  for (std::size_t k = 0; k < kElevationColumn; ++k)
    if (column_of_[k] < 0) fail("(header)", std::string("has no ") + kColumns[k] + " column", "");
  if (column_of_[kElevationColumn] < 0 && column_of_[kHeightColumn] < 0 &&
      column_of_[kFlightLevelColumn] < 0)
    fail("(header)", "has no elevation_deg column (nor height_m, nor flight_level)", "");
}

void ReportsCsvReader::fail(const std::string& column, const std::string& what,
                            const std::string& value) const {
  std::string msg = source_ + ":" + std::to_string(line_) + ": " + column + ": " + what;
  if (!value.empty()) msg += ", got '" + shown(value) + "'";
  throw InputError(column, msg, InputError::Verbatim{});
}

double ReportsCsvReader::number(const std::string& column, const std::string& text) const {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, v);
  if (text.empty()) fail(column, "is empty; a number is required", "");
  if (ec != std::errc() || ptr != end) fail(column, "is not a number", text);
  if (!std::isfinite(v)) fail(column, "must be finite", text);
  return v;
}

bool ReportsCsvReader::readFields() {
  for (;;) {
    bool too_long = false;
    if (!readBoundedLine(in_, buffer_, kMaxCsvLineChars + 1, too_long, source_)) return false;
    ++line_;
    if (!buffer_.empty() && buffer_.back() == '\r') buffer_.pop_back();
    if (too_long || buffer_.size() > kMaxCsvLineChars)
      fail("(row)", "is longer than " + std::to_string(kMaxCsvLineChars) + " characters", "");
    if (buffer_.find_first_not_of(" \t") != std::string::npos) break;  // blank lines are skipped
  }
  split(buffer_, fields_);
  if (fields_.size() != columns_)
    fail(
        "(row)",
        "has " + std::to_string(fields_.size()) + " fields, the header " + std::to_string(columns_),
        buffer_);
  for (const std::string& f : fields_)
    if (f.find('"') != std::string::npos) fail("(row)", "quoted fields are not supported", f);
  return true;
}

const std::string& ReportsCsvReader::field(std::size_t column) const {
  return fields_[static_cast<std::size_t>(column_of_[column])];
}

RadarIndex ReportsCsvReader::readRadar() const {
  const std::string& radar = field(1);
  const auto it = radar_index_.find(radar);
  if (it == radar_index_.end()) {
    std::string ids;
    for (std::size_t r = 0; r < radar_ids_.size() && r < 8; ++r)
      ids += (r ? ", " : "") + radar_ids_[r];
    if (radar_ids_.size() > 8) ids += ", ...";
    fail("radar", "is not a radar of the sites file (" + ids + ")", radar.empty() ? "''" : radar);
  }
  return it->second;
}

Vec3 ReportsCsvReader::readPolar(RadarIndex r) const {
  const std::string& radar = radar_ids_[static_cast<std::size_t>(r)];
  const double range = number("range_m", field(2));
  const double az = number("azimuth_deg", field(3));
  if (!(std::abs(az) <= 360.0)) fail("azimuth_deg", "must be within +-360 deg", field(3));
  // The radar's own third value; the others, if the file has them, must be empty.
  const std::size_t mine = third_[static_cast<std::size_t>(r)];
  if (column_of_[mine] < 0)
    fail("(row)",
         "radar " + radar + " measures " + thirdName(mine) + " but the file has no " +
             kColumns[mine] + " column",
         buffer_);
  for (const std::size_t other : kThirdColumns)
    if (other != mine && column_of_[other] >= 0 && !field(other).empty())
      fail(kColumns[other],
           std::string("must be empty: radar ") + radar + " measures " + thirdName(mine),
           field(other));
  const std::string& third = field(mine);
  const double value = number(kColumns[mine], third);
  if (mine == kFlightLevelColumn) {  // hundreds of feet, to metres of pressure altitude
    if (!(value >= -10.0 && value <= 700.0)) fail("flight_level", "must be in [-10, 700]", third);
    return Vec3(range, wrapAngle(az * kDegToRad), value * kFlightLevelM);
  }
  if (mine == kHeightColumn) {
    if (!(std::abs(value) <= 1e6)) fail("height_m", "must be within +-1000 km", third);
    return Vec3(range, wrapAngle(az * kDegToRad), value);
  }
  // Noise takes a report of a target near the zenith past 90 deg; such a report is valid input
  // that the engine counts as outside its geometry (docs/model.md eq. 3b), not a bad row.
  if (!(std::abs(value) <= 180.0)) fail("elevation_deg", "must be within +-180 deg", third);
  return Vec3(range, wrapAngle(az * kDegToRad), value * kDegToRad);
}

std::uint64_t ReportsCsvReader::readLabel() const {
  if (target_column_ < 0) return association::kNoLabel;
  const std::string& label = fields_[static_cast<std::size_t>(target_column_)];
  if (label.size() > kMaxLabelChars)
    fail("target", "is longer than " + std::to_string(kMaxLabelChars) + " characters", label);
  for (char c : label)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      fail("target", "holds a control character", label);
  if (label.empty()) return association::kNoLabel;
  std::uint64_t v = 0;
  const auto [ptr, ec] = std::from_chars(label.data(), label.data() + label.size(), v);
  if (ec == std::errc() && ptr == label.data() + label.size() && v < kTextLabelBase) return v;
  return textLabel(label);
}

bool ReportsCsvReader::next(ReportRow& row) {
  if (!readFields()) return false;
  row.radar = readRadar();
  row.time_s = number("time_s", field(0));
  double& last = last_time_[static_cast<std::size_t>(row.radar)];
  if (row.time_s < last) {
    std::ostringstream os;
    os << "is before radar " << radar_ids_[static_cast<std::size_t>(row.radar)]
       << "'s previous report (" << last << "); rows must be in time order per radar";
    fail("time_s", os.str(), field(0));
  }
  last = row.time_s;
  row.polar = readPolar(row.radar);
  row.label = readLabel();
  row.line = line_;
  ++rows_;
  return true;
}

std::uint64_t textLabel(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;  // FNV-1a
  for (const char c : text) h = (h ^ static_cast<unsigned char>(c)) * 0x100000001b3ULL;
  h ^= h >> 33;  // splitmix64's finaliser: every bit of the text reaches the low 63
  h *= 0xff51afd7ed558ccdULL;
  h ^= h >> 33;
  h *= 0xc4ceb9fe1a85ec53ULL;
  h ^= h >> 33;
  const std::uint64_t label = kTextLabelBase | h;
  return label == association::kNoLabel ? label - 1 : label;
}

std::vector<RadarScan> readReportsCsv(std::istream& in, const std::string& source,
                                      const std::vector<RadarSite>& sites, bool* labelled) {
  ReportsCsvReader reader(in, source, sites);
  std::vector<ReportRow> rows;
  ReportRow row;
  while (reader.next(row)) {
    if (static_cast<std::int64_t>(rows.size()) >= kMaxCsvRowsInMemory)
      throw InputError("(file)",
                       source + ": has more than " + std::to_string(kMaxCsvRowsInMemory) +
                           " rows, the most read at once; stream it (--follow)",
                       InputError::Verbatim{});
    rows.push_back(row);
  }
  if (labelled) *labelled = reader.labelled();
  std::stable_sort(rows.begin(), rows.end(), [](const ReportRow& a, const ReportRow& b) {
    return a.time_s < b.time_s || (a.time_s == b.time_s && a.radar < b.radar);
  });
  std::vector<RadarScan> scans;
  for (const ReportRow& r : rows) {
    if (scans.empty() || scans.back().time_s != r.time_s || scans.back().radar != r.radar) {
      scans.emplace_back();
      scans.back().time_s = r.time_s;
      scans.back().radar = r.radar;
    }
    Report rep;
    rep.radar = r.radar;
    rep.polar = r.polar;
    scans.back().reports.push_back(rep);
    if (reader.labelled()) scans.back().labels.push_back(r.label);
  }
  return scans;
}

void writeReportsCsv(std::ostream& out, const std::vector<RadarScan>& scans,
                     const std::vector<RadarSite>& sites, bool labels) {
  bool has[std::size(kColumns)] = {};
  for (const RadarSite& site : sites)
    if (site.measures != Measures::kAtmosphere) has[thirdColumn(site)] = true;
  out << "time_s,radar,range_m,azimuth_deg";
  for (const std::size_t c : kThirdColumns)
    if (has[c]) out << "," << kColumns[c];
  out << (labels ? ",target" : "") << "\n";
  char buf[64];
  auto num = [&](double v) {
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return std::string(buf);
  };
  for (const RadarScan& s : scans)
    for (std::size_t i = 0; i < s.reports.size(); ++i) {
      const Vec3& p = s.reports[i].polar;
      const RadarSite& site = sites[static_cast<std::size_t>(s.radar)];
      const std::size_t mine = thirdColumn(site);
      out << num(s.time_s) << "," << site.id << "," << num(p[kRange]) << ","
          << num(p[kAzimuth] * kRadToDeg);
      const double third = mine == kElevationColumn     ? p[kElevation] * kRadToDeg
                           : mine == kFlightLevelColumn ? p[kHeight] / kFlightLevelM
                                                        : p[kHeight];
      for (const std::size_t c : kThirdColumns)
        if (has[c]) out << "," << (c == mine ? num(third) : std::string());
      if (labels) {
        out << ",";
        if (!s.labels.empty() && s.labels[i] != association::kNoLabel) out << s.labels[i];
      }
      out << "\n";
    }
}

bool scansTogether(const std::vector<RadarScan>& scans) {
  std::set<double> all;
  std::map<RadarIndex, std::set<double>> per_radar;
  for (const RadarScan& s : scans) {
    all.insert(s.time_s);
    per_radar[s.radar].insert(s.time_s);
  }
  std::size_t most = 0;
  for (const auto& [r, times] : per_radar) most = std::max(most, times.size());
  return per_radar.size() >= 2 && all.size() == most;
}

}  // namespace radreg::pipeline
