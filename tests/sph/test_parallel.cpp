// for_blocks (sph/parallel.hpp): the blocks cover the range exactly once,
// in order and contiguous, on any thread count, and with one thread the
// pass runs in place, outside any parallel region. The particle blocks:
// each thread's fluid and boundary blocks are for_blocks()' blocks of each
// kind, for_particle_blocks() visits every particle once, and
// max_over_particle_blocks() gives the serial largest value.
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

// The blocks for_blocks() gives thread t of `threads` over [begin, end).
std::pair<int, int> for_blocks_block(int begin, int end, int t, int threads) {
  std::pair<int, int> block{-1, -1};
  std::mutex lock;
  omp_set_num_threads(threads);
  sph::for_blocks(begin, end, [&](int lo, int hi) {
    if (omp_get_thread_num() != t) return;
    const std::lock_guard<std::mutex> guard(lock);
    block = {lo, hi};
  });
  return block;
}

TEST(ParticleBlocks, AreTheFluidAndBoundaryPassesBlocks) {
  for (int threads : {1, 2, 3})
    for (auto [fluid, n] : {std::pair{0, 0}, {0, 5}, {5, 5}, {1, 2}, {1200, 1500}, {9000, 10001}}) {
      int total = 0;
      for (int t = 0; t < threads; ++t) {
        const sph::ParticleBlocks b = sph::particle_blocks(fluid, n, t, threads);
        EXPECT_EQ(std::pair(b.fluid_lo, b.fluid_hi), for_blocks_block(0, fluid, t, threads))
            << threads << " threads, fluid " << fluid << " of " << n;
        const auto w = for_blocks_block(0, n - fluid, t, threads);
        EXPECT_EQ(std::pair(b.boundary_lo, b.boundary_hi), std::pair(fluid + w.first, fluid + w.second))
            << threads << " threads, fluid " << fluid << " of " << n;
        total += b.size();
      }
      EXPECT_EQ(total, n);
    }
  omp_set_num_threads(1);
}

TEST(ParticleBlocks, EachParticleVisitedOnceOnItsThreadAboveTheLightPassSize) {
  for (int threads : {1, 2, 3})
    for (int n : {100, sph::kLightPassTeamFrom + 17}) {
      const int fluid = n - n / 7;
      omp_set_num_threads(threads);
      std::vector<int> seen(n, 0), thread_of(n, -1);
      bool in_region = false;
      sph::for_particle_blocks(fluid, n, [&](int lo, int hi) {
        for (int i = lo; i < hi; ++i) {
          ++seen[i];  // each index from one thread only (checked below)
          thread_of[i] = omp_get_thread_num();
        }
        if (omp_get_thread_num() == 0) in_region = omp_in_parallel();
      });
      for (int i = 0; i < n; ++i) ASSERT_EQ(seen[i], 1) << threads << " threads, n " << n << ", i " << i;
      // On the team the particle's thread is the one whose blocks hold it.
      const bool team = threads > 1 && n >= sph::kLightPassTeamFrom;
      EXPECT_EQ(in_region, team) << threads << " threads, n " << n;
      for (int t = 0; t < (team ? threads : 1); ++t) {
        const sph::ParticleBlocks b = sph::particle_blocks(fluid, n, t, team ? threads : 1);
        for (int i = b.fluid_lo; i < b.fluid_hi; ++i) ASSERT_EQ(thread_of[i], t);
        for (int i = b.boundary_lo; i < b.boundary_hi; ++i) ASSERT_EQ(thread_of[i], t);
      }
    }
  omp_set_num_threads(1);
}

TEST(ParticleBlocks, LargestValueIsTheSerialOne) {
  for (int threads : {1, 2, 3})
    for (int n : {100, sph::kLightPassTeamFrom + 17}) {
      const int fluid = n - n / 7;
      std::vector<double> value(n);
      for (int i = 0; i < n; ++i) value[i] = static_cast<double>((i * 7919) % 1013) / 1013.0;
      for (int top : {0, fluid / 2, fluid, n - 1}) {  // the largest in each kind's blocks
        value[top] = 2.0 + top;
        double serial = 0.0;
        for (double v : value) serial = std::max(serial, v);
        omp_set_num_threads(threads);
        const double most = sph::max_over_particle_blocks(fluid, n, [&](int lo, int hi) {
          double m = 0.0;
          for (int i = lo; i < hi; ++i) m = std::max(m, value[i]);
          return m;
        });
        EXPECT_EQ(most, serial) << threads << " threads, n " << n << ", largest at " << top;
      }
    }
  omp_set_num_threads(1);
}

}  // namespace
