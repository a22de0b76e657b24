#include "monitor_node/snapshot_assembler.hpp"

#include <algorithm>
#include <cmath>

namespace monitor {

SnapshotAssembler::SnapshotAssembler(int particles, size_t max_pending)
    : particles_(particles), max_pending_(std::max<size_t>(1, max_pending)) {}

bool SnapshotAssembler::valid(const sphlcm::state_chunk_t& c) const {
  const auto n = static_cast<size_t>(c.n);
  if (c.total_particles != particles_ || c.n < 1 || c.chunk_count < 1 ||
      c.chunk_count > c.total_particles || c.chunk_index < 0 || c.chunk_index >= c.chunk_count ||
      c.particle_offset < 0 || int64_t(c.particle_offset) + c.n > c.total_particles)
    return false;
  if (c.kind.size() != n || c.y.size() != n || c.u.size() != n || c.rho.size() != n ||
      c.x.size() != n || c.v.size() != n || c.p.size() != n)
    return false;
  // NaN or Inf in a field the analysis uses makes the chunk unusable.
  auto finite = [](const std::vector<double>& v) {
    return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
  };
  return std::isfinite(c.t) && c.step >= 0 && finite(c.y) && finite(c.u) && finite(c.rho);
}

SnapshotAssembler::Pending& SnapshotAssembler::pending_for(const sphlcm::state_chunk_t& c) {
  for (auto& p : pending_)
    if (p.snap.step == c.step) return p;
  if (pending_.size() >= max_pending_) {  // give up on the oldest step
    const auto oldest = std::min_element(pending_.begin(), pending_.end(), [](auto& a, auto& b) {
      return a.snap.step < b.snap.step;
    });
    drop(oldest - pending_.begin());
    ++incomplete_;
  }
  if (spare_.empty()) spare_.emplace_back();
  pending_.push_back(std::move(spare_.back()));
  spare_.pop_back();
  Pending& p = pending_.back();
  p.snap.step = c.step;
  p.snap.t = c.t;
  p.snap.total = c.total_particles;
  for (auto* v : {&p.snap.y, &p.snap.u, &p.snap.rho}) v->resize(c.total_particles);
  p.snap.kind.resize(c.total_particles);
  p.chunk_count = c.chunk_count;
  p.chunks_received = p.particles_received = 0;
  p.chunk_seen.assign(c.chunk_count, 0);
  p.particle_seen.assign(c.total_particles, 0);
  return p;
}

void SnapshotAssembler::drop(size_t index) {
  spare_.push_back(std::move(pending_[index]));
  pending_.erase(pending_.begin() + index);
}

SnapshotAssembler::Result SnapshotAssembler::add(const sphlcm::state_chunk_t& c) {
  if (!valid(c)) return Result::Invalid;
  if (any_done_ && c.step <= last_done_step_) return Result::Duplicate;
  Pending& p = pending_for(c);
  if (p.chunk_count != c.chunk_count || p.snap.t != c.t) return Result::Invalid;
  if (p.chunk_seen[c.chunk_index]) return Result::Duplicate;
  const int lo = c.particle_offset, n = c.n;
  if (std::any_of(p.particle_seen.begin() + lo, p.particle_seen.begin() + lo + n,
                  [](uint8_t s) { return s != 0; }))
    return Result::Invalid;
  std::fill(p.particle_seen.begin() + lo, p.particle_seen.begin() + lo + n, 1);
  std::copy(c.kind.begin(), c.kind.end(), p.snap.kind.begin() + lo);
  std::copy(c.y.begin(), c.y.end(), p.snap.y.begin() + lo);
  std::copy(c.u.begin(), c.u.end(), p.snap.u.begin() + lo);
  std::copy(c.rho.begin(), c.rho.end(), p.snap.rho.begin() + lo);
  p.chunk_seen[c.chunk_index] = 1;
  ++p.chunks_received;
  p.particles_received += n;
  if (p.chunks_received < p.chunk_count) return Result::Stored;
  if (p.particles_received != p.snap.total) {  // chunks left a gap: not a usable snapshot
    drop(&p - pending_.data());
    ++incomplete_;
    return Result::Invalid;
  }

  const int64_t step = p.snap.step;
  std::swap(done_, p.snap);  // done_'s old buffers go back to spare_ with p
  drop(&p - pending_.data());
  any_done_ = true;
  last_done_step_ = step;
  // Older snapshots still waiting will not complete usefully: drop them.
  for (size_t i = pending_.size(); i-- > 0;)
    if (pending_[i].snap.step < step) {
      drop(i);
      ++incomplete_;
    }
  return Result::Completed;
}

void SnapshotAssembler::abandon_pending() {
  incomplete_ += static_cast<int64_t>(pending_.size());
  while (!pending_.empty()) drop(pending_.size() - 1);
}

}  // namespace monitor
