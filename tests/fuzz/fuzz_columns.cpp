// libFuzzer target: a reports table given column by column (readReportColumns, what the Python
// module hands its numpy arrays to). The bytes are the table's rows, each six float64 values
// (time, range, azimuth, elevation, height, flight level), a radar code and a target; the
// first byte says which columns exist and how the target is given. Bad values must end in
// InputError and nothing else; an accepted table gives one report per row, and the same scans
// as the reports CSV of the same values.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_sites.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/pipeline/reports_csv.hpp"

namespace {

struct Row {
  double v[6];
  std::int32_t radar;
  std::int32_t code;
  std::int64_t number;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace radreg::pipeline;
  using fuzz::rows;
  static const std::vector<radreg::RadarSite> kSites = fuzz::sites();
  if (size < 1) return 0;
  const std::uint8_t flags = data[0];
  std::vector<Row> table((size - 1) / sizeof(Row));
  if (!table.empty()) std::memcpy(table.data(), data + 1, table.size() * sizeof(Row));
  ReportColumns c;
  c.size = table.size();
  const std::ptrdiff_t stride = sizeof(Row) / sizeof(double);
  ReportColumns::Column<double>* doubles[] = {&c.time_s,        &c.range_m,  &c.azimuth_deg,
                                              &c.elevation_deg, &c.height_m, &c.flight_level};
  // Bit k: column k is absent (the first three rarely).
  for (int k = 0; k < 6; ++k)
    if (!(flags & (1u << k)) && !table.empty()) *doubles[k] = {&table[0].v[k], stride};
  if (!table.empty()) c.radar = {&table[0].radar, sizeof(Row) / sizeof(std::int32_t)};
  c.radar_ids = {"R2", "R1", "R3", "R4", "R9", ""};
  if ((flags & 0xc0) == 0x40 && !table.empty()) {
    c.target_numbers = {&table[0].number, sizeof(Row) / sizeof(std::int64_t)};
  } else if ((flags & 0xc0) == 0x80 && !table.empty()) {
    c.target_codes = {&table[0].code, sizeof(Row) / sizeof(std::int32_t)};
    c.target_texts = {"7", "", "A1B2C3", "18446744073709551615", std::string("x\x01", 2)};
  }
  std::vector<RadarScan> scans;
  bool labelled = false;
  try {
    scans = readReportColumns(c, kSites, &labelled);
  } catch (const radreg::InputError&) {
    return 0;
  }
  if (rows(scans) != c.size) std::abort();
  for (const RadarScan& s : scans)
    if (labelled ? s.labels.size() != s.reports.size() : !s.labels.empty()) std::abort();
  // The CSV of the same scans reads back to them.
  std::ostringstream out;
  writeReportsCsv(out, scans, kSites, labelled);
  try {
    std::istringstream in(out.str());
    bool again = false;
    const auto back = readReportsCsv(in, "fuzz (written)", kSites, &again);
    if (rows(back) != rows(scans) || again != labelled) std::abort();
  } catch (const radreg::InputError& e) {
    std::fprintf(stderr, "an accepted table was refused as a CSV: %s\n", e.what());
    std::abort();
  }
  return 0;
}
