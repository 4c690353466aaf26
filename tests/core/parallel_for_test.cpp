// parallelFor: every index runs once, and an exception from a worker thread reaches the caller
// instead of ending the process (texture decoding under memory pressure died with
// "terminate called without an active exception", exit 134).
#include "core/parallel_for.h"

#include <gtest/gtest.h>

#include <atomic>
#include <new>
#include <vector>

namespace {

TEST(ParallelFor, RunsEveryIndexOnce) {
    std::vector<std::atomic<int>> runs(1000);
    pbr::parallelFor(runs.size(), [&](size_t i) { ++runs[i]; });
    for (size_t i = 0; i < runs.size(); ++i) ASSERT_EQ(runs[i].load(), 1) << i;
}

TEST(ParallelFor, AWorkersBadAllocReachesTheCallerAfterEveryIndexRan) {
    std::atomic<int> ran{0};
    EXPECT_THROW(pbr::parallelFor(64,
                                  [&](size_t i) {
                                      ++ran;
                                      if (i % 7 == 3) throw std::bad_alloc();
                                  }),
                 std::bad_alloc);
    EXPECT_EQ(ran.load(), 64) << "the other items still ran; threads were joined before rethrowing";
}

}  // namespace
