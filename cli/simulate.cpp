#include "simulate.hpp"

#include <spdlog/spdlog.h>

#include <iostream>
#include <sstream>

#include "common.hpp"
#include "output.hpp"
#include "radreg/pipeline/asterix.hpp"
#include "radreg/pipeline/reports_csv.hpp"
#include "radreg/sim/asterix_writer.hpp"
#include "radreg/sim/monte_carlo.hpp"

namespace radreg::cli {

void addSimulateOptions(CLI::App& cmd, SimulateArgs& a) {
  cmd.add_option("scenario", a.scenario, "Scenario file (.yaml or .json)")->required();
  cmd.add_option("--reports", a.reports, "Output CSV file, or - for standard output");
  cmd.add_option("--asterix", a.asterix,
                 "Output ASTERIX recording: CAT048 plots (every radar needs sac_sic), with "
                 "Mode S addresses for real targets, and CAT021 ADS-B reports of the "
                 "cooperative targets");
  cmd.add_option("--asterix-framing", a.framing,
                 "raw (a concatenation of data blocks) or final (each block in an envelope "
                 "with its time, as recorders write)")
      ->check(CLI::IsMember({"raw", "final"}))
      ->capture_default_str();
  cmd.add_flag("--labels", a.labels,
               "Add a target column (the scenario target's index; empty for clutter): the data "
               "`run --association truth` uses; without it, the data of `run --association "
               "estimated`");
  a.seed = cmd.add_option("--seed", a.seed_text,
                          "Seed of the study, 0 .. 2^64-1 (default: the scenario's); the "
                          "reports are those of its run 0");
}

void runSimulate(const SimulateArgs& a) {
  if (a.reports.empty() && a.asterix.empty())
    throw InputError("--reports", "give --reports FILE.csv, --asterix FILE, or both");
  if (!a.reports.empty() && a.reports != "-") checkOutputFile(a.reports, "--reports");
  if (!a.asterix.empty()) checkOutputFile(a.asterix, "--asterix");
  const sim::Scenario sc = loadScenarioWatched(a.scenario);
  const std::uint64_t seed = *a.seed ? parseSeed(a.seed_text, "--seed") : sc.seed;
  const std::uint64_t run_seed = sim::runSeed(seed, 0);
  const AdditivePolarBias model;
  const std::vector<pipeline::RadarScan> scans =
      sim::simulatedReports(sc, model, run_seed, a.labels);
  bool cooperative = false;
  for (const auto& t : sc.targets) cooperative = cooperative || t.reference_sigma_m > 0.0;
  if (!a.asterix.empty()) {
    // Real targets carry their Mode S address whatever --labels says (the scans hold the
    // truth labels either way): a recording has them.
    const auto rec =
        sim::asterixRecording(sc, scans, sim::simulatedReferences(sc, model, run_seed));
    const std::vector<std::uint8_t> out =
        a.framing == "final" ? pipeline::asterix::wrapFinal(rec.bytes) : rec.bytes;
    writeFileAtomic(a.asterix, std::string(out.begin(), out.end()));
    std::cerr << "Wrote " << a.asterix << ": " << rec.plots << " CAT048 plots of "
              << sc.radars.size() << " radars and " << rec.adsb
              << " CAT021 ADS-B reports (run 0 of seed " << seed << ")\n";
  }
  if (a.reports.empty()) return;
  if (cooperative)
    spdlog::warn(
        "the cooperative targets' own position reports are not written (the CSV holds radar "
        "reports only)");
  std::ostringstream csv;
  pipeline::writeReportsCsv(csv, scans, sc.sites(), a.labels);
  std::size_t n = 0;
  for (const auto& s : scans) n += s.reports.size();
  if (a.reports == "-") {
    std::cout << csv.str();
  } else {
    writeFileAtomic(a.reports, csv.str());
    std::cerr << "Wrote " << a.reports << ": " << n << " reports of " << sc.radars.size()
              << " radars (run 0 of seed " << seed << ")\n";
  }
}

}  // namespace radreg::cli
