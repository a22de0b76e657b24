// for_blocks (sph/parallel.hpp): the blocks cover the range exactly once,
// in order and contiguous, on any thread count, and with one thread the
// pass runs in place, outside any parallel region.
#include "sph/parallel.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <mutex>
#include <utility>
#include <vector>

namespace {

TEST(ForBlocks, CoversTheRangeOnceInContiguousBlocks) {
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    for (auto [begin, end] : {std::pair{0, 0}, {0, 1}, {0, 2}, {5, 12}, {3, 1000}}) {
      std::vector<int> seen(end, 0);
      std::vector<std::pair<int, int>> blocks;
      std::mutex lock;
      sph::for_blocks(begin, end, [&](int lo, int hi) {
        const std::lock_guard<std::mutex> guard(lock);
        blocks.emplace_back(lo, hi);
        for (int i = lo; i < hi; ++i) ++seen[i];
      });
      for (int i = 0; i < end; ++i) EXPECT_EQ(seen[i], i >= begin ? 1 : 0) << threads << " threads, i = " << i;
      std::sort(blocks.begin(), blocks.end());
      ASSERT_FALSE(blocks.empty());
      EXPECT_EQ(blocks.front().first, begin);
      EXPECT_EQ(blocks.back().second, end);
      for (size_t k = 1; k < blocks.size(); ++k) EXPECT_EQ(blocks[k].first, blocks[k - 1].second);
      EXPECT_EQ(static_cast<int>(blocks.size()), threads) << "one block a thread";
    }
  }
  omp_set_num_threads(1);
}

TEST(ForBlocks, OneThreadRunsInPlaceOutsideAnyRegion) {
  omp_set_num_threads(1);
  int calls = 0;
  bool in_region = true;
  sph::for_blocks(10, [&](int lo, int hi) {
    ++calls;
    in_region = omp_in_parallel();
    EXPECT_EQ(lo, 0);
    EXPECT_EQ(hi, 10);
  });
  EXPECT_EQ(calls, 1);
  EXPECT_FALSE(in_region);
  omp_set_num_threads(2);
  sph::for_blocks(10, [&](int, int) {
    if (omp_get_thread_num() == 0) in_region = omp_in_parallel();
  });
  EXPECT_TRUE(in_region);
  omp_set_num_threads(1);
}

}  // namespace
