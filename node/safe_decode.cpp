#include "node/safe_decode.hpp"

#include <cstdint>
#include <initializer_list>

namespace node {

namespace {
// A field of the wire layout: a fixed number of bytes, or a string (int32
// length including the NUL, then the bytes).
constexpr int kString = 0;
constexpr int kFingerprint = 8;

int32_t read_int32(const uint8_t* p) {
  return static_cast<int32_t>((uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) |
                              uint32_t(p[3]));
}

// Walks `layout`; true when every field, string bodies included, lies inside
// the payload. `end` receives the offset after the last field.
bool fields_fit(const lcm::ReceiveBuffer& rbuf, std::initializer_list<int> layout, uint64_t* end = nullptr) {
  const auto* data = static_cast<const uint8_t*>(rbuf.data);
  const uint64_t size = rbuf.data_size;
  uint64_t pos = 0;
  for (int bytes : layout) {
    if (bytes == kString) {
      if (pos + 4 > size) return false;
      const int32_t len = read_int32(data + pos);
      pos += 4;
      if (len < 1 || pos + static_cast<uint64_t>(len) > size) return false;
      pos += static_cast<uint64_t>(len);
    } else {
      pos += static_cast<uint64_t>(bytes);
      if (pos > size) return false;
    }
  }
  if (end) *end = pos;
  return true;
}
}  // namespace

bool counts_fit(const lcm::ReceiveBuffer& rbuf, const sphlcm::state_chunk_t&) {
  // utime run_id step t | chunk_index chunk_count particle_offset total_particles | n
  uint64_t pos = 0;
  if (!fields_fit(rbuf, {kFingerprint, 8, 8, 8, 8, 4, 4, 4, 4, 4}, &pos)) return false;
  const int32_t n = read_int32(static_cast<const uint8_t*>(rbuf.data) + pos - 4);
  constexpr uint64_t kBytesPerParticle = 1 + 6 * 8;  // kind, then x y u v rho p
  return n >= 0 && static_cast<uint64_t>(n) * kBytesPerParticle <= rbuf.data_size - pos;
}

bool counts_fit(const lcm::ReceiveBuffer& rbuf, const sphlcm::run_info_t&) {
  // utime run_id start_utime | case_name pressure_gradient config_yaml version | particles fluid_particles
  return fields_fit(rbuf, {kFingerprint, 8, 8, 8, kString, kString, kString, kString, 4, 4});
}

bool counts_fit(const lcm::ReceiveBuffer& rbuf, const sphlcm::lattice_flow_t&) {
  // utime run_id step t | seven doubles | nbins, then y u_mid u_edge
  uint64_t pos = 0;
  if (!fields_fit(rbuf, {kFingerprint, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 8, 4}, &pos)) return false;
  const int32_t n = read_int32(static_cast<const uint8_t*>(rbuf.data) + pos - 4);
  return n >= 0 && static_cast<uint64_t>(n) * 3 * 8 <= rbuf.data_size - pos;
}

bool counts_fit(const lcm::ReceiveBuffer& rbuf, const sphlcm::monitor_result_t&) {
  // utime run_id step t | nbins, then y u_sph u_exact | five doubles, three int64
  uint64_t pos = 0;
  if (!fields_fit(rbuf, {kFingerprint, 8, 8, 8, 8, 4}, &pos)) return false;
  const int32_t n = read_int32(static_cast<const uint8_t*>(rbuf.data) + pos - 4);
  return n >= 0 && static_cast<uint64_t>(n) * 3 * 8 + 8 * 8 <= rbuf.data_size - pos;
}

bool counts_fit(const lcm::ReceiveBuffer& rbuf, const sphlcm::heartbeat_t&) {
  // utime node pid state text run_id
  return fields_fit(rbuf, {kFingerprint, 8, kString, 4, 1, kString, 8});
}

}  // namespace node
