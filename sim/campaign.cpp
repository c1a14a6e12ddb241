#include "radreg/sim/campaign.hpp"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cstring>
#include <mutex>

#include "radreg/engine/error.hpp"
#include "radreg/graph/executor.hpp"

namespace radreg::sim {
namespace {

// Runs f(i) for i in [begin, end) on `threads` threads, the serial path for one.
template <typename F>
void forEach(std::int64_t begin, std::int64_t end, int threads, F f) {
  if (end <= begin) return;
  // Grain 1: a run is milliseconds to seconds of work, and runs differ in cost.
  graph::makeExecutor(threads)->forRange(static_cast<std::size_t>(end - begin), 1,
                                         [&](std::size_t b, std::size_t e) {
                                           for (std::size_t i = b; i < e; ++i)
                                             f(begin + static_cast<std::int64_t>(i));
                                         });
}

void putInt(std::string& out, std::int64_t v) {
  char b[sizeof v];
  std::memcpy(b, &v, sizeof v);
  out.append(b, sizeof v);
}

std::int64_t getInt(std::string_view in, std::size_t& pos) {
  std::int64_t v = 0;
  if (in.size() - pos < sizeof v) throw Error("campaign results: the message ends early");
  std::memcpy(&v, in.data() + pos, sizeof v);
  pos += sizeof v;
  return v;
}

}  // namespace

Campaign::Campaign(std::vector<MonteCarloStudy> studies)
    : studies_(std::move(studies)), reduced_(studies_.size()) {
  first_task_.push_back(0);
  for (const MonteCarloStudy& s : studies_) first_task_.push_back(first_task_.back() + s.runs());
}

std::pair<int, int> Campaign::task(std::int64_t t) const {
  assert(t >= 0 && t < tasks());
  const auto it = std::upper_bound(first_task_.begin(), first_task_.end(), t);
  const auto i = static_cast<std::size_t>(it - first_task_.begin() - 1);
  return {static_cast<int>(i), static_cast<int>(t - first_task_[i])};
}

void Campaign::run(std::int64_t begin, std::int64_t end, int threads,
                   const std::function<void(std::int64_t)>& progress) {
  std::atomic<std::int64_t> done{0};
  std::mutex mu;  // progress is called from one thread at a time
  forEach(begin, end, threads, [&](std::int64_t t) {
    const auto [s, k] = task(t);
    studies_[static_cast<std::size_t>(s)].run(k);
    const std::int64_t n = ++done;
    if (progress) {
      std::lock_guard<std::mutex> lock(mu);
      progress(n);
    }
  });
}

void Campaign::runAll(int threads, const CampaignProgressFn& progress) {
  const std::int64_t total = tasks();
  std::int64_t shown = 0;
  run(0, total, threads, [&](std::int64_t n) {
    shown = std::max(shown, n);
    if (progress) progress(shown, total);
  });
}

std::string Campaign::pack(std::int64_t begin, std::int64_t end) const {
  std::string out;
  for (std::int64_t t = begin; t < end;) {
    const auto [s, k0] = task(t);
    const std::int64_t stop = std::min(end, first_task_[static_cast<std::size_t>(s) + 1]);
    std::vector<int> ks;
    for (std::int64_t u = t; u < stop; ++u) ks.push_back(k0 + static_cast<int>(u - t));
    const std::string bytes = study(s).pack(ks);
    putInt(out, s);
    putInt(out, static_cast<std::int64_t>(bytes.size()));
    out += bytes;
    t = stop;
  }
  return out;
}

void Campaign::unpack(std::string_view bytes) {
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    const std::int64_t s = getInt(bytes, pos), n = getInt(bytes, pos);
    if (s < 0 || s >= studies())
      throw Error("campaign results: study " + std::to_string(s) + " of " +
                  std::to_string(studies()));
    if (n < 0 || static_cast<std::uint64_t>(n) > bytes.size() - pos)
      throw Error("campaign results: a part of " + std::to_string(n) +
                  " bytes is longer than the message");
    studies_[static_cast<std::size_t>(s)].unpack(bytes.substr(pos, static_cast<std::size_t>(n)));
    pos += static_cast<std::size_t>(n);
  }
}

void Campaign::reduceCompleted() {
  // In study order, stopping at the first one under way: chunks are handed out in task
  // order, so the studies complete about in that order.
  while (next_to_reduce_ < studies_.size()) {
    MonteCarloStudy& s = studies_[next_to_reduce_];
    if (s.completed() != s.runs()) return;
    s.computeBounds();
    reduced_[next_to_reduce_] = s.summary();
    s.release();
    ++next_to_reduce_;
  }
}

std::vector<MonteCarloSummary> Campaign::summaries(int threads) {
  std::vector<MonteCarloSummary> out(studies_.size());
  forEach(0, studies(), threads, [&](std::int64_t i) {
    const auto u = static_cast<std::size_t>(i);
    if (reduced_[u]) {
      out[u] = *reduced_[u];
      return;
    }
    MonteCarloStudy& s = studies_[u];
    s.computeBounds();
    out[u] = s.summary();
  });
  return out;
}

std::int64_t chunkSize(std::int64_t remaining, int processes, int threads) {
  if (remaining <= 0) return 0;
  const std::int64_t t = std::max(1, threads);
  const std::int64_t share = (remaining + 2 * processes - 1) / (2 * std::max(1, processes));
  return std::min(remaining, std::clamp<std::int64_t>(share, t, 16 * t));
}

}  // namespace radreg::sim
