#include "logger_node/snapshot_tracker.hpp"

#include <sphlcm/state_chunk_t.hpp>

#include <algorithm>

namespace logger {

namespace {
// Above any real snapshot; keeps the per-snapshot bitmap small.
constexpr int32_t kMaxChunks = 1 << 20;
// Bytes per particle: int8 kind and six doubles.
constexpr int64_t kParticleBytes = 1 + 6 * 8;

// Reads LCM's big-endian scalars; after a short read ok() stays false.
class BigEndianReader {
 public:
  BigEndianReader(const void* data, size_t size)
      : data_(data), size_(static_cast<int>(std::min<size_t>(size, 1 << 30))) {}
  int64_t i64() {
    int64_t v = 0;
    advance(__int64_t_decode_array(data_, pos_, size_ - pos_, &v, 1));
    return v;
  }
  int32_t i32() {
    int32_t v = 0;
    advance(__int32_t_decode_array(data_, pos_, size_ - pos_, &v, 1));
    return v;
  }
  bool ok() const { return ok_; }
  int pos() const { return pos_; }

 private:
  void advance(int len) {
    if (len < 0) ok_ = false;
    else pos_ += len;
  }
  const void* data_;
  int size_;
  int pos_ = 0;
  bool ok_ = true;
};
}  // namespace

std::optional<ChunkHeader> parse_chunk_header(const void* data, size_t size) {
  BigEndianReader in(data, size);
  const int64_t hash = in.i64();
  in.i64();  // utime
  ChunkHeader h;
  h.run_id = in.i64();
  h.step = in.i64();
  in.i64();  // t
  h.chunk_index = in.i32();
  h.chunk_count = in.i32();
  in.i32();  // particle_offset
  in.i32();  // total_particles
  h.n = in.i32();
  if (!in.ok() || hash != sphlcm::state_chunk_t::getHash()) return std::nullopt;
  if (h.chunk_count < 1 || h.chunk_count > kMaxChunks || h.chunk_index < 0 ||
      h.chunk_index >= h.chunk_count || h.n < 0)
    return std::nullopt;
  if (static_cast<int64_t>(size) != in.pos() + h.n * kParticleBytes) return std::nullopt;
  return h;
}

void SnapshotTracker::add(const ChunkHeader& chunk) {
  const Key key{chunk.run_id, chunk.step};
  auto it = open_.find(key);
  if (it == open_.end()) {
    if (open_.size() >= kMaxOpen)
      close(std::min_element(open_.begin(), open_.end(), [](const auto& a, const auto& b) {
        return a.second.last_seq < b.second.last_seq;
      }));
    Open o;
    o.count = chunk.chunk_count;
    o.seen.assign(chunk.chunk_count, false);
    it = open_.emplace(key, std::move(o)).first;
  }
  Open& o = it->second;
  o.last_seq = ++seq_;
  // A chunk claiming another count for the same snapshot is not ours to place.
  if (chunk.chunk_count != o.count || o.seen[chunk.chunk_index]) return;
  o.seen[chunk.chunk_index] = true;
  if (++o.received == o.count) close(it);
}

void SnapshotTracker::finish() {
  while (!open_.empty()) close(open_.begin());
}

void SnapshotTracker::close(std::map<Key, Open>::iterator it) {
  const Open& o = it->second;
  if (o.received == o.count) {
    ++complete_;
  } else {
    ++incomplete_;
    missing_ += o.count - o.received;
  }
  open_.erase(it);
}

}  // namespace logger
