// The one module of radreg's libraries that calls oneTBB.
#include <oneapi/tbb/blocked_range.h>
#include <oneapi/tbb/parallel_for.h>
#include <oneapi/tbb/parallel_pipeline.h>
#include <oneapi/tbb/parallel_sort.h>
#include <oneapi/tbb/task_arena.h>

#include <algorithm>
#include <string>

#include "detail/tbb_parallel.hpp"
#include "detail/tsan.hpp"
#include "radreg/engine/error.hpp"
#include "radreg/graph/executor.hpp"

namespace radreg::graph {

std::shared_ptr<const Parallel> makeExecutor(int threads) {
  if (threads < 0)
    throw InputError("threads", "must be >= 0 (0: every core), got " + std::to_string(threads));
  return std::make_shared<const detail::TbbParallel>(threads);
}

namespace detail {

TbbParallel::TbbParallel(int threads) : threads_(threads) {
  if (threads_ > 1) arena_ = std::make_unique<tbb::task_arena>(threads_);
}

template <typename F>
void TbbParallel::inArena(F&& f) const {
  if (arena_)
    arena_->execute(std::forward<F>(f));
  else
    f();
}

void TbbParallel::forRange(std::size_t n, std::size_t grain, const RangeBody& body) const {
  if (n == 0) return;
  if (threads_ == 1 || n <= grain) {
    body(0, n);
    return;
  }
  inArena([&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, n, std::max<std::size_t>(grain, 1)),
        TsanTask([&](const tbb::blocked_range<std::size_t>& r) { body(r.begin(), r.end()); }));
    tsanAcquire(&kTsanJoin);
  });
}

void TbbParallel::sortKeys(std::vector<KeyedIndex>& keyed) const {
  if (threads_ == 1)
    std::sort(keyed.begin(), keyed.end());
  else
    inArena([&] { tbb::parallel_sort(keyed.begin(), keyed.end()); });
}

void TbbParallel::pipeline(std::size_t n, std::size_t in_flight, const ItemBody& produce,
                           const ItemBody& consume) const {
  if (threads_ == 1 || n <= 1 || in_flight <= 1) {
    Parallel::pipeline(n, in_flight, produce, consume);
    return;
  }
  using tbb::filter_mode;
  std::size_t next = 0;
  // Every stage acquires what earlier stages released: TBB hands the items over inside its
  // uninstrumented library.
  auto next_item = [&](tbb::flow_control& fc) -> std::size_t {
    if (next == n) fc.stop();  // the value returned then is not used
    return next++;
  };
  auto produce_item = [&](std::size_t i) {
    produce(i);
    return i;
  };
  auto consume_item = [&](std::size_t i) { consume(i); };
  auto staged = [](auto f) {
    return [f](auto&&... args) -> decltype(auto) {
      tsanAcquire(&kTsanFork);
      struct Release {
        ~Release() { tsanRelease(&kTsanFork); }
      } release;
      return f(std::forward<decltype(args)>(args)...);
    };
  };
  const auto items =
      tbb::make_filter<void, std::size_t>(filter_mode::serial_in_order, staged(next_item));
  const auto produced =
      tbb::make_filter<std::size_t, std::size_t>(filter_mode::parallel, staged(produce_item));
  const auto consumed =
      tbb::make_filter<std::size_t, void>(filter_mode::serial_in_order, staged(consume_item));
  tsanRelease(&kTsanFork);  // after the filters hold their copies of the stages
  inArena([&] { tbb::parallel_pipeline(in_flight, items & produced & consumed); });
  tsanAcquire(&kTsanFork);
}

int TbbParallel::concurrency() const {
  if (threads_ == 1) return 1;
  return arena_ ? threads_ : tbb::this_task_arena::max_concurrency();
}

}  // namespace detail
}  // namespace radreg::graph
