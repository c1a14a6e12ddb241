// Happens-before edges for ThreadSanitizer around oneTBB's tasks, for graph/tbb_parallel.cpp
// alone (not installed). Debian's libtbb is not instrumented, so TSan cannot see its fork-join:
// each task body acquires at its start what the spawning thread released before the loop, and
// releases at its end what the caller acquires after the loop returns. No code is generated
// without -fsanitize=thread.
#pragma once

#include <utility>

namespace radreg::graph::detail {

#if defined(__SANITIZE_THREAD__)  // GCC; clang's __has_feature(thread_sanitizer) below
#define RADREG_TSAN 1
#elif defined(__has_feature)
#if __has_feature(thread_sanitizer)
#define RADREG_TSAN 1
#endif
#endif
#ifdef RADREG_TSAN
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

}  // namespace radreg::graph::detail
