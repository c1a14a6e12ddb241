// How the engine's data-parallel loops run. The engine has no threading of its own: the
// default runs serially, and graph/executor.hpp supplies one on oneTBB. Callers pre-size their
// outputs and write them by index, so results do not depend on the schedule.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace radreg {

class Parallel {
 public:
  using RangeBody = std::function<void(std::size_t begin, std::size_t end)>;
  using ItemBody = std::function<void(std::size_t item)>;
  virtual ~Parallel() = default;
  /// Calls `body` on disjoint ranges that cover [0, n), perhaps concurrently. A body must
  /// write only outputs owned by its indices. `grain`: the smallest range worth a task.
  virtual void forRange(std::size_t n, std::size_t grain, const RangeBody& body) const {
    (void)grain;
    if (n > 0) body(0, n);
  }
  /// A two-stage pipeline over items [0, n): produce(i) for every item, perhaps concurrently
  /// and out of order, and consume(i) in item order, each after its produce(i). produce(i)
  /// starts only once consume(i - in_flight) has returned, so that the items in flight can
  /// live in a ring of `in_flight` slots. A produce must write only its item's own outputs.
  virtual void pipeline(std::size_t n, std::size_t in_flight, const ItemBody& produce,
                        const ItemBody& consume) const {
    (void)in_flight;
    for (std::size_t i = 0; i < n; ++i) {
      produce(i);
      consume(i);
    }
  }
  /// How many bodies may run at once (1: serial). Callers may choose what work to start on
  /// it, never what results to produce.
  virtual int concurrency() const { return 1; }
  /// Sorts (key, index) pairs ascending. The pairs are distinct, so the order is the same on
  /// any schedule.
  using KeyedIndex = std::pair<std::uint64_t, std::uint32_t>;
  virtual void sortKeys(std::vector<KeyedIndex>& keyed) const {
    std::sort(keyed.begin(), keyed.end());
  }
};

/// The serial schedule.
inline const Parallel& serialParallel() {
  static const Parallel serial;
  return serial;
}

}  // namespace radreg
