// The network estimator's addScans: runs of scans grouped and evaluated ahead of their updates
// on the available threads, applied in scan order (docs/model.md, sec. 9).
#include <algorithm>
#include <cassert>
#include <cmath>
#include <mutex>
#include <thread>
#include <utility>

#include "detail/network_solve.hpp"

namespace radreg {

bool NetworkEstimator::solveExpected(int ahead) const {
  if (!options_.relinearize) return false;
  return !(trace_at_solve_ > 0.0) ||
         trace_ + ahead * last_trace_ > (1.0 + options_.relinearize_growth) * trace_at_solve_;
}

namespace {

// Spent units go back to the thread that allocated them, to be freed there. Freed by the
// thread that ran the update, each block would take the allocating thread's malloc arena
// lock while that thread allocates the next scan's units under it: the two contend for as
// long as an evaluation (docs/model.md sec. 9).
class SpentUnits {
 public:
  void give(std::thread::id owner, std::vector<LocalInformation> units) {
    const std::lock_guard lock(mutex_);
    spent_.emplace_back(owner, std::move(units));
  }
  // Frees the units the calling thread allocated.
  void freeOwn() {
    std::vector<std::vector<LocalInformation>> own;
    {
      const std::lock_guard lock(mutex_);
      std::erase_if(spent_, [&](auto& entry) {
        if (entry.first != std::this_thread::get_id()) return false;
        own.push_back(std::move(entry.second));
        return true;
      });
    }
  }  // `own` freed here, outside the lock

 private:
  std::mutex mutex_;
  std::vector<std::pair<std::thread::id, std::vector<LocalInformation>>> spent_;
};

}  // namespace

void NetworkEstimator::evaluateScan(BatchSlot& s, const Scan& scan, bool grouped_ahead,
                                    const VecX& b_spec, const Parallel& inner) {
  s.counts = IntakeCounts{};
  s.units.clear();
  s.owner = std::this_thread::get_id();
  if (grouped_ahead) {
    std::swap(s.counts, next_.counts);
    std::swap(s.order, next_.order);
    std::swap(s.target_scans, next_.target_scans);
  } else {
    groupTargetScans(scan, sites_, s.counts, s.order, s.target_scans, inner);
  }
  if (!s.target_scans.empty())
    s.units =
        fusion_->evaluateOn(sites_, *model_, s.target_scans, b_spec, options_.jacobian, inner);
}

void NetworkEstimator::addScans(std::span<const Scan> scans) {
  const Parallel& par = fusion_->parallel();
  const auto depth = static_cast<std::size_t>(options_.lookahead);
  const bool pipelined = par.concurrency() >= 2 && depth >= 2;
  if (pipelined && slots_.size() < depth) slots_.resize(depth);
  SpentUnits spent;
  // Scan `grouped` (if < scans.size()) is already grouped in next_: during the re-solve that
  // ends a run, which its evaluation has to wait for, the other thread groups it.
  std::size_t grouped = scans.size();
  for (std::size_t k = 0; k < scans.size();) {
    if (!pipelined) {
      addScan(scans[k++]);
      continue;
    }
    // The run: scans k .. k + r - 1, up to and including the next one expected to re-solve.
    std::size_t r = 1;
    while (k + r < scans.size() && !solveExpected(static_cast<int>(r))) ++r;
    // Each scan grouped and evaluated at the run's point, serially in one task (its data
    // stays on one core), while the updates run in scan order as the evaluations come in.
    const VecX b_spec = b_lin_;
    const std::span<const Scan> run = scans.subspan(k, r);
    par.pipeline(
        r, depth,
        [&](std::size_t i) {
          spent.freeOwn();
          // The last scan of a run is split across the threads: nothing follows it for
          // the other thread to take up, so alone it would leave that thread waiting.
          evaluateScan(slots_[i % depth], run[i], k + i == grouped, b_spec,
                       i + 1 == r ? par : serialParallel());
        },
        [&](std::size_t i) {
          BatchSlot& s = slots_[i % depth];
          intake_ += s.counts;
          // A scan's information stands if the ones before it left the point where it was.
          const bool stands = b_lin_ == b_spec;
          if (!stands) ++batch_.re_evaluated;
          if (k + i == grouped) ++batch_.grouped_ahead;
          std::vector<LocalInformation>* const evaluated = stands ? &s.units : nullptr;
          const std::size_t after = k + r;
          if (i + 1 < r || after >= scans.size()) {
            update(s.target_scans, evaluated);
          } else {
            // Two jobs side by side: the update (the re-solve) and the next run's first
            // scan's grouping, for the thread that would otherwise wait for the re-solve.
            par.forRange(2, 1, [&](std::size_t begin, std::size_t end) {
              for (std::size_t job = begin; job < end; ++job) {
                if (job == 0) {
                  update(s.target_scans, evaluated);
                } else {
                  next_.counts = IntakeCounts{};
                  groupTargetScans(scans[after], sites_, next_.counts, next_.order,
                                   next_.target_scans, serialParallel());
                }
              }
            });
            grouped = after;
          }
          spent.give(s.owner, std::move(s.units));
          // The block sums the run's last scan will re-solve on, built while the other
          // thread still evaluates that scan rather than after it, when nothing is left to
          // overlap them (the same sums either way).
          if (i + 2 == r) ensureBlockInformation();
        });
    batch_.pipelined += static_cast<std::int64_t>(r);
    k += r;
  }
}

}  // namespace radreg
