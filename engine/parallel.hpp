// How the engine's data-parallel loops run. The engine has no threading of its own: the
// default runs serially, and graph/ supplies a oneTBB implementation. Callers pre-size their
// outputs and write them by index, so results do not depend on the schedule.
#pragma once

#include <cstddef>
#include <functional>

namespace radreg {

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
  /// How many bodies may run at once (1: serial). Callers may choose what work to start on
  /// it, never what results to produce.
  virtual int concurrency() const { return 1; }
};

/// The serial schedule.
inline const Parallel& serialParallel() {
  static const Parallel serial;
  return serial;
}

}  // namespace radreg
