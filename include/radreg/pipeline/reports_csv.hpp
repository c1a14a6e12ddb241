// Radar reports as CSV: the exchange format between radreg and other trackers, and between
// `radreg simulate` and `radreg register`.
//
//   time_s,radar,range_m,azimuth_deg,elevation_deg[,target]
//   time_s,radar,range_m,azimuth_deg,height_m[,target]      (radars that measure height)
//
// One row per report. `radar` is a radar id of the sites file; azimuth is from North,
// clockwise, elevation from the horizontal, both in degrees; a radar that measures height
// (`measures: [range, azimuth, height]`) gives height_m instead, above the frame's zero. A
// network of both kinds has both columns, each row filling its radar's and leaving the other
// empty. `target` (optional) labels the
// aircraft (reports of one time with one label are the same aircraft), empty when unknown.
// Rows are in time order per radar; radars may be interleaved in any order. Every bad row is an
// error naming its line, column and value; a valid report that cannot be used (range 0, at a
// radar's zenith) goes on to be counted by the estimator with its reason.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <map>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "radreg/pipeline/pipeline.hpp"

namespace radreg::pipeline {

/// The most characters a line may have, and the longest target label.
inline constexpr std::size_t kMaxCsvLineChars = 4096;
inline constexpr std::size_t kMaxLabelChars = 64;
/// The most rows readReportsCsv() keeps in memory (a longer feed is streamed row by row).
inline constexpr std::int64_t kMaxCsvRowsInMemory = 20'000'000;

/// The label number of a label that is not a whole number below 2^63: 2^63 plus a 63-bit hash
/// of its text (FNV-1a with a final mix), never association::kNoLabel. Two texts share a number
/// with probability about n^2 / 2^64 among n labels (5e-10 for 10^5 aircraft).
std::uint64_t textLabel(std::string_view text);

/// One report row.
struct ReportRow {
  double time_s = 0.0;
  RadarIndex radar = 0;
  Vec3 polar = Vec3::Zero();  ///< range m, azimuth rad in (-pi, pi], elevation rad.
  /// The target label: a label that is a whole number below 2^63 is that number, any other
  /// text a 63-bit hash of it from 2^63 up (textLabel()), so that a reader holds no table of
  /// the labels it has seen, however many; association::kNoLabel if empty.
  std::uint64_t label = association::kNoLabel;
  std::int64_t line = 0;  ///< 1-based line in the input.
  /// The values as the file gives them: range m, azimuth deg, and the radar's third value
  /// (elevation deg, height m or flight level).
  Vec3 file = Vec3::Zero();
};

/// Reads rows one at a time (a file or a live feed).
class ReportsCsvReader {
 public:
  /// Reads the header. Throws InputError ("<source>:1: ...") if it is not the format's.
  ReportsCsvReader(std::istream& in, std::string source, const std::vector<RadarSite>& sites);
  /// The next row; false at the end of the input. Throws InputError "<source>:<line>: <column>:
  /// <what>, got '<value>'" for a bad row.
  bool next(ReportRow& row);
  /// The input has a `target` column.
  bool labelled() const { return target_column_ >= 0; }
  std::int64_t rows() const { return rows_; }

 private:
  [[noreturn]] void fail(const std::string& column, const std::string& what,
                         const std::string& value) const;
  double number(const std::string& column, const std::string& text) const;
  // The parts of next(): the next non-blank row split into fields_ (false at the end), a
  // column's field, the row's radar, polar measurement and label.
  bool readFields();
  const std::string& field(std::size_t column) const;
  RadarIndex readRadar() const;
  Vec3 readPolar(RadarIndex radar, Vec3& file) const;
  std::uint64_t readLabel() const;

  std::istream& in_;
  std::string source_;
  std::unordered_map<std::string, RadarIndex> radar_index_;
  std::vector<std::string> radar_ids_;
  std::vector<std::size_t> third_;  // per radar: the column of its third value
  std::vector<int> column_of_;      // time_s, radar, range_m, azimuth_deg, elevation_deg, height_m
  int target_column_ = -1;
  std::size_t columns_ = 0;
  std::int64_t line_ = 0;
  std::int64_t rows_ = 0;
  std::vector<double> last_time_;  // per radar
  std::string buffer_;
  std::vector<std::string> fields_;
};

/// The reports of a whole input, ordered by time, then radar (keeping each radar's row order),
/// and grouped into one RadarScan per radar and time. `labelled` tells if it had labels.
/// Throws InputError for a bad row, or past kMaxCsvRowsInMemory rows.
std::vector<RadarScan> readReportsCsv(std::istream& in, const std::string& source,
                                      const std::vector<RadarSite>& sites, bool* labelled);

/// A reports table given column by column (the Python module's numpy arrays): the CSV's
/// columns, read with the CSV's rules (each bad value an InputError "reports[<row>]: <column>:
/// <what>, got <value>", field() the column). Nothing is copied: each column is `size` values,
/// `stride` elements apart (a field of a structured array is strided).
struct ReportColumns {
  template <typename T>
  struct Column {
    const T* data = nullptr;  ///< Null: the table has no such column.
    std::ptrdiff_t stride = 1;
    T operator[](std::size_t i) const { return data[static_cast<std::ptrdiff_t>(i) * stride]; }
    explicit operator bool() const { return data != nullptr; }
  };
  std::size_t size = 0;
  /// A NaN in one of the third-value columns is an empty cell (a network of radars of both
  /// kinds fills each row's own); elevation and azimuth in degrees, as in the CSV.
  Column<double> time_s, range_m, azimuth_deg, elevation_deg, height_m, flight_level;
  /// Each row's radar: an index into radar_ids, which are radar ids of the sites.
  Column<std::int32_t> radar;
  std::vector<std::string> radar_ids;
  /// The target column, one of two forms (neither: no target column). `target_numbers`: the
  /// label numbers as int64 (as a uint64 label read as int64: -1 unknown, other negative
  /// values the labels of texts, textLabel()). `target_codes`: indices into `target_texts`,
  /// each read as a CSV's target cell (empty: unknown); -1 unknown.
  Column<std::int64_t> target_numbers;
  Column<std::int32_t> target_codes;
  std::vector<std::string> target_texts;
};

/// The rows of `columns` grouped as readReportsCsv groups a file's (ordered by time, then
/// radar, each radar's rows in order, one RadarScan per radar and time); rows must be in time
/// order per radar, as in a file. Throws InputError naming the row and the column.
std::vector<RadarScan> readReportColumns(const ReportColumns& columns,
                                         const std::vector<RadarSite>& sites, bool* labelled);

/// The label of a target cell's text: a whole number below 2^63 is that number, any other
/// text textLabel(text), the empty text association::kNoLabel. Throws InputError ("target")
/// for a text longer than kMaxLabelChars or holding a control character, naming `where`.
std::uint64_t parseTargetLabel(std::string_view text, const std::string& where);

/// A report's values as the format gives them (the inverse of the readers' conversion): range
/// m, azimuth deg, and the radar's third value (elevation deg, height m or flight level).
Vec3 fileValues(const RadarSite& site, const Vec3& polar);

/// Writes `scans` in the format, with a `target` column if `labels` (empty for
/// association::kNoLabel). Numbers are written with 17 significant digits.
void writeReportsCsv(std::ostream& out, const std::vector<RadarScan>& scans,
                     const std::vector<RadarSite>& sites, bool labels);

/// True when every time of `scans` is a scan time of the radar with the most scan times:
/// the radars scan together (reports labelled this way can go to the estimator directly).
bool scansTogether(const std::vector<RadarScan>& scans);

}  // namespace radreg::pipeline
