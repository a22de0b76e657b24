// Reassembles the chunked particle snapshots (state_chunk_t) of one run from
// a recorded log, handing each complete snapshot on as soon as its last
// chunk is read, so a long run never sits in memory whole.
#pragma once

#include <sphlcm/state_chunk_t.hpp>

#include <cstdint>
#include <functional>
#include <map>
#include <vector>

namespace vtk_export {

// Every particle of one snapshot, in particle index order.
struct Snapshot {
  int64_t run_id = 0;
  int64_t step = 0;
  double t = 0;              // [s]
  std::vector<int8_t> kind;  // 0 fluid, 1 boundary
  std::vector<double> x, y, u, v, rho, p;
  size_t size() const { return kind.size(); }
};

class SnapshotStream {
 public:
  using Sink = std::function<void(const Snapshot&)>;
  explicit SnapshotStream(Sink sink) : sink_(std::move(sink)) {}

  // Places a decoded chunk; false if it contradicts itself or its snapshot
  // (counts, ranges, sizes). A repeated chunk is ignored.
  bool add(const sphlcm::state_chunk_t& c);
  // Snapshots still missing chunks, or whose chunks did not cover every particle.
  size_t incomplete() const { return pending_.size() + malformed_; }

 private:
  struct Pending {
    Snapshot snap;
    int chunk_count = 0;
    std::vector<uint8_t> seen;
    int received = 0;   // chunks
    int64_t particles = 0;  // particles in them
  };
  Pending& pending_for(const sphlcm::state_chunk_t& c);

  Sink sink_;
  size_t malformed_ = 0;
  std::map<std::pair<int64_t, int64_t>, Pending> pending_;  // (run_id, step)
};

}  // namespace vtk_export
