// core/parallel: the loop covers its range exactly once, in disjoint chunks; parallel_invoke runs
// both halves; the first exception of a body reaches the caller after the others finish. The
// same tests run in the TBB build and in the ThreadSanitizer build (std::thread underneath).
#include "core/parallel.h"

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <vector>

namespace wc {
namespace {

TEST(Parallel, ForCoversEveryIndexOnceInDisjointChunks) {
  const int begin = 3, end = 1003, grain = 7;
  std::vector<std::atomic<int>> hits(end);
  std::atomic<int> bad_chunks{0};
  parallel_for(
      begin, end,
      [&](int b, int e) {
        // TBB treats grain as the size below which it stops splitting, not as a maximum.
        if (b < begin || e > end || e <= b) ++bad_chunks;
        for (int i = b; i < e; ++i) ++hits[i];
      },
      grain);
  EXPECT_EQ(bad_chunks.load(), 0);
  for (int i = 0; i < end; ++i) EXPECT_EQ(hits[i].load(), i >= begin ? 1 : 0) << "index " << i;
}

TEST(Parallel, ForOnAnEmptyRangeCallsNothing) {
  int calls = 0;
  parallel_for(5, 5, [&](int, int) { ++calls; });
  parallel_for(5, 2, [&](int, int) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(Parallel, ForRethrowsABodysException) {
  std::atomic<int> done{0};
  EXPECT_THROW(parallel_for(
                   0, 100,
                   [&](int b, int e) {
                     if (b <= 50 && 50 < e) throw std::runtime_error("row 50");
                     done += e - b;
                   },
                   1),
               std::runtime_error);
  EXPECT_LE(done.load(), 99);
}

TEST(Parallel, InvokeRunsBothAndWritesAreVisibleAfterwards) {
  std::vector<int> left(10000), right(10000);
  parallel_invoke(
      [&] {
        for (std::size_t i = 0; i < left.size(); ++i) left[i] = int(i);
      },
      [&] {
        for (std::size_t i = 0; i < right.size(); ++i) right[i] = -int(i);
      });
  for (std::size_t i = 0; i < left.size(); ++i) {
    ASSERT_EQ(left[i], int(i));
    ASSERT_EQ(right[i], -int(i));
  }
}

TEST(Parallel, InvokeRethrowsAnException) {
  // TBB may cancel the other half once one throws, so only the exception is asserted.
  EXPECT_THROW(parallel_invoke([] {}, [] { throw std::runtime_error("second half"); }),
               std::runtime_error);
  EXPECT_THROW(parallel_invoke([] { throw std::runtime_error("first half"); }, [] {}),
               std::runtime_error);
}

}  // namespace
}  // namespace wc
