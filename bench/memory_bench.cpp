// Peak memory against input size, for what `radreg register` reads whole: a reports CSV, an
// ASTERIX recording and a saved state, three sizes each. Each input is made by the tool itself
// (simulate, generate, register --state-out) and then registered in a process of its own, whose
// peak resident memory (getrusage's ru_maxrss) is read when it exits.
//
// Prints, per kind, the peak at each size and the slope between sizes (bytes of memory per
// byte of input, and per report), and whether memory grows linearly: the two slopes agree
// within a factor of 1.5. Run from the build folder: bench/memory_bench [--quick].
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "tool_runner.hpp"

namespace fs = std::filesystem;
using radreg::test::runArgv;
using radreg::test::ToolResult;

namespace {

struct Point {
  double input_bytes = 0.0;
  double reports = 0.0;
  double peak_bytes = 0.0;
};

fs::path work() {
  const fs::path d =
      fs::temp_directory_path() / ("radreg_memory_bench_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

ToolResult tool(std::vector<std::string> args) {
  args.insert(args.begin(), RADREG_TOOL);
  ToolResult r = runArgv(args, 600.0);
  if (r.status != 0)
    std::fprintf(stderr, "memory_bench: %s failed:\n%s\n", args[1].c_str(), r.out.c_str());
  return r;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The CSV `rows` (header first) `copies` times, each copy `shift_s` later than the one before.
void writeCopies(const std::vector<std::string>& rows, int copies, double shift_s,
                 const fs::path& out_path) {
  std::ofstream out(out_path);
  out << rows[0] << "\n";
  char time[64];
  for (int c = 0; c < copies; ++c)
    for (std::size_t i = 1; i < rows.size(); ++i) {
      const std::size_t comma = rows[i].find(',');
      std::snprintf(time, sizeof time, "%.17g", std::stod(rows[i].substr(0, comma)) + c * shift_s);
      out << time << rows[i].substr(comma) << "\n";
    }
}

void report(const char* kind, const std::vector<Point>& pts) {
  std::printf("%s\n  %14s %12s %12s\n", kind, "input (MB)", "reports", "peak (MB)");
  for (const Point& p : pts)
    std::printf("  %14.1f %12.0f %12.1f\n", p.input_bytes / 1e6, p.reports, p.peak_bytes / 1e6);
  double s[2] = {0, 0}, per_report[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const double d_in = pts[k + 1].input_bytes - pts[k].input_bytes;
    const double d_peak = pts[k + 1].peak_bytes - pts[k].peak_bytes;
    s[k] = d_peak / d_in;
    const double d_rep = pts[k + 1].reports - pts[k].reports;
    per_report[k] = d_rep > 0 ? d_peak / d_rep : 0.0;
  }
  const double ratio = s[1] / s[0];
  std::printf("  slope: %.2f then %.2f bytes per input byte", s[0], s[1]);
  if (per_report[0] > 0)
    std::printf(" (%.0f then %.0f bytes per report)", per_report[0], per_report[1]);
  std::printf("; %s\n\n", ratio > 1.0 / 1.5 && ratio < 1.5 ? "linear" : "NOT linear");
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::string(argv[1]) == "--quick";
  const fs::path dir = work();
  const std::string sites = RADREG_BENCH_SCENARIO_DIR "/network-wgs84-6.yaml";
  const std::vector<int> copies = quick ? std::vector<int>{2, 4, 8} : std::vector<int>{8, 16, 32};

  // Reports CSV, read whole (batch): the rows and their scans are kept until registered.
  {
    const fs::path one = dir / "one.csv";
    if (tool({"simulate", sites, "--labels", "--reports", one.string()}).status != 0) return 1;
    std::vector<std::string> rows;
    {
      std::ifstream in(one);
      for (std::string line; std::getline(in, line);) rows.push_back(line);
    }
    std::vector<Point> pts;
    for (int c : copies) {
      const fs::path f = dir / "copies.csv";
      writeCopies(rows, c, 1000.0, f);
      const ToolResult r = tool({"register", "--sites", sites, f.string(), "--no-map"});
      if (r.status != 0) return 1;
      pts.push_back({static_cast<double>(fs::file_size(f)),
                     static_cast<double>(c) * static_cast<double>(rows.size() - 1),
                     static_cast<double>(r.max_rss_kb) * 1024.0});
    }
    report("reports CSV (register, batch, labels)", pts);
  }
  // ASTERIX, read unit by unit: only the plots used are kept.
  {
    const fs::path one = dir / "one.ast";
    const ToolResult sim = tool({"simulate", sites, "--labels", "--asterix", one.string()});
    if (sim.status != 0) return 1;
    const std::string bytes = slurp(one);
    // The plots of one recording: the tool's own count ("Wrote ...: N CAT048 plots").
    const auto at = sim.out.find(": ");
    const double plots = at == std::string::npos ? 0.0 : std::stod(sim.out.substr(at + 2));
    std::vector<Point> pts;
    for (int c : copies) {
      const fs::path f = dir / "copies.ast";
      {
        std::ofstream out(f, std::ios::binary);
        for (int k = 0; k < c; ++k) out << bytes;
      }
      const ToolResult r = tool({"register", "--sites", sites, "--asterix", f.string(), "--no-map",
                                 "--estimator", "dynamic"});
      if (r.status != 0) return 1;
      pts.push_back({static_cast<double>(fs::file_size(f)), c * plots,
                     static_cast<double>(r.max_rss_kb) * 1024.0});
    }
    report("ASTERIX CAT048 (register --asterix, every plot used)", pts);
  }
  // A saved state of the dynamic estimator over 8 radars and T targets (their filters and stored
  // reports), restored and given one more scan.
  {
    std::vector<Point> pts;
    for (int targets : quick ? std::vector<int>{100, 200, 400} : std::vector<int>{200, 400, 800}) {
      const fs::path grid = dir / "grid.yaml", csv = dir / "grid.csv", state = dir / "grid.json",
                     empty = dir / "one_row.csv";
      if (tool({"generate", "grid", "--radars", "8", "--targets", std::to_string(targets), "--out",
                grid.string()})
              .status != 0)
        return 1;
      if (tool({"simulate", grid.string(), "--labels", "--reports", csv.string(), "--seed", "1"})
              .status != 0)
        return 1;
      if (tool({"register", "--sites", grid.string(), csv.string(), "--no-map", "--estimator",
                "dynamic", "--state-out", state.string()})
              .status != 0)
        return 1;
      {  // the header and the first scan (a scan the state has seen is out of time order and
         // counted: the
        // memory is the restore's)
        std::ifstream in(csv);
        std::ofstream out(empty);
        std::string line, first_time;
        std::getline(in, line);
        out << line << "\n";
        while (std::getline(in, line)) {
          const std::string t = line.substr(0, line.find(','));
          if (first_time.empty()) first_time = t;
          if (t != first_time) break;
          out << line << "\n";
        }
      }
      const ToolResult r = tool({"register", "--sites", grid.string(), empty.string(), "--no-map",
                                 "--estimator", "dynamic", "--state-in", state.string()});
      if (r.status != 0) return 1;
      pts.push_back({static_cast<double>(fs::file_size(state)), 0.0,
                     static_cast<double>(r.max_rss_kb) * 1024.0});
    }
    report("saved state (register --state-in, dynamic estimator, 8 radars, growing targets)", pts);
  }
  fs::remove_all(dir);
  return 0;
}
