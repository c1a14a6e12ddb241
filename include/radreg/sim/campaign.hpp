// A campaign: many Monte Carlo studies (scenarios, each with its options) whose runs are made
// together, on the threads of one process or spread over the processes of an MPI job
// (sim/mpi_campaign.hpp). Every study's summary is the one `runMonteCarlo` gives for it alone.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "radreg/sim/monte_carlo.hpp"

namespace radreg::sim {

/// Called with the runs finished so far and the campaign's total (from one thread at a time).
using CampaignProgressFn = std::function<void(std::int64_t done, std::int64_t total)>;

/// The runs of all studies as one list of tasks: study 0's runs in run order, then study 1's,
/// and so on. Task t is (study, run).
class Campaign {
 public:
  /// The studies were checked when they were made (MonteCarloStudy's constructor).
  explicit Campaign(std::vector<MonteCarloStudy> studies);

  int studies() const { return static_cast<int>(studies_.size()); }
  const MonteCarloStudy& study(int i) const { return studies_[static_cast<std::size_t>(i)]; }
  MonteCarloStudy& study(int i) { return studies_[static_cast<std::size_t>(i)]; }
  std::int64_t tasks() const { return first_task_.back(); }
  /// (study, run) of task t.
  std::pair<int, int> task(std::int64_t t) const;

  /// Makes tasks [begin, end) on `threads` threads (0: all cores, 1: the serial path), each
  /// run's result kept in its study. `progress` is called after each run with the runs done
  /// in this call. Different processes may make different ranges of one campaign.
  void run(std::int64_t begin, std::int64_t end, int threads,
           const std::function<void(std::int64_t done)>& progress = {});
  /// All tasks in this process.
  void runAll(int threads, const CampaignProgressFn& progress = {});

  /// The results of tasks [begin, end) (all made) as bytes for `unpack` in another process's
  /// campaign of the same studies.
  std::string pack(std::int64_t begin, std::int64_t end) const;
  /// Takes results written by `pack`; throws Error if the bytes are not such results.
  void unpack(std::string_view bytes);

  /// Takes the summary of every study whose runs are all made and frees its results, in study
  /// order (a campaign over MPI does it as results come, so that rank 0 holds only the
  /// studies under way). From one thread at a time; others may make runs meanwhile.
  void reduceCompleted();
  /// Every study's summary, in study order (every task made): those reduceCompleted took, and
  /// the others' now, with their bounds, on `threads` threads, one study per task.
  std::vector<MonteCarloSummary> summaries(int threads);

 private:
  std::vector<MonteCarloStudy> studies_;
  std::vector<std::optional<MonteCarloSummary>> reduced_;
  std::size_t next_to_reduce_ = 0;        // reduceCompleted goes in study order from here
  std::vector<std::int64_t> first_task_;  // studies + 1 entries: study i's tasks start here
};

/// The size of the next chunk of tasks handed to a process (guided self-scheduling): a share
/// of what is left that shrinks as the campaign ends, so that processes finish together when
/// runs differ in cost; at least `threads` (the process's threads have a run each) and at
/// most 16 runs per thread (progress stays visible, one message stays small).
std::int64_t chunkSize(std::int64_t remaining, int processes, int threads);

}  // namespace radreg::sim
