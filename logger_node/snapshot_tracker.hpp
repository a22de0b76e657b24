// LCM loss is invisible to a subscriber, but the solver's state snapshots
// say how many chunks they have: counting chunks of snapshots that never
// completed shows the gaps.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

namespace logger {

// The fixed fields of an encoded sphlcm::state_chunk_t.
struct ChunkHeader {
  int64_t run_id = 0;
  int64_t step = 0;
  int32_t chunk_index = 0;
  int32_t chunk_count = 0;
  int32_t n = 0;
};

// Reads the header without the generated decode (a hostile count would make
// it allocate first); nullopt unless the fingerprint, counts and total
// size are those of a well-formed chunk.
std::optional<ChunkHeader> parse_chunk_header(const void* data, size_t size);

class SnapshotTracker {
 public:
  // Notes one chunk; a duplicate is ignored.
  void add(const ChunkHeader& chunk);
  // Closes every open snapshot (end of recording).
  void finish();

  int64_t complete() const { return complete_; }
  int64_t incomplete() const { return incomplete_; }
  int64_t missing_chunks() const { return missing_; }

 private:
  struct Open {
    int32_t count = 0;
    int32_t received = 0;
    std::vector<bool> seen;
    int64_t last_seq = 0;
  };
  using Key = std::pair<int64_t, int64_t>;  // (run_id, step)
  // Chunks of a few snapshots may interleave (reordering); beyond that the
  // least recently seen one is given up as incomplete.
  static constexpr size_t kMaxOpen = 4;

  void close(std::map<Key, Open>::iterator it);

  std::map<Key, Open> open_;
  int64_t seq_ = 0;
  int64_t complete_ = 0, incomplete_ = 0, missing_ = 0;
};

}  // namespace logger
