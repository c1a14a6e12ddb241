// How the engine's data-parallel loops run. The engine has no threading of its own: the
// default runs serially, and graph/ supplies a oneTBB implementation. Callers pre-size their
// outputs and write them by index, so results do not depend on the schedule.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

namespace radreg {

/// Sort keys of the scan grouping: (target, radar << 32 | report index), all distinct.
using SortKeys = std::vector<std::pair<std::uint64_t, std::uint64_t>>;

class Parallel {
 public:
  using RangeBody = std::function<void(std::size_t begin, std::size_t end)>;
  virtual ~Parallel() = default;
  /// Calls `body` on disjoint ranges that cover [0, n), perhaps concurrently. A body must
  /// write only outputs owned by its indices. `grain`: the smallest range worth a task.
  virtual void forRange(std::size_t n, std::size_t grain, const RangeBody& body) const {
    (void)grain;
    if (n > 0) body(0, n);
  }
  /// Sorts distinct keys: any correct sort gives the same order.
  virtual void sort(SortKeys& keys) const { std::sort(keys.begin(), keys.end()); }
};

/// The serial schedule.
inline const Parallel& serialParallel() {
  static const Parallel serial;
  return serial;
}

}  // namespace radreg
