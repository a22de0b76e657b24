// Decoding untrusted LCM payloads. The generated decode trusts array counts
// (a huge n allocates gigabytes before it notices the payload is short) and
// throws on bad string lengths, so every monitor handler decodes through here.
#pragma once

#include <lcm/lcm-cpp.hpp>
#include <sphlcm/state_chunk_t.hpp>

#include <exception>

namespace monitor {

// Types without variable arrays: decode's own bounds checks suffice.
template <class T>
bool counts_fit(const lcm::ReceiveBuffer&, const T&) {
  return true;
}
// state_chunk_t: n must fit the bytes present, checked before decode allocates.
bool counts_fit(const lcm::ReceiveBuffer& rbuf, const sphlcm::state_chunk_t&);

// True when the payload is exactly one well-formed T (fingerprint included).
// Never throws.
template <class T>
bool safe_decode(const lcm::ReceiveBuffer& rbuf, T& msg) {
  if (!counts_fit(rbuf, msg)) return false;
  try {
    const int size = static_cast<int>(rbuf.data_size);
    return size >= 0 && msg.decode(rbuf.data, 0, size) == size;
  } catch (const std::exception&) {  // length_error / bad_alloc on hostile counts
    return false;
  }
}

}  // namespace monitor
