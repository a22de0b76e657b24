// Reassembles chunked particle snapshots (state_chunk_t) of one run. Chunks
// may be lost, repeated or arrive interleaved with the next snapshot's; a
// snapshot is complete once every particle is covered exactly once.
#pragma once

#include <sphlcm/state_chunk_t.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace monitor {

// The fields the monitor analyses, for all particles in index order.
struct Snapshot {
  int64_t step = 0;
  double t = 0;             // [s]
  int total = 0;            // particles [-]
  std::vector<int8_t> kind; // 0 fluid, 1 boundary
  std::vector<double> y;    // [m]
  std::vector<double> u;    // [m/s]
  std::vector<double> rho;  // [kg/m^3]
};

class SnapshotAssembler {
 public:
  enum class Result {
    Stored,     // placed; the snapshot still misses chunks
    Completed,  // placed and the snapshot is complete: see completed()
    Duplicate,  // chunk already placed, or its step is not newer than the last completed one
    Invalid,    // inconsistent counts, ranges or sizes
  };

  // `particles`: the run's particle count (from run info); every chunk must
  // agree. `max_pending`: snapshots kept waiting for chunks at once.
  explicit SnapshotAssembler(int particles, size_t max_pending = 4);

  // The caller has checked the run id.
  Result add(const sphlcm::state_chunk_t& chunk);
  // The last completed snapshot; valid until the next add().
  const Snapshot& completed() const { return done_; }

  // Snapshots given up on: a chunk never came before a newer step completed
  // or the pending bound was hit.
  int64_t incomplete() const { return incomplete_; }
  // End of the run: whatever is still pending counts as incomplete.
  void abandon_pending();

 private:
  struct Pending {
    Snapshot snap;
    int chunk_count = 0;
    int chunks_received = 0;
    int particles_received = 0;
    std::vector<uint8_t> chunk_seen;
    std::vector<uint8_t> particle_seen;  // catches overlapping chunks
  };
  bool valid(const sphlcm::state_chunk_t& c) const;
  Pending& pending_for(const sphlcm::state_chunk_t& c);
  void drop(size_t index);  // returns its buffers to spare_

  int particles_;
  size_t max_pending_;
  std::vector<Pending> pending_;  // a few entries: linear search
  std::vector<Pending> spare_;    // buffers reused, no allocation per snapshot
  Snapshot done_;
  bool any_done_ = false;
  int64_t last_done_step_ = 0;
  int64_t incomplete_ = 0;
};

}  // namespace monitor
