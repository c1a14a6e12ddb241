#include "radreg/sim/mpi_campaign.hpp"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <climits>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <mutex>
#include <string>
#include <thread>

#include "radreg/engine/error.hpp"
#include "radreg/graph/executor.hpp"

namespace radreg::sim::mpi {
namespace {

constexpr int kTagAsk = 1;   // worker -> rank 0: the chunk it finished, its results, its threads
constexpr int kTagWork = 2;  // rank 0 -> worker: the next chunk [begin, end); empty: stop

// Rank 0 polls for requests between sleeps instead of blocking in MPI_Recv, whose busy wait
// would take a core from the runs; a chunk is many runs, so the wait is small beside it.
constexpr auto kPoll = std::chrono::milliseconds(2);

// The header of an ask: the chunk [begin, end) whose results follow, and the asker's threads.
struct Ask {
  std::int64_t begin = 0, end = 0, threads = 1;
};

std::string askBytes(const Ask& a) {
  std::string out(sizeof(Ask), '\0');
  std::memcpy(out.data(), &a, sizeof(Ask));
  return out;
}

void check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw Error(std::string("MPI: ") + what + " failed");
}

int threadsOf(int threads) {
  return threads == 0 ? graph::makeExecutor(0)->concurrency() : threads;
}

// Test hook: the rank named by RADREG_CAMPAIGN_KILL_RANK dies (SIGKILL) when its first chunk
// comes, as a process lost with its node would; the job must then end, not hang.
void maybeDie(int rank) {
  const char* v = std::getenv("RADREG_CAMPAIGN_KILL_RANK");
  if (v != nullptr && std::atoi(v) == rank) std::raise(SIGKILL);
}

}  // namespace

bool launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v) != nullptr) return true;
  return false;
}

Job::Job(int* argc, char*** argv) {
  int provided = 0;
  check(MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  if (provided < MPI_THREAD_FUNNELED) throw Error("MPI: no MPI_THREAD_FUNNELED support");
  // Errors return codes (turned into exceptions, then abort()) rather than killing the job
  // with MPI's own message first.
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Job::~Job() { MPI_Finalize(); }

std::vector<bool> Job::gather(bool ok) const {
  int mine = ok ? 1 : 0;
  std::vector<int> all(static_cast<std::size_t>(size_), 0);
  check(MPI_Allgather(&mine, 1, MPI_INT, all.data(), 1, MPI_INT, MPI_COMM_WORLD), "MPI_Allgather");
  return std::vector<bool>(all.begin(), all.end());
}

void Job::abort(int code) const {
  std::cerr.flush();
  MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);  // MPI_Abort does not return; if it did, this process still ends
}

void Job::work(Campaign& campaign, int threads, int own) const {
  // A worker asks rank 0 for a chunk, sending the last chunk's results with the request, until
  // it is given an empty one.
  Ask ask;
  ask.threads = own;
  std::string msg = askBytes(ask);
  for (;;) {
    if (msg.size() > static_cast<std::size_t>(INT_MAX))
      throw Error("MPI: a chunk's results are over 2 GiB; make the runs fewer per scenario");
    check(MPI_Send(msg.data(), static_cast<int>(msg.size()), MPI_BYTE, 0, kTagAsk, MPI_COMM_WORLD),
          "MPI_Send");
    std::int64_t chunk[2] = {0, 0};
    check(MPI_Recv(chunk, 2, MPI_INT64_T, 0, kTagWork, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
          "MPI_Recv");
    if (chunk[0] == chunk[1]) return;
    maybeDie(rank_);
    campaign.run(chunk[0], chunk[1], threads);
    ask.begin = chunk[0];
    ask.end = chunk[1];
    msg = askBytes(ask) + campaign.pack(chunk[0], chunk[1]);
  }
}

std::optional<std::vector<MonteCarloSummary>> Job::run(Campaign& campaign, int threads,
                                                       const CampaignProgressFn& progress) const {
  const std::int64_t total = campaign.tasks();
  const int own = threadsOf(threads);
  if (rank_ != 0) {
    work(campaign, threads, own);
    return std::nullopt;
  }

  // Rank 0: the task cursor is shared by its own runner thread and the requests it serves.
  std::mutex mu;
  std::int64_t next = 0;
  std::atomic<bool> failed{false};  // a fault on this rank: hand out nothing more
  auto take = [&](int asker_threads) {
    std::lock_guard<std::mutex> lock(mu);
    if (failed) return std::pair<std::int64_t, std::int64_t>{next, next};
    const std::int64_t n = chunkSize(total - next, size_, asker_threads);
    const std::int64_t b = next;
    next += n;
    return std::pair<std::int64_t, std::int64_t>{b, b + n};
  };
  std::atomic<std::int64_t> local_done{0};
  std::atomic<bool> local_finished{false};
  std::exception_ptr local_error;
  std::thread local([&] {
    try {
      maybeDie(0);
      for (;;) {
        const auto [b, e] = take(own);
        if (b == e) break;
        campaign.run(b, e, threads, [&](std::int64_t) { ++local_done; });
      }
    } catch (...) {
      local_error = std::current_exception();
    }
    local_finished = true;
  });
  std::int64_t remote_done = 0, shown = -1;
  int active = size_ - 1;
  std::string buf;
  try {
    while (active > 0 || !local_finished) {
      int flag = 0;
      MPI_Status st;
      check(MPI_Iprobe(MPI_ANY_SOURCE, kTagAsk, MPI_COMM_WORLD, &flag, &st), "MPI_Iprobe");
      if (flag) {
        int count = 0;
        check(MPI_Get_count(&st, MPI_BYTE, &count), "MPI_Get_count");
        buf.resize(static_cast<std::size_t>(count));
        check(MPI_Recv(buf.data(), count, MPI_BYTE, st.MPI_SOURCE, kTagAsk, MPI_COMM_WORLD,
                       MPI_STATUS_IGNORE),
              "MPI_Recv");
        Ask ask;
        if (buf.size() < sizeof(Ask)) throw Error("MPI: a short request");
        std::memcpy(&ask, buf.data(), sizeof(Ask));
        // Another thread makes other runs meanwhile: results go to their own slots.
        campaign.unpack(std::string_view(buf).substr(sizeof(Ask)));
        remote_done += ask.end - ask.begin;
        const auto [b, e] = take(static_cast<int>(std::clamp<std::int64_t>(ask.threads, 1, 4096)));
        std::int64_t work[2] = {b, e};
        check(MPI_Send(work, 2, MPI_INT64_T, st.MPI_SOURCE, kTagWork, MPI_COMM_WORLD), "MPI_Send");
        if (b == e) --active;
      } else {
        std::this_thread::sleep_for(kPoll);
      }
      campaign.reduceCompleted();  // rank 0 keeps only the studies under way
      const std::int64_t now = local_done + remote_done;
      if (progress && now != shown) progress(shown = now, total);
      if (local_finished && local_error) break;
    }
  } catch (...) {
    failed = true;  // the runner thread stops after its current chunk, not at the end
    local.join();
    throw;
  }
  local.join();
  if (local_error) std::rethrow_exception(local_error);
  return campaign.summaries(threads);
}

}  // namespace radreg::sim::mpi
