// The reports CSV format (pipeline/reports_csv.*): every bad row an error that names its line,
// column and value; labels; ordering and grouping; writing and reading back.
#include "radreg/pipeline/reports_csv.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <sstream>

#include "radreg/engine/error.hpp"

namespace radreg::pipeline {
namespace {

std::vector<RadarSite> twoSites() {
  return {{"R1", Vec3(-2500, 0, 0), Vec3(50, 0.1 * kDegToRad, 0.1 * kDegToRad)},
          {"R2", Vec3(2500, 0, 0), Vec3(50, 0.1 * kDegToRad, 0.1 * kDegToRad)}};
}

std::vector<RadarScan> read(const std::string& text, bool* labelled = nullptr) {
  std::istringstream in(text);
  return readReportsCsv(in, "r.csv", twoSites(), labelled);
}

std::string errorOf(const std::string& text) {
  try {
    (void)read(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* kHeader = "time_s,radar,range_m,azimuth_deg,elevation_deg\n";

TEST(ReportsCsv, ReadsRowsOrdersThemByTimeAndGroupsThemPerRadar) {
  bool labelled = true;
  const auto scans = read(std::string(kHeader) +
                              "4,R2,40100,190,2.5\n"  // azimuth wrapped to -170
                              "4,R1,40000,-170,2\n"
                              "8,R2,50000,10,1\n"
                              "8,R1,51000,11,1\n"
                              "\n"
                              "8,R1,52000,12,1\n",
                          &labelled);
  EXPECT_FALSE(labelled);
  ASSERT_EQ(scans.size(), 4u);  // (4, R1), (4, R2), (8, R1) with 2 reports, (8, R2)
  EXPECT_EQ(scans[0].radar, 0);
  EXPECT_DOUBLE_EQ(scans[0].time_s, 4.0);
  EXPECT_NEAR(scans[1].reports[0].polar[kAzimuth], -170.0 * kDegToRad, 1e-12);
  EXPECT_EQ(scans[2].radar, 0);
  ASSERT_EQ(scans[2].reports.size(), 2u);
  EXPECT_DOUBLE_EQ(scans[2].reports[1].polar[kRange], 52000.0);  // each radar's order kept
  EXPECT_TRUE(scans[0].labels.empty());
  EXPECT_TRUE(scansTogether(scans));
  EXPECT_FALSE(scansTogether(read(std::string(kHeader) + "4,R1,1,1,1\n5,R2,1,1,1\n")));
}

TEST(ReportsCsv, LabelsAreNumbersOrTextAndEmptyIsUnknown) {
  bool labelled = false;
  const auto scans = read(
      "radar,target,time_s,elevation_deg,azimuth_deg,range_m\n"  // any column order
      "R1,7,1,1,1,1000\nR1,AF123,1,1,1,1000\nR1,,1,1,1,1000\nR2,AF123,1,1,1,1000\n"
      "R2,18446744073709551615,1,1,1,1000\n",
      &labelled);
  EXPECT_TRUE(labelled);
  ASSERT_EQ(scans.size(), 2u);
  EXPECT_EQ(scans[0].labels[0], 7u);
  EXPECT_GE(scans[0].labels[1], std::uint64_t{1} << 63);
  EXPECT_EQ(scans[0].labels[2], association::kNoLabel);
  EXPECT_EQ(scans[1].labels[0], scans[0].labels[1]);     // the same text, the same label
  EXPECT_NE(scans[1].labels[1], association::kNoLabel);  // a number too large is text
}

// Text labels are hashed, not kept in a table (a live feed of millions of labels holds no
// memory for them): the same text is always the same number, from any reader, and 10^6
// distinct texts give 10^6 distinct numbers, none of them a whole-number label or kNoLabel.
TEST(ReportsCsv, TextLabelsAreAHashOfTheirText) {
  const std::string again = "AF123";
  EXPECT_EQ(textLabel("AF123"), textLabel(again));
  EXPECT_NE(textLabel("AF123"), textLabel("AF124"));
  std::vector<std::uint64_t> seen;
  char text[16];
  for (int i = 0; i < 1000000; ++i) {
    std::snprintf(text, sizeof text, "L%d", i);
    seen.push_back(textLabel(text));
  }
  std::sort(seen.begin(), seen.end());
  EXPECT_EQ(std::adjacent_find(seen.begin(), seen.end()), seen.end());
  EXPECT_GE(seen.front(), std::uint64_t{1} << 63);
  EXPECT_LT(seen.back(), association::kNoLabel);
}

TEST(ReportsCsv, BadInputNamesLineColumnAndValue) {
  const std::string h = kHeader;
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"", {"r.csv:1:", "empty"}},
      {"time,radar,range_m,azimuth_deg,elevation_deg\n", {"r.csv:1:", "unknown column", "time"}},
      {"time_s,radar,range_m,azimuth_deg\n", {"r.csv:1:", "no elevation_deg column"}},
      {"time_s,time_s,radar,range_m,azimuth_deg,elevation_deg\n", {"twice"}},
      {h + "1,R1,1000,1\n", {"r.csv:2:", "4 fields, the header 5"}},
      {h + "1,R9,1000,1,1\n", {"r.csv:2:", "radar", "not a radar of the sites file", "R9"}},
      {h + "1,R1,10O0,1,1\n", {"r.csv:2:", "range_m", "not a number", "10O0"}},
      {h + "1,R1,,1,1\n", {"r.csv:2:", "range_m", "empty"}},
      {h + "nan,R1,1000,1,1\n", {"time_s", "must be finite", "nan"}},
      {h + "1,R1,inf,1,1\n", {"range_m", "must be finite"}},
      {h + "1,R1,1000,1,195\n", {"elevation_deg", "+-180", "195"}},
      {h + "1,R1,1000,400,1\n", {"azimuth_deg", "+-360", "400"}},
      {h + "5,R1,1000,1,1\n4,R1,1000,1,1\n", {"r.csv:3:", "time_s", "before", "time order"}},
      {h + "1,R1,\"1000\",1,1\n", {"quoted"}},
      {h + "1,R1,1000,1,1" + std::string(5000, ' ') + "\n", {"r.csv:2:", "longer than"}},
      {"time_s,radar,range_m,azimuth_deg,elevation_deg,target\n1,R1,1000,1,1,a\x01"
       "b\n",
       {"target", "control character", "\\x01"}},
  };
  for (const auto& [text, parts] : cases) {
    const std::string msg = errorOf(text);
    for (const std::string& p : parts)
      EXPECT_NE(msg.find(p), std::string::npos) << "input: " << text << "\nmessage: " << msg;
  }
}

// R2 measures height (metres in the height_m column), R1 elevation.
std::vector<RadarSite> mixedSites() {
  std::vector<RadarSite> s = twoSites();
  s[1].measures = Measures::kRangeAzimuthHeight;
  s[1].sigma[kHeight] = 150.0;
  return s;
}

std::string mixedError(const std::string& text) {
  try {
    std::istringstream in(text);
    (void)readReportsCsv(in, "r.csv", mixedSites(), nullptr);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ReportsCsv, ARadarThatMeasuresHeightGivesHeightM) {
  std::istringstream in(
      "time_s,radar,range_m,azimuth_deg,elevation_deg,height_m\n"
      "4,R1,40000,10,2,\n"
      "4,R2,40100,12,,5300.5\n");
  const auto scans = readReportsCsv(in, "r.csv", mixedSites(), nullptr);
  ASSERT_EQ(scans.size(), 2u);
  EXPECT_NEAR(scans[0].reports[0].polar[kElevation], 2 * kDegToRad, 1e-15);
  EXPECT_DOUBLE_EQ(scans[1].reports[0].polar[kHeight], 5300.5);
  // Written and read back: the same rows, each radar's own column filled.
  std::ostringstream out;
  writeReportsCsv(out, scans, mixedSites(), false);
  EXPECT_EQ(out.str().substr(0, out.str().find('\n')),
            "time_s,radar,range_m,azimuth_deg,elevation_deg,height_m");
  std::istringstream back(out.str());
  const auto again = readReportsCsv(back, "r.csv", mixedSites(), nullptr);
  EXPECT_LT((again[1].reports[0].polar - scans[1].reports[0].polar).norm(), 1e-9);
  EXPECT_DOUBLE_EQ(again[1].reports[0].polar[kHeight], 5300.5);
  // A missing column, a value in the other radar's column, a height out of bounds.
  EXPECT_NE(mixedError("time_s,radar,range_m,azimuth_deg,elevation_deg\n4,R2,40100,12,3\n")
                .find("r.csv:2: (row): radar R2 measures height but the file has no height_m"),
            std::string::npos);
  EXPECT_NE(mixedError("time_s,radar,range_m,azimuth_deg,elevation_deg,height_m\n"
                       "4,R2,40100,12,3,5000\n")
                .find("r.csv:2: elevation_deg: must be empty: radar R2 measures height, got '3'"),
            std::string::npos);
  EXPECT_NE(mixedError("time_s,radar,range_m,azimuth_deg,height_m\n4,R2,40100,12,2e6\n")
                .find("height_m: must be within +-1000 km, got '2e6'"),
            std::string::npos);
  EXPECT_NE(mixedError("time_s,radar,range_m,azimuth_deg\n")
                .find("has no elevation_deg column (nor height_m, nor flight_level)"),
            std::string::npos);
}

// A 2-D radar's flight level (hundreds of feet) is its pressure altitude in metres; an
// atmosphere block after the radars is no radar of the file.
TEST(ReportsCsv, ATwoDRadarGivesFlightLevel) {
  std::vector<RadarSite> sites = mixedSites();
  sites[1].flight_level = true;
  RadarSite atm{"atmosphere", Vec3::Zero(), Vec3::Ones()};
  atm.measures = Measures::kAtmosphere;
  sites.push_back(atm);
  std::istringstream in(
      "time_s,radar,range_m,azimuth_deg,elevation_deg,flight_level\n"
      "4,R1,40000,10,2,\n"
      "4,R2,40100,12,,350.25\n");
  const auto scans = readReportsCsv(in, "r.csv", sites, nullptr);
  ASSERT_EQ(scans.size(), 2u);
  EXPECT_DOUBLE_EQ(scans[1].reports[0].polar[kHeight], 350.25 * 30.48);
  std::ostringstream out;
  writeReportsCsv(out, scans, sites, false);
  EXPECT_EQ(out.str().substr(0, out.str().find('\n')),
            "time_s,radar,range_m,azimuth_deg,elevation_deg,flight_level");
  std::istringstream back(out.str());
  const auto again = readReportsCsv(back, "r.csv", sites, nullptr);
  EXPECT_NEAR(again[1].reports[0].polar[kHeight], 350.25 * 30.48, 1e-9);
  auto error = [&](const std::string& text) {
    try {
      std::istringstream is(text);
      (void)readReportsCsv(is, "r.csv", sites, nullptr);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_NE(error("time_s,radar,range_m,azimuth_deg,height_m\n4,R2,40100,12,5000\n")
                .find("radar R2 measures flight level but the file has no flight_level column"),
            std::string::npos);
  EXPECT_NE(error("time_s,radar,range_m,azimuth_deg,flight_level\n4,R2,40100,12,900\n")
                .find("r.csv:2: flight_level: must be in [-10, 700], got '900'"),
            std::string::npos);
  EXPECT_NE(error("time_s,radar,range_m,azimuth_deg,flight_level\n4,atmosphere,40100,12,90\n")
                .find("radar: is not a radar of the sites file"),
            std::string::npos);
}

TEST(ReportsCsv, WritesWhatItReadsBack) {
  std::vector<RadarScan> scans(2);
  scans[0].time_s = 0.1;
  scans[0].radar = 1;
  scans[0].reports.push_back({1, 0, Vec3(12345.678901234567, -3.0, 0.2)});
  scans[0].labels = {42};
  scans[1].time_s = 4.2;
  scans[1].radar = 0;
  scans[1].reports.push_back({0, 0, Vec3(99999.5, 3.1, -0.01)});
  scans[1].labels = {association::kNoLabel};
  std::ostringstream out;
  writeReportsCsv(out, scans, twoSites(), true);
  bool labelled = false;
  const auto back = read(out.str(), &labelled);
  EXPECT_TRUE(labelled);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].radar, 1);
  EXPECT_EQ(back[0].labels[0], 42u);
  EXPECT_EQ(back[1].labels[0], association::kNoLabel);
  for (int k = 0; k < 3; ++k) {  // 17 digits; degrees to radians costs at most an ulp or two
    EXPECT_NEAR(back[0].reports[0].polar[k], scans[0].reports[0].polar[k],
                4e-16 * std::abs(scans[0].reports[0].polar[k]));
    EXPECT_NEAR(back[1].reports[0].polar[k], scans[1].reports[0].polar[k],
                4e-16 * std::abs(scans[1].reports[0].polar[k]));
  }
}

// The same table as columns (the Python module's arrays), strided as a structured array's
// fields: the same scans as the file, and the same rules.
struct Table {
  struct Row {
    double t, range, az, el;
    std::int32_t radar;
    std::int64_t target;
  };
  std::vector<Row> rows;
  ReportColumns columns() const {
    ReportColumns c;
    c.size = rows.size();
    const std::ptrdiff_t stride = sizeof(Row) / sizeof(double);
    c.time_s = {&rows[0].t, stride};
    c.range_m = {&rows[0].range, stride};
    c.azimuth_deg = {&rows[0].az, stride};
    c.elevation_deg = {&rows[0].el, stride};
    c.radar = {&rows[0].radar, sizeof(Row) / sizeof(std::int32_t)};
    c.radar_ids = {"R2", "R1"};
    c.target_numbers = {&rows[0].target, sizeof(Row) / sizeof(std::int64_t)};
    return c;
  }
};

std::string columnsError(const ReportColumns& c) {
  try {
    (void)readReportColumns(c, twoSites(), nullptr);
  } catch (const InputError& e) {
    return std::string(e.field()) + " | " + e.what();
  }
  return "(no error)";
}

TEST(ReportColumns, GivesTheScansOfTheSameFile) {
  const Table t{{{4, 40100, 190, 2.5, 0, 7},
                 {4, 40000, -170, 2, 1, -1},
                 {8, 50000, 10, 1, 0, 7},
                 {8, 51000, 11, 1, 1, 8},
                 {8, 52000, 12, 1, 1, 9}}};
  bool labelled = false;
  const auto from_columns = readReportColumns(t.columns(), twoSites(), &labelled);
  EXPECT_TRUE(labelled);
  const auto from_file =
      read(std::string("time_s,radar,range_m,azimuth_deg,elevation_deg,target\n") +
           "4,R2,40100,190,2.5,7\n4,R1,40000,-170,2,\n8,R2,50000,10,1,7\n"
           "8,R1,51000,11,1,8\n8,R1,52000,12,1,9\n");
  ASSERT_EQ(from_columns.size(), from_file.size());
  for (std::size_t s = 0; s < from_file.size(); ++s) {
    EXPECT_EQ(from_columns[s].time_s, from_file[s].time_s);
    EXPECT_EQ(from_columns[s].radar, from_file[s].radar);
    EXPECT_EQ(from_columns[s].labels, from_file[s].labels);
    ASSERT_EQ(from_columns[s].reports.size(), from_file[s].reports.size());
    for (std::size_t i = 0; i < from_file[s].reports.size(); ++i)
      EXPECT_EQ(from_columns[s].reports[i].polar, from_file[s].reports[i].polar);
  }
}

TEST(ReportColumns, BadValuesNameTheRowAndTheColumn) {
  Table t{{{4, 40100, 190, 2.5, 0, 7}, {4, 40000, -170, 2, 1, -1}}};
  t.rows[1].az = 400;
  EXPECT_EQ(columnsError(t.columns()),
            "azimuth_deg | reports[1]: azimuth_deg: must be within +-360 deg, got 400");
  t.rows[1].az = 10;
  t.rows[0].el = std::nan("");
  EXPECT_EQ(columnsError(t.columns()),
            "elevation_deg | reports[0]: elevation_deg: is empty; a number is required");
  t.rows[0].el = 1;
  t.rows[1].t = std::numeric_limits<double>::infinity();
  EXPECT_EQ(columnsError(t.columns()), "time_s | reports[1]: time_s: must be finite, got inf");
  t.rows[1].t = 4;
  ReportColumns c = t.columns();
  c.radar_ids = {"R2", "R9"};
  EXPECT_EQ(columnsError(c),
            "radar | reports[1]: radar: is not a radar of the sites file (R1, R2), got 'R9'");
  c = t.columns();
  c.range_m = {};
  EXPECT_EQ(columnsError(c), "range_m | reports: range_m: the reports have no range_m column");
  c = t.columns();
  c.target_numbers = {};
  const std::int32_t codes[] = {0, 0};
  c.target_codes = {codes, 1};
  c.target_texts = {std::string("a\x01")};
  EXPECT_EQ(columnsError(c),
            "target | reports (target 'a\\x01'): target: holds a control character, got 'a\\x01'");
  Table late{{{8, 40100, 190, 2.5, 0, 7}, {4, 40000, -170, 2, 0, -1}}};
  EXPECT_EQ(
      columnsError(late.columns()),
      "time_s | reports[1]: time_s: is before radar R2's previous report (8); rows must be in "
      "time order per radar, got 4");
}

}  // namespace
}  // namespace radreg::pipeline
