#include "generate.hpp"

#include <cctype>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>

#include "common.hpp"
#include "output.hpp"
#include "radreg/sim/scenario_io.hpp"
#include "radreg/sim/sweep.hpp"

namespace radreg::cli {

std::pair<CLI::App*, CLI::App*> addGenerateCommands(CLI::App& gen, GridArgs& g, SweepArgs& s) {
  auto* grid = gen.add_subcommand("grid", "A grid of radars with random targets");
  gen.require_subcommand(1);
  grid->add_option("--radars", g.grid.radars, "Number of radars")->capture_default_str();
  grid->add_option("--targets", g.grid.targets, "Number of targets")->capture_default_str();
  grid->add_option("--spacing-km", g.spacing_km, "Grid spacing")->capture_default_str();
  grid->add_option("--coverage-km", g.coverage_km, "Radar coverage (max range)")
      ->capture_default_str();
  grid->add_option("--duration", g.grid.duration_s, "Duration, s")->capture_default_str();
  grid->add_option("--seed", g.grid.seed, "Seed")->capture_default_str();
  grid->add_option("--out", g.out, "Output file (.yaml)")->required();
  grid->add_option("--wgs84", g.wgs84,
                   "LAT LON: the grid on the WGS-84 ellipsoid, its first radar at (LAT, LON) deg, "
                   "every radar in its own tangent plane, targets on great circles")
      ->expected(2);
  auto* sweep = gen.add_subcommand(
      "sweep", "A family of scenario files from a base scenario and a grid of parameters");
  sweep->add_option("base", s.base, "Base scenario file (.yaml or .json)")->required();
  sweep
      ->add_option("--param", s.params,
                   "NAME=V1,V2,... or NAME=FROM:TO:STEP, repeatable (every combination): "
                   "baseline_km, duration_s, period_s, seed, sigma_range_m, sigma_azimuth_deg, "
                   "sigma_elevation_deg, sigma_height_m, bias_range_m, bias_azimuth_deg, "
                   "bias_elevation_deg, bias_height_m, bias_range_gain, bias_time_offset_s, "
                   "clutter_per_scan, detection_probability; a radar's on every radar, or on one "
                   "as ID.NAME (R2.bias_azimuth_deg=0.1,0.3)")
      ->required();
  sweep->add_option("--out", s.out, "Folder to write the scenario files into")->required();
  return {grid, sweep};
}

void runGrid(GridArgs a) {
  sim::GridOptions& go = a.grid;
  go.spacing_m = a.spacing_km * 1000.0;
  go.coverage_m = a.coverage_km * 1000.0;
  if (!a.wgs84.empty()) {
    go.wgs84_origin = pipeline::Geodetic{a.wgs84[0], a.wgs84[1], 0.0};
    try {
      go.wgs84_origin->validate("--wgs84");
    } catch (const InputError& e) {
      throw InputError("--wgs84", e.what(), InputError::Verbatim{});
    }
  }
  try {
    go.validate();
  } catch (const InputError& e) {
    static const std::map<std::string, std::string> kOption = {{"spacing_m", "--spacing-km"},
                                                               {"coverage_m", "--coverage-km"},
                                                               {"duration_s", "--duration"}};
    const auto it = kOption.find(e.field());
    throw underOption(e, it != kOption.end() ? it->second : optionName(e.field()));
  }
  checkOutputFile(a.out, "--out");
  const auto sc = sim::gridScenario(go);
  writeFileAtomic(a.out, sim::toYaml(sc));
  std::cout << "Wrote " << a.out << ": " << sc.radars.size() << " radars, " << sc.targets.size()
            << " targets\n";
}

void runSweep(const SweepArgs& a) {
  const sim::Scenario base = loadScenarioWatched(a.base);
  std::vector<sim::SweepAxis> axes;
  for (const std::string& p : a.params) axes.push_back(sim::parseSweepAxis(p, "--param"));
  std::vector<sim::SweepPoint> points;
  try {
    points = sim::sweepScenarios(base, axes);
  } catch (const InputError& e) {
    throw InputError("--param", std::string("--param: ") + e.what(), InputError::Verbatim{});
  }
  const std::filesystem::path dir(a.out);
  std::error_code ec;
  if (std::filesystem::exists(dir) && !std::filesystem::is_directory(dir))
    throw InputError("--out", "'" + a.out + "' exists and is not a folder");
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError("--out", "cannot create '" + a.out + "': " + ec.message());
  // Every file is named and checked before the first is written: two points of one name (a
  // value given twice) would write one file and count two.
  std::vector<std::filesystem::path> paths;
  std::set<std::string> seen;
  for (const auto& p : points) {
    std::string file = p.name;
    for (char& c : file)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.'))
        c = '_';
    if (!seen.insert(file).second)
      throw InputError("--param", "two scenarios of the sweep would both be named '" + file +
                                      ".yaml' (a value given twice?)");
    paths.push_back(checkOutputFile(dir / (file + ".yaml"), "--out"));
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    writeFileAtomic(paths[i], sim::toYaml(points[i].scenario));
    std::cout << paths[i].string() << "\n";
  }
  std::cerr << "Wrote " << points.size() << " scenarios into " << a.out << "\n";
}

}  // namespace radreg::cli
