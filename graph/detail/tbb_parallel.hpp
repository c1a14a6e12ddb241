// The engine's Parallel interface on oneTBB (graph/executor.hpp makes it; not installed).
#pragma once

#include <oneapi/tbb/task_arena.h>

#include <memory>

#include "radreg/engine/parallel.hpp"

namespace radreg::graph::detail {

/// oneTBB's parallel_for, parallel_pipeline and parallel_sort: in an arena of its own for
/// `threads` > 1, in the caller's arena for 0; `threads == 1` is the serial path.
class TbbParallel final : public Parallel {
 public:
  explicit TbbParallel(int threads);
  void forRange(std::size_t n, std::size_t grain, const RangeBody& body) const override;
  /// parallel_pipeline with `in_flight` tokens: an in-order input, a parallel produce stage
  /// and an in-order consume stage.
  void pipeline(std::size_t n, std::size_t in_flight, const ItemBody& produce,
                const ItemBody& consume) const override;
  int concurrency() const override;
  void sortKeys(std::vector<KeyedIndex>& keyed) const override;

 private:
  template <typename F>
  void inArena(F&& f) const;
  int threads_;
  std::unique_ptr<tbb::task_arena> arena_;  // threads_ > 1 only
};

}  // namespace radreg::graph::detail
