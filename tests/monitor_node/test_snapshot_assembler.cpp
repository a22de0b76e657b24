#include "monitor_node/snapshot_assembler.hpp"

#include <gtest/gtest.h>

#include <limits>

using monitor::SnapshotAssembler;
using Result = SnapshotAssembler::Result;

namespace {
// Chunk `index` of `count` for step `step` of a 10-particle snapshot.
sphlcm::state_chunk_t chunk(int64_t step, int index, int count = 2, int total = 10) {
  sphlcm::state_chunk_t c{};
  const int per = (total + count - 1) / count;
  c.step = step;
  c.t = 0.1 * step;
  c.chunk_index = index;
  c.chunk_count = count;
  c.particle_offset = index * per;
  c.total_particles = total;
  c.n = std::min(per, total - c.particle_offset);
  c.kind.assign(c.n, 0);
  for (auto* v : {&c.x, &c.y, &c.u, &c.v, &c.rho, &c.p}) v->assign(c.n, 0.0);
  for (int i = 0; i < c.n; ++i) c.u[i] = c.particle_offset + i;
  return c;
}
}  // namespace

TEST(monitor_snapshot_assembler, CompletesInAnyChunkOrder) {
  SnapshotAssembler a(10);
  EXPECT_EQ(a.add(chunk(5, 1)), Result::Stored);
  EXPECT_EQ(a.add(chunk(5, 1)), Result::Duplicate);
  EXPECT_EQ(a.add(chunk(5, 0)), Result::Completed);
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.completed().u[i], i);
  EXPECT_EQ(a.add(chunk(5, 0)), Result::Duplicate);  // late copy of a completed step
  EXPECT_EQ(a.incomplete(), 0);
}

TEST(monitor_snapshot_assembler, NewerCompletionDropsOlderPending) {
  SnapshotAssembler a(10);
  EXPECT_EQ(a.add(chunk(1, 0)), Result::Stored);
  EXPECT_EQ(a.add(chunk(2, 0)), Result::Stored);
  EXPECT_EQ(a.add(chunk(2, 1)), Result::Completed);
  EXPECT_EQ(a.incomplete(), 1);
  EXPECT_EQ(a.add(chunk(1, 1)), Result::Duplicate);  // too late to matter
}

TEST(monitor_snapshot_assembler, PendingIsBounded) {
  SnapshotAssembler a(10, 4);
  for (int s = 0; s < 6; ++s) EXPECT_EQ(a.add(chunk(s, 0)), Result::Stored);
  EXPECT_EQ(a.incomplete(), 2);
  a.abandon_pending();
  EXPECT_EQ(a.incomplete(), 6);
}

TEST(monitor_snapshot_assembler, RejectsInconsistentChunks) {
  SnapshotAssembler a(10);
  auto overlap = chunk(3, 1);
  overlap.particle_offset -= 1;
  auto wrong_size = chunk(3, 0);
  wrong_size.y.pop_back();
  auto other_count = chunk(3, 1, 3);
  EXPECT_EQ(a.add(chunk(3, 0)), Result::Stored);
  EXPECT_EQ(a.add(overlap), Result::Invalid);
  EXPECT_EQ(a.add(wrong_size), Result::Invalid);
  EXPECT_EQ(a.add(other_count), Result::Invalid);
  EXPECT_EQ(a.add(chunk(3, 0, 2, 11)), Result::Invalid);  // disagrees with the run's particles
  EXPECT_EQ(a.add(chunk(3, 1)), Result::Completed);
}

TEST(monitor_snapshot_assembler, RejectsChunksWithNonFiniteFields) {
  SnapshotAssembler a(10);
  for (auto field : {&sphlcm::state_chunk_t::y, &sphlcm::state_chunk_t::u, &sphlcm::state_chunk_t::rho}) {
    auto c = chunk(3, 0);
    (c.*field)[1] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_EQ(a.add(c), Result::Invalid);
    (c.*field)[1] = std::numeric_limits<double>::infinity();
    EXPECT_EQ(a.add(c), Result::Invalid);
  }
  EXPECT_EQ(a.add(chunk(3, 0)), Result::Stored);
  EXPECT_EQ(a.add(chunk(3, 1)), Result::Completed);
}
