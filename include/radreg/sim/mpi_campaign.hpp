// A campaign spread over the processes of an MPI job (`mpirun -np P radreg campaign ...`):
// rank 0 hands out chunks of runs as processes ask for them (dynamic load balancing: runs
// differ in cost), makes runs itself beside that, and gathers every result; each process makes
// its runs on its own threads (oneTBB). The summaries, reduced on rank 0 in study and run order,
// are those of the same campaign in one process. Built when MPI is found (RADREG_MPI); the
// header does not need MPI's.
#pragma once

#include <optional>
#include <vector>

#include "radreg/sim/campaign.hpp"

namespace radreg::sim::mpi {

/// True when an MPI launcher (mpirun, srun) started this process: its environment says so.
bool launched();

/// The job this process belongs to: MPI initialised on construction (its main thread the only
/// one that calls MPI) and finalised on destruction. One per process.
class Job {
 public:
  Job(int* argc, char*** argv);
  ~Job();
  Job(const Job&) = delete;
  Job& operator=(const Job&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Every process's `ok`, indexed by rank (a collective: every process calls it).
  std::vector<bool> gather(bool ok) const;
  /// Ends every process of the job with `code` (a fault on one rank must not leave the others
  /// waiting for it).
  [[noreturn]] void abort(int code) const;

  /// Makes the campaign's runs over all processes, each on `threads` threads (0: all cores).
  /// Rank 0 gets every study's summary; the other ranks get nothing. `progress` is called on
  /// rank 0 only. A collective: every process calls it with the same campaign.
  std::optional<std::vector<MonteCarloSummary>> run(Campaign& campaign, int threads,
                                                    const CampaignProgressFn& progress) const;

 private:
  /// A rank other than 0: runs the chunks rank 0 hands out on `own` threads.
  void work(Campaign& campaign, int threads, int own) const;
  int rank_ = 0, size_ = 1;
};

}  // namespace radreg::sim::mpi
