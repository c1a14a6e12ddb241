// `radreg campaign` and `radreg paper`: how this process takes part in a campaign (alone, or as
// one rank of an MPI job), and the campaign's summary table.
#pragma once

#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "common.hpp"
#include "radreg/sim/campaign.hpp"
#include "study.hpp"

namespace radreg::cli {

/// Thrown on the processes that did not report a failure of the campaign's set-up that another
/// process reported: they end with exit 2, silently (the message is printed once).
struct SetupFailedElsewhere : std::exception {
  const char* what() const noexcept override { return "the campaign's set-up failed"; }
};

class CampaignRunner {
 public:
  /// Joins the MPI job when an MPI launcher started this process and radreg was built with
  /// MPI; otherwise the campaign runs in this process alone. Throws InputError when launched
  /// with several processes by a radreg built without MPI (each would run the whole campaign).
  CampaignRunner(int* argc, char*** argv);
  ~CampaignRunner();

  bool distributed() const;
  /// Rank 0, or the only process: the one that writes the outputs.
  bool root() const;
  /// Runs `prepare` (reading and checking the inputs) on every process, then returns when it
  /// succeeded on all of them; else throws on every process, the lowest failing rank its own
  /// error, the others SetupFailedElsewhere. A collective under MPI.
  void setUp(const std::function<void()>& prepare);
  /// Every study's summary on the root, nothing elsewhere.
  std::optional<std::vector<sim::MonteCarloSummary>> run(
      sim::Campaign& campaign, int threads, const sim::CampaignProgressFn& progress) const;
  /// Under MPI, ends every process with `code` (a failure on one rank after the set-up); else,
  /// or when the set-up failed (every process knows, and each ends with exit 2), returns.
  void abortJob(int code) const;

 private:
  struct Job;
  std::unique_ptr<Job> job_;
  bool setup_failed_ = false;
};

/// Folder names for the scenarios' outputs: each file's stem, made unique by "-2", "-3", ...
std::vector<std::string> campaignFolders(const std::vector<std::string>& files);

/// One row per scenario and estimated bias component: its RMS error and bounds over the noise
/// sigma, and the scenario's NEES with its 95 % interval (summary.csv).
std::string campaignCsv(const std::vector<std::string>& folders,
                        const std::vector<sim::MonteCarloSummary>& summaries);
/// A line per scenario: status, NEES against its interval, the component furthest from its
/// bound.
std::string campaignText(const std::vector<std::string>& folders,
                         const std::vector<sim::MonteCarloSummary>& summaries);

struct CampaignArgs {
  std::vector<std::string> scenarios;
  std::string out;
  StudyArgs study;
  bool json = false, no_plot = false;
  std::string python = "/usr/bin/python3";
  CLI::Option* python_opt = nullptr;  ///< Given: checked before the runs.
};

void addCampaignOptions(CLI::App& cmd, CampaignArgs& args);
/// Runs the campaign, on this process alone or as one rank of an MPI job; `runner` is set
/// to this process's part in it (the caller ends the job through it on a failure). Throws
/// InputError (exit 2) naming the file, field or option of bad input, OutputError (exit 3).
void runCampaign(const CampaignArgs& args, const GlobalArgs& global, int* argc, char*** argv,
                 std::unique_ptr<CampaignRunner>& runner);

}  // namespace radreg::cli
