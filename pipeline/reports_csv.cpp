#include "radreg/pipeline/reports_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <istream>
#include <limits>
#include <optional>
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

// The format's limits on a row's values (both readers): an error text, or null when `value`
// is within them.
const char* azimuthError(double az_deg) {
  return std::abs(az_deg) <= 360.0 ? nullptr : "must be within +-360 deg";
}
const char* thirdError(std::size_t column, double value) {
  if (column == kFlightLevelColumn)
    return value >= -10.0 && value <= 700.0 ? nullptr : "must be in [-10, 700]";
  if (column == kHeightColumn) return std::abs(value) <= 1e6 ? nullptr : "must be within +-1000 km";
  // Noise takes a report of a target near the zenith past 90 deg; such a report is valid input
  // that the engine counts as outside its geometry (docs/model.md eq. 3b), not a bad row.
  return std::abs(value) <= 180.0 ? nullptr : "must be within +-180 deg";
}
// The engine's polar measurement of a row: range m, azimuth rad in (-pi, pi], and the third
// value in the engine's units (elevation rad; height or flight level as metres).
Vec3 polarOf(std::size_t column, double range, double az_deg, double third) {
  const double az = wrapAngle(az_deg * kDegToRad);
  if (column == kFlightLevelColumn) return Vec3(range, az, third * kFlightLevelM);
  if (column == kHeightColumn) return Vec3(range, az, third);
  return Vec3(range, az, third * kDegToRad);
}

// The rows of a whole input ordered by time, then radar (stable: each radar's rows in order),
// one RadarScan per radar and time.
std::vector<RadarScan> scansOfRows(std::vector<ReportRow>& rows, bool labelled) {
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
    if (labelled) scans.back().labels.push_back(r.label);
  }
  return scans;
}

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

Vec3 ReportsCsvReader::readPolar(RadarIndex r, Vec3& file) const {
  const std::string& radar = radar_ids_[static_cast<std::size_t>(r)];
  const double range = number("range_m", field(2));
  const double az = number("azimuth_deg", field(3));
  if (const char* e = azimuthError(az)) fail("azimuth_deg", e, field(3));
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
  if (const char* e = thirdError(mine, value)) fail(kColumns[mine], e, third);
  file = Vec3(range, az, value);
  return polarOf(mine, range, az, value);
}

std::uint64_t ReportsCsvReader::readLabel() const {
  if (target_column_ < 0) return association::kNoLabel;
  return parseTargetLabel(fields_[static_cast<std::size_t>(target_column_)],
                          source_ + ":" + std::to_string(line_));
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
  row.polar = readPolar(row.radar, row.file);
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

std::uint64_t parseTargetLabel(std::string_view label, const std::string& where) {
  auto fail = [&](const std::string& what) {
    throw InputError("target",
                     where + ": target: " + what + ", got '" + shown(std::string(label)) + "'",
                     InputError::Verbatim{});
  };
  if (label.size() > kMaxLabelChars)
    fail("is longer than " + std::to_string(kMaxLabelChars) + " characters");
  for (char c : label)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) fail("holds a control character");
  if (label.empty()) return association::kNoLabel;
  std::uint64_t v = 0;
  const auto [ptr, ec] = std::from_chars(label.data(), label.data() + label.size(), v);
  if (ec == std::errc() && ptr == label.data() + label.size() && v < kTextLabelBase) return v;
  return textLabel(label);
}

namespace {

// Reads a ReportColumns table row by row, with the CSV reader's rules.
class ColumnsReader {
 public:
  ColumnsReader(const ReportColumns& c, const std::vector<RadarSite>& sites)
      : c_(c), sites_(sites) {
    const ReportColumns::Column<double>* required[] = {&c.time_s, &c.range_m, &c.azimuth_deg};
    const char* names[] = {"time_s", "range_m", "azimuth_deg"};
    for (std::size_t k = 0; k < 3; ++k)
      if (!*required[k])
        failTable(names[k], "the reports have no " + std::string(names[k]) + " column");
    if (!c.radar) failTable("radar", "the reports have no radar column");
    if (!c.elevation_deg && !c.height_m && !c.flight_level)
      failTable("elevation_deg",
                "the reports have no elevation_deg column (nor height_m, nor flight_level)");
    if (c.target_numbers && c.target_codes)
      failTable("target", "give target numbers or target texts, not both");
    third_[kElevationColumn] = &c.elevation_deg;
    third_[kHeightColumn] = &c.height_m;
    third_[kFlightLevelColumn] = &c.flight_level;
    for (const std::string& id : c.radar_ids) {
      RadarIndex index = -1;
      for (std::size_t r = 0; r < sites.size(); ++r)
        if (sites[r].id == id && sites[r].measures != Measures::kAtmosphere)
          index = static_cast<RadarIndex>(r);
      site_of_.push_back(index);
    }
    for (const std::string& text : c.target_texts) {
      labels_.push_back(parseTargetLabel(text, "reports (target '" + shown(text) + "')"));
    }
    last_time_.assign(sites.size(), -std::numeric_limits<double>::infinity());
  }
  bool labelled() const { return bool(c_.target_numbers) || bool(c_.target_codes); }

  ReportRow row(std::size_t i) {
    ReportRow row;
    row.line = static_cast<std::int64_t>(i);
    row.radar = radar(i);
    row.time_s = finite(i, "time_s", c_.time_s[i]);
    double& last = last_time_[static_cast<std::size_t>(row.radar)];
    if (row.time_s < last) {
      std::ostringstream os;
      os << "is before radar " << sites_[static_cast<std::size_t>(row.radar)].id
         << "'s previous report (" << last << "); rows must be in time order per radar";
      fail(i, "time_s", os.str(), c_.time_s[i]);
    }
    last = row.time_s;
    const double range = finite(i, "range_m", c_.range_m[i]);
    const double az = finite(i, "azimuth_deg", c_.azimuth_deg[i]);
    if (const char* e = azimuthError(az)) fail(i, "azimuth_deg", e, az);
    const std::size_t mine = thirdColumn(sites_[static_cast<std::size_t>(row.radar)]);
    for (const std::size_t other : kThirdColumns)
      if (other != mine && *third_[other] && !std::isnan((*third_[other])[i]))
        fail(i, kColumns[other],
             "must be empty (NaN): radar " + sites_[static_cast<std::size_t>(row.radar)].id +
                 " measures " + thirdName(mine),
             (*third_[other])[i]);
    if (!*third_[mine])
      fail(i, kColumns[mine],
           "radar " + sites_[static_cast<std::size_t>(row.radar)].id + " measures " +
               thirdName(mine) + " but the reports have no " + kColumns[mine] + " column",
           std::nullopt);
    const double third = (*third_[mine])[i];
    if (std::isnan(third)) fail(i, kColumns[mine], "is empty; a number is required", std::nullopt);
    finite(i, kColumns[mine], third);
    if (const char* e = thirdError(mine, third)) fail(i, kColumns[mine], e, third);
    row.polar = polarOf(mine, range, az, third);
    row.file = Vec3(range, az, third);
    row.label = label(i);
    return row;
  }

 private:
  [[noreturn]] static void failTable(const std::string& column, const std::string& what) {
    throw InputError(column, "reports: " + column + ": " + what, InputError::Verbatim{});
  }
  [[noreturn]] static void fail(std::size_t i, const std::string& column, const std::string& what,
                                std::optional<double> value) {
    std::string msg = "reports[" + std::to_string(i) + "]: " + column + ": " + what;
    if (value) {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", *value);
      msg += std::string(", got ") + buf;
    }
    throw InputError(column, msg, InputError::Verbatim{});
  }
  static double finite(std::size_t i, const char* column, double v) {
    if (!std::isfinite(v)) fail(i, column, "must be finite", v);
    return v;
  }
  RadarIndex radar(std::size_t i) const {
    const std::int32_t code = c_.radar[i];
    if (code < 0 || static_cast<std::size_t>(code) >= site_of_.size())
      fail(i, "radar", "is not an index of the radar ids", code);
    const RadarIndex r = site_of_[static_cast<std::size_t>(code)];
    if (r < 0) {
      std::string ids;
      for (const RadarSite& s : sites_)
        if (s.measures != Measures::kAtmosphere) ids += (ids.empty() ? "" : ", ") + s.id;
      throw InputError("radar",
                       "reports[" + std::to_string(i) +
                           "]: radar: is not a radar of the sites file (" + ids + "), got '" +
                           shown(c_.radar_ids[static_cast<std::size_t>(code)]) + "'",
                       InputError::Verbatim{});
    }
    return r;
  }
  std::uint64_t label(std::size_t i) const {
    if (c_.target_numbers) return static_cast<std::uint64_t>(c_.target_numbers[i]);
    if (!c_.target_codes) return association::kNoLabel;
    const std::int32_t code = c_.target_codes[i];
    if (code == -1) return association::kNoLabel;
    if (code < 0 || static_cast<std::size_t>(code) >= labels_.size())
      fail(i, "target", "is not an index of the target texts", code);
    return labels_[static_cast<std::size_t>(code)];
  }

  const ReportColumns& c_;
  const std::vector<RadarSite>& sites_;
  const ReportColumns::Column<double>* third_[std::size(kColumns)] = {};
  std::vector<RadarIndex> site_of_;
  std::vector<std::uint64_t> labels_;
  std::vector<double> last_time_;
};

}  // namespace

std::vector<RadarScan> readReportColumns(const ReportColumns& columns,
                                         const std::vector<RadarSite>& sites, bool* labelled) {
  ColumnsReader reader(columns, sites);
  if (static_cast<std::int64_t>(columns.size) > kMaxCsvRowsInMemory)
    throw InputError("reports",
                     "reports: has " + std::to_string(columns.size) + " rows, more than the " +
                         std::to_string(kMaxCsvRowsInMemory) + " read at once",
                     InputError::Verbatim{});
  std::vector<ReportRow> rows;
  rows.reserve(columns.size);
  for (std::size_t i = 0; i < columns.size; ++i) rows.push_back(reader.row(i));
  if (labelled) *labelled = reader.labelled();
  return scansOfRows(rows, reader.labelled());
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
  return scansOfRows(rows, reader.labelled());
}

Vec3 fileValues(const RadarSite& site, const Vec3& polar) {
  const std::size_t mine = thirdColumn(site);
  const double third = mine == kElevationColumn     ? polar[kElevation] * kRadToDeg
                       : mine == kFlightLevelColumn ? polar[kHeight] / kFlightLevelM
                                                    : polar[kHeight];
  return Vec3(polar[kRange], polar[kAzimuth] * kRadToDeg, third);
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
      const Vec3 v = fileValues(site, p);
      out << num(s.time_s) << "," << site.id << "," << num(v[0]) << "," << num(v[1]);
      for (const std::size_t c : kThirdColumns)
        if (has[c]) out << "," << (c == mine ? num(v[2]) : std::string());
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
