#include "run.hpp"

#include <spdlog/spdlog.h>

#include <array>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "output.hpp"
#include "process.hpp"
#include "radreg/report/report.hpp"

namespace radreg::cli {

namespace {

std::string pictureCsv(const std::vector<std::array<double, 5>>& rows) {
  std::ostringstream p;
  p << "time_s,x_m,y_m,z_m,tracks_fused\n";
  for (const auto& r : rows)
    p << r[0] << "," << r[1] << "," << r[2] << "," << r[3] << "," << r[4] << "\n";
  return p.str();
}

}  // namespace

void addRunOptions(CLI::App& cmd, RunArgs& a) {
  cmd.add_option("scenario", a.scenario, "Scenario file (.yaml or .json)")->required();
  addStudyOptions(&cmd, a.study);
  cmd.add_flag("--json", a.json, "Print the JSON report on stdout");
  cmd.add_option("--out", a.out,
                 "Directory to write report.json, timeseries.csv, geometry.json and map.png into");
  cmd.add_flag("--no-map", a.no_map, "With --out: no map.png");
  a.python_opt = cmd.add_option("--python", a.python, "Python interpreter with matplotlib")
                     ->capture_default_str();
}

void runRun(const RunArgs& a, const GlobalArgs& global) {
  // An interpreter that cannot run is found now, not after the whole run.
  if (*a.python_opt) checkExecutable(a.python, "--python");
  const sim::Scenario sc = loadScenarioWatched(a.scenario);
  // The options are checked under the names the user typed, before any output is made.
  const sim::MonteCarloOptions mc = studyOptions(a.study, !a.out.empty());
  // Checked before the runs, not after them.
  std::optional<OutputDir> out;
  if (!a.out.empty())
    out.emplace(a.out, "--out",
                std::vector<std::string>{"report.json", "timeseries.csv", "fused_picture.csv",
                                         "fused_picture_before.csv", "geometry.json", "map.png",
                                         "picture.png"});
  spdlog::debug("running {} runs of {}", mc.runs, sc.name);
  const auto summary = sim::runMonteCarlo(sc, mc, makeProgress(global.quiet, sc.name));
  spdlog::debug("{}", summary.briefReport());
  const auto doc = report::runJson(summary);
  if (out) {
    out->write("report.json", doc.dump(2) + "\n");
    out->write("timeseries.csv", report::timeSeriesCsv(summary));
    if (summary.association.enabled) {
      out->write("fused_picture.csv", pictureCsv(summary.association.picture_run0));
      out->write("fused_picture_before.csv", pictureCsv(summary.association.picture_before_run0));
    }
    out->write("geometry.json", report::geometryJson(sc).dump(1) + "\n");
    const std::string& script = global.data.map_plot;
    ProcessResult plot;
    if (!a.no_map) plot = runProcess({a.python, script, out->staging().string()});
    out->commit();
    if (!a.no_map && !plot.ok())
      throw std::runtime_error("plotting the map failed (" + plot.describe() + "): " + a.python +
                               " " + script +
                               " (the JSON and CSV files are written; --no-map skips it)");
  }
  if (a.json)
    std::cout << doc.dump(2) << "\n";
  else
    std::cout << report::runText(sc, summary);
}

}  // namespace radreg::cli
