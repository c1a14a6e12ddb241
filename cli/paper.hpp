// `radreg paper`: the seed's sections 4.2 and 4.3 over all baselines, with CSV, figures and a
// table of final residuals beside the bounds. A campaign (cli/campaign.hpp): it runs under
// mpirun as well.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <memory>

#include "campaign.hpp"
#include "common.hpp"
#include "output.hpp"
#include "radreg/sim/campaign.hpp"
#include "radreg/sim/monte_carlo.hpp"

namespace radreg::cli {

struct PaperOptions {
  int runs = 100;
  int threads = 0;
  std::string scenario_dir;  ///< Holds paper-4.{2,3}-L{1,2,3,5,10,15}km.yaml.
  std::string out_dir = "paper-out";
  std::string python = "/usr/bin/python3";  ///< An interpreter with matplotlib.
  std::string plot_script;
  bool plots = true;
  bool quiet = false;
  CLI::Option* python_opt = nullptr;  ///< Given: checked before the runs.
};

/// Every file `runPaper` may write into its output folder.
std::vector<std::string> paperOutputNames();

/// The study's 36 Monte Carlo studies, checked: each of the twelve scenarios with the seed's
/// method (Jacobian at the fused position), its literal recipe and the dynamic estimator.
std::vector<sim::MonteCarloStudy> paperStudies(const PaperOptions& options);

/// Writes the files from the summaries of `campaign` (made of paperStudies, in their order)
/// into `out` and commits it; returns the table as plain text.
std::string writePaper(const PaperOptions& options, OutputDir& out, const sim::Campaign& campaign,
                       const std::vector<sim::MonteCarloSummary>& summaries);

/// Adds the options to `cmd`, their defaults from `data`.
void addPaperOptions(CLI::App& cmd, PaperOptions& options, const DataFiles& data);
/// Runs the study as a campaign (alone or as one rank of an MPI job, `runner` set as in
/// runCampaign) and prints its table. Throws as runCampaign.
void runPaper(PaperOptions options, const GlobalArgs& global, int* argc, char*** argv,
              std::unique_ptr<CampaignRunner>& runner);

}  // namespace radreg::cli
