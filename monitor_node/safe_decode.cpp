#include "monitor_node/safe_decode.hpp"

#include <cstdint>

namespace monitor {

namespace {
// state_chunk_t layout: fingerprint, 3 x int64 + double, 4 x int32, then n,
// then kind[n] (1 byte) and six double arrays.
constexpr uint32_t kCountOffset = 8 + 4 * 8 + 4 * 4;
constexpr uint32_t kHeaderBytes = kCountOffset + 4;
constexpr uint32_t kBytesPerParticle = 1 + 6 * 8;
}  // namespace

bool counts_fit(const lcm::ReceiveBuffer& rbuf, const sphlcm::state_chunk_t&) {
  if (rbuf.data_size < kHeaderBytes) return false;
  const auto* b = static_cast<const uint8_t*>(rbuf.data) + kCountOffset;
  const int32_t n = static_cast<int32_t>((uint32_t(b[0]) << 24) | (uint32_t(b[1]) << 16) |
                                         (uint32_t(b[2]) << 8) | uint32_t(b[3]));
  return n >= 0 && static_cast<uint64_t>(n) * kBytesPerParticle <= rbuf.data_size - kHeaderBytes;
}

}  // namespace monitor
