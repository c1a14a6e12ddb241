// How the engine's data-parallel loops run. The engine has no threading of its own: the
// default runs serially, and graph/ supplies a oneTBB implementation. Callers pre-size their
// outputs and write them by index, so results do not depend on the schedule.
#pragma once

#include <cstddef>
#include <functional>
#include <utility>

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
};

/// The serial schedule.
inline const Parallel& serialParallel() {
  static const Parallel serial;
  return serial;
}

/// Happens-before edges for ThreadSanitizer around oneTBB's tasks. Debian's libtbb is not
/// instrumented, so TSan cannot see its fork-join: each task body acquires at its start what
/// the spawning thread released before the loop, and releases at its end what the caller
/// acquires after the loop returns. No code is generated without -fsanitize=thread.
#if defined(__SANITIZE_THREAD__)
extern "C" void __tsan_acquire(void* addr);
extern "C" void __tsan_release(void* addr);
inline void tsanAcquire(const void* token) { __tsan_acquire(const_cast<void*>(token)); }
inline void tsanRelease(const void* token) { __tsan_release(const_cast<void*>(token)); }
#else
inline void tsanAcquire(const void*) {}
inline void tsanRelease(const void*) {}
#endif
/// The tokens of those edges. Global, so that a task can acquire before it reads anything of
/// its own body object (which TBB copied where TSan could not see).
inline char kTsanFork = 0, kTsanJoin = 0;

/// A oneTBB body that carries the edges: every copy (TBB copies and splits bodies inside its
/// library) releases, every call acquires first and releases when done; after the loop the
/// caller acquires kTsanJoin.
template <typename F>
struct TsanTask {
  F f;
  explicit TsanTask(F fn) : f(std::move(fn)) { tsanRelease(&kTsanFork); }
  // A split copy is made on a worker: it acquires before it reads the body it copies. It is
  // written into memory from TBB's small-object pool, which may have held a task body that
  // another thread ran and freed, the hand-back unseen: it also acquires what finished bodies
  // released (kTsanJoin) before it writes.
  TsanTask(const TsanTask& o) : f((tsanAcquire(&kTsanFork), tsanAcquire(&kTsanJoin), o.f)) {
    tsanRelease(&kTsanFork);
  }
  template <typename... Args>
  void operator()(Args&&... args) const {
    tsanAcquire(&kTsanFork);
    f(std::forward<Args>(args)...);
    tsanRelease(&kTsanJoin);
  }
};

}  // namespace radreg
