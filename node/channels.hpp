// Channel names, in one place. Every node maps a base name through its
// remap table (--remap SPH_STATE=RUN2_STATE), so two runs can share a bus.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace node {

namespace channel {
inline constexpr const char* kState = "SPH_STATE";              // sphlcm::state_chunk_t
inline constexpr const char* kDiagnostics = "SPH_DIAGNOSTICS";  // sphlcm::diagnostics_t
inline constexpr const char* kRunInfo = "SPH_RUN_INFO";         // sphlcm::run_info_t
inline constexpr const char* kHeartbeat = "SPH_HEARTBEAT";      // sphlcm::heartbeat_t
inline constexpr const char* kMonitor = "SPH_MONITOR";          // sphlcm::monitor_result_t
inline constexpr const char* kLatticeFlow = "SPH_LATTICE_FLOW";  // sphlcm::lattice_flow_t
}  // namespace channel

class ChannelMap {
 public:
  ChannelMap() = default;
  // Each entry is FROM=TO. Throws std::invalid_argument on a malformed one
  // or a name that is not UPPER_SNAKE of at most 63 characters.
  explicit ChannelMap(const std::vector<std::string>& remaps);
  std::string operator()(const std::string& base) const;

 private:
  std::map<std::string, std::string> remap_;
};

// UPPER_SNAKE (A-Z, 0-9, _), starting with a letter, at most 63 characters.
bool valid_channel_name(const std::string& name);

}  // namespace node
