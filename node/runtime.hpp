// What every node shares: its name, the LCM handle on the resolved URL,
// channel names with remaps, and a 1 Hz heartbeat.
#pragma once

#include "node/channels.hpp"

#include <lcm/lcm-cpp.hpp>
#include <sphlcm/heartbeat_t.hpp>

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace node {

struct NodeOptions {
  std::string lcm_url;               // --lcm-url; empty: $LCM_DEFAULT_URL or LCM's default
  std::vector<std::string> remaps;   // --remap FROM=TO
  // In-process use (tests, composed nodes): share this handle instead of
  // opening one from the URL; e.g. several nodes on one memq:// instance.
  std::shared_ptr<lcm::LCM> shared_lcm;
};

// Adds --lcm-url and --remap to a node's command line.
void add_common_options(CLI::App& app, NodeOptions& options);

// Parses a node's command line after expanding `--params FILE` and
// `--set KEY=VALUE` into options (node/params.hpp); a later value of a
// single-valued option wins. Returns nullopt to go on, else the exit code
// (0 for --help, `usage_code` for an error, which it has printed).
std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv, int usage_code);

// Microseconds since the Unix epoch.
int64_t now_utime();

class NodeRuntime {
 public:
  // Throws std::runtime_error when LCM cannot start on the URL.
  NodeRuntime(std::string name, const NodeOptions& options);

  lcm::LCM& lcm() { return *lcm_; }
  const std::string& url() const { return url_; }
  const std::string& name() const { return name_; }
  std::string channel(const char* base) const { return channels_(base); }

  // Changes state and publishes a heartbeat at once.
  void set_state(int8_t state, const std::string& text = "");
  void set_text(const std::string& text) { text_ = text; }
  void set_run_id(int64_t run_id) { run_id_ = run_id; }
  // Publishes a heartbeat if a second has passed since the last one.
  void tick();

 private:
  void publish_heartbeat();

  std::string name_;
  std::string url_;
  ChannelMap channels_;
  std::shared_ptr<lcm::LCM> lcm_;
  int8_t state_ = sphlcm::heartbeat_t::STARTING;
  std::string text_;
  int64_t run_id_ = 0;
  std::chrono::steady_clock::time_point last_beat_{};
};

}  // namespace node
