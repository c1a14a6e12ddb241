// Where radreg's parallel work runs: the engine's Parallel interface on oneTBB. This is the one
// place the libraries start parallel work (graph/tbb_parallel.cpp); everything else, the
// fusion, the estimators, the Monte Carlo runs and campaigns, takes an executor made here.
#pragma once

#include <memory>

#include "radreg/engine/parallel.hpp"

namespace radreg::graph {

/// An executor on `threads` threads: 1 is the serial path (no scheduler at all); N > 1 an arena
/// of N threads of its own; 0 the caller's current oneTBB arena (every core, unless the caller
/// runs inside a smaller arena, as a Monte Carlo run inside a study's arena does). Results never
/// depend on the choice: callers write pre-sized outputs by index. Throws InputError for
/// threads < 0.
std::shared_ptr<const Parallel> makeExecutor(int threads);

}  // namespace radreg::graph
