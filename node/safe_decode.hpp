// Decoding untrusted LCM payloads. The generated decode trusts counts: a huge
// array count allocates gigabytes before it notices the payload is short, a
// negative string length throws, and INT32_MIN wraps to a 2 GB read past the
// buffer. So every node decodes received bytes through here, which checks the
// counts against the bytes present first.
#pragma once

#include <lcm/lcm-cpp.hpp>
#include <sphlcm/heartbeat_t.hpp>
#include <sphlcm/lattice_flow_t.hpp>
#include <sphlcm/monitor_result_t.hpp>
#include <sphlcm/run_info_t.hpp>
#include <sphlcm/state_chunk_t.hpp>

#include <exception>

namespace node {

// Types of fixed size (no strings, no arrays): decode's own checks suffice.
template <class T>
bool counts_fit(const lcm::ReceiveBuffer&, const T&) {
  return true;
}
// Every count and string length fits the payload. These follow the field
// order of lcmtypes/*.lcm: a type change there must be mirrored (the tests
// decode real messages through here, so a mismatch fails them).
bool counts_fit(const lcm::ReceiveBuffer& rbuf, const sphlcm::state_chunk_t&);
bool counts_fit(const lcm::ReceiveBuffer& rbuf, const sphlcm::run_info_t&);
bool counts_fit(const lcm::ReceiveBuffer& rbuf, const sphlcm::heartbeat_t&);
bool counts_fit(const lcm::ReceiveBuffer& rbuf, const sphlcm::lattice_flow_t&);
bool counts_fit(const lcm::ReceiveBuffer& rbuf, const sphlcm::monitor_result_t&);

// True when the payload is exactly one well-formed T (fingerprint included).
// Never throws.
template <class T>
bool safe_decode(const lcm::ReceiveBuffer& rbuf, T& msg) {
  if (!counts_fit(rbuf, msg)) return false;
  try {
    const int size = static_cast<int>(rbuf.data_size);
    return size >= 0 && msg.decode(rbuf.data, 0, size) == size;
  } catch (const std::exception&) {  // length_error / bad_alloc: belt and braces
    return false;
  }
}

}  // namespace node
