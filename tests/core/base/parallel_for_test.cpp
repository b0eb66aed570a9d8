#include "core/base/parallel_for.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <mutex>
#include <utility>
#include <vector>

namespace marionette {
namespace {

// The chunks one call ran, sorted.
std::vector<std::pair<int, int>> Chunks(int count, int grain) {
  std::mutex m;
  std::vector<std::pair<int, int>> chunks;
  ParallelFor(count, grain, [&](int begin, int end) {
    std::lock_guard lock(m);
    chunks.emplace_back(begin, end);
  });
  std::sort(chunks.begin(), chunks.end());
  return chunks;
}

// Every index once, in consecutive chunks of `grain` (the last one shorter), on 1 and 2 threads.
TEST(ParallelFor, CoversTheRangeOnceInChunksOfTheGrain) {
  for (int threads : {1, 2}) {
    SetThreadCount(threads);
    EXPECT_EQ(ThreadCount(), threads);
    const std::vector<std::pair<int, int>> chunks = Chunks(1003, 100);
    ASSERT_EQ(chunks.size(), threads == 1 ? 1u : 11u);
    int next = 0;
    for (const auto& [begin, end] : chunks) {
      EXPECT_EQ(begin, next);
      EXPECT_LE(end - begin, threads == 1 ? 1003 : 100);
      next = end;
    }
    EXPECT_EQ(next, 1003);
    EXPECT_TRUE(Chunks(0, 10).empty());
    EXPECT_EQ(Chunks(7, 10), (std::vector<std::pair<int, int>>{{0, 7}}));
  }
}

// A call from inside a chunk runs on its thread (no deadlock), and many calls in a row complete.
TEST(ParallelFor, NestedAndRepeatedCallsComplete) {
  SetThreadCount(2);
  std::vector<int> hits(64, 0);
  ParallelFor(8, 1, [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      ParallelFor(8, 2, [&](int b, int e) {
        for (int j = b; j < e; ++j) ++hits[static_cast<size_t>(8 * i + j)];
      });
    }
  });
  EXPECT_EQ(std::count(hits.begin(), hits.end(), 1), 64);
  long sum = 0;
  for (int round = 0; round < 2000; ++round) {
    std::vector<int> out(40, 0);
    ParallelFor(40, 3, [&](int b, int e) {
      for (int i = b; i < e; ++i) out[static_cast<size_t>(i)] = i;
    });
    for (int v : out) sum += v;
  }
  EXPECT_EQ(sum, 2000L * (39 * 40 / 2));
}

}  // namespace
}  // namespace marionette
