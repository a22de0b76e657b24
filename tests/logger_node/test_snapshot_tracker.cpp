#include "logger_node/snapshot_tracker.hpp"

#include <sphlcm/state_chunk_t.hpp>

#include <gtest/gtest.h>

#include <vector>

namespace {
std::vector<uint8_t> encode_chunk(int64_t step, int index, int count, int n) {
  sphlcm::state_chunk_t c{};
  c.run_id = 7;
  c.step = step;
  c.chunk_index = index;
  c.chunk_count = count;
  c.n = n;
  c.kind.assign(n, 0);
  for (auto* v : {&c.x, &c.y, &c.u, &c.v, &c.rho, &c.p}) v->assign(n, 0.5);
  std::vector<uint8_t> buf(c.getEncodedSize());
  c.encode(buf.data(), 0, static_cast<int>(buf.size()));
  return buf;
}

logger::ChunkHeader header(int64_t step, int index, int count) { return {7, step, index, count, 3}; }
}  // namespace

TEST(logger_snapshot_tracker, ParsesAnEncodedChunk) {
  const auto buf = encode_chunk(40, 2, 5, 3);
  const auto h = logger::parse_chunk_header(buf.data(), buf.size());
  ASSERT_TRUE(h);
  EXPECT_EQ(h->run_id, 7);
  EXPECT_EQ(h->step, 40);
  EXPECT_EQ(h->chunk_index, 2);
  EXPECT_EQ(h->chunk_count, 5);
  EXPECT_EQ(h->n, 3);
}

TEST(logger_snapshot_tracker, RejectsTruncatedWrongTypeAndHostileCounts) {
  auto buf = encode_chunk(0, 0, 1, 3);
  EXPECT_FALSE(logger::parse_chunk_header(buf.data(), buf.size() - 1));
  EXPECT_FALSE(logger::parse_chunk_header(buf.data(), 20));
  auto wrong_hash = buf;
  wrong_hash[0] ^= 0xff;
  EXPECT_FALSE(logger::parse_chunk_header(wrong_hash.data(), wrong_hash.size()));
  auto huge_n = buf;  // n is the int32 at offset 56
  huge_n[56] = 0x7f;
  EXPECT_FALSE(logger::parse_chunk_header(huge_n.data(), huge_n.size()));
  auto negative_count = buf;  // chunk_count at offset 44
  negative_count[44] = 0xff;
  EXPECT_FALSE(logger::parse_chunk_header(negative_count.data(), negative_count.size()));
}

TEST(logger_snapshot_tracker, CountsChunksOfSnapshotsThatNeverCompleted) {
  logger::SnapshotTracker t;
  for (int i = 0; i < 3; ++i) t.add(header(0, i, 3));
  t.add(header(20, 0, 3));  // chunks 1 and 2 lost
  t.add(header(20, 0, 3));  // a duplicate changes nothing
  for (int i : {0, 2}) t.add(header(40, i, 3));
  EXPECT_EQ(t.complete(), 1);
  t.finish();
  EXPECT_EQ(t.complete(), 1);
  EXPECT_EQ(t.incomplete(), 2);
  EXPECT_EQ(t.missing_chunks(), 3);
}

TEST(logger_snapshot_tracker, GivesUpOnOldSnapshotsWhileRunning) {
  logger::SnapshotTracker t;
  for (int step = 0; step < 10; ++step) t.add(header(step, 0, 2));
  EXPECT_GE(t.incomplete(), 5);  // only a few stay open
  t.finish();
  EXPECT_EQ(t.incomplete(), 10);
  EXPECT_EQ(t.missing_chunks(), 10);
}
