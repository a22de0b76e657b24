#include "tools/export/snapshot_stream.hpp"

#include <algorithm>

namespace vtk_export {

namespace {
bool self_consistent(const sphlcm::state_chunk_t& c) {
  const size_t n = static_cast<size_t>(c.n);
  return c.n >= 0 && c.total_particles > 0 && c.chunk_count > 0 && c.chunk_index >= 0 &&
         c.chunk_index < c.chunk_count && c.particle_offset >= 0 &&
         int64_t(c.particle_offset) + c.n <= c.total_particles && c.kind.size() == n &&
         c.x.size() == n && c.y.size() == n && c.u.size() == n && c.v.size() == n &&
         c.rho.size() == n && c.p.size() == n;
}

template <class T>
void place(std::vector<T>& dst, const std::vector<T>& src, int offset) {
  std::copy(src.begin(), src.end(), dst.begin() + offset);
}
}  // namespace

SnapshotStream::Pending& SnapshotStream::pending_for(const sphlcm::state_chunk_t& c) {
  Pending& p = pending_[{c.run_id, c.step}];
  if (p.chunk_count == 0) {
    const size_t total = c.total_particles;
    p.snap.run_id = c.run_id;
    p.snap.step = c.step;
    p.snap.t = c.t;
    p.snap.kind.assign(total, 0);
    for (auto* a : {&p.snap.x, &p.snap.y, &p.snap.u, &p.snap.v, &p.snap.rho, &p.snap.p}) a->assign(total, 0.0);
    p.chunk_count = c.chunk_count;
    p.seen.assign(c.chunk_count, 0);
  }
  return p;
}

bool SnapshotStream::add(const sphlcm::state_chunk_t& c) {
  if (!self_consistent(c)) return false;
  Pending& p = pending_for(c);
  if (p.chunk_count != c.chunk_count || p.snap.size() != size_t(c.total_particles)) return false;
  if (p.seen[c.chunk_index]) return true;
  p.seen[c.chunk_index] = 1;
  ++p.received;
  p.particles += c.n;
  place(p.snap.kind, c.kind, c.particle_offset);
  place(p.snap.x, c.x, c.particle_offset);
  place(p.snap.y, c.y, c.particle_offset);
  place(p.snap.u, c.u, c.particle_offset);
  place(p.snap.v, c.v, c.particle_offset);
  place(p.snap.rho, c.rho, c.particle_offset);
  place(p.snap.p, c.p, c.particle_offset);
  if (p.received == p.chunk_count) {
    const bool covered = p.particles == int64_t(p.snap.size());
    if (covered) sink_(p.snap);
    else ++malformed_;
    pending_.erase({c.run_id, c.step});
  }
  return true;
}

}  // namespace vtk_export
