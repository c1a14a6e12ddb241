// The engine's Parallel interface on oneTBB: the one place radreg's libraries start parallel
// work, with a serial path for one thread.
#pragma once

#include "radreg/engine/parallel.hpp"

namespace radreg::graph {

/// oneTBB's parallel_for and parallel_pipeline in the current task arena; `threads == 1` is
/// the serial path.
class TbbParallel final : public Parallel {
 public:
  explicit TbbParallel(int threads = 0) : threads_(threads) {}
  void forRange(std::size_t n, std::size_t grain, const RangeBody& body) const override;
  /// parallel_pipeline with `in_flight` tokens: an in-order input, a parallel produce stage
  /// and an in-order consume stage.
  void pipeline(std::size_t n, std::size_t in_flight, const ItemBody& produce,
                const ItemBody& consume) const override;
  int concurrency() const override;

 private:
  int threads_;
};

}  // namespace radreg::graph
