// ParallelFor: splits a loop over [0, count) into chunks run on a small process-wide pool of
// std::jthread workers and the calling thread, for big work (skinning a large mesh, evaluating
// many samples). Chunks write disjoint outputs, so a result does not depend on the number of
// threads or on which thread ran which chunk: it is bit-identical to the one-thread loop
// (tested). std::jthread rather than oneTBB: the work is a handful of flat loops on machines with
// a few cores, where a shared counter of chunks balances as well as work stealing, and the core
// keeps no dependency beyond Eigen (docs/ARCHITECTURE.md).
#pragma once

#include <functional>

namespace marionette {

// Calls fn(begin, end) for consecutive chunks of at most `grain` indices covering [0, count),
// and returns when all have run. Runs on the calling thread alone when count ≤ grain, when the
// pool has one thread, or when called from inside a chunk (no nesting).
void ParallelFor(int count, int grain, const std::function<void(int begin, int end)>& fn);

// The threads ParallelFor uses, the caller included: MARIONETTE_THREADS when set to a whole
// number ≥ 1, else std::thread::hardware_concurrency() (at least 1).
int ThreadCount();

// Sets the number of threads for later calls (≥ 1; benchmarks and tests compare 1 and 2).
void SetThreadCount(int threads);

}  // namespace marionette
