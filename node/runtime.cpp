#include "node/runtime.hpp"

#include "node/lcm_url.hpp"

#include <CLI/CLI.hpp>

#include <stdexcept>
#include <unistd.h>

namespace node {

void add_common_options(CLI::App& app, NodeOptions& o) {
  app.add_option("--lcm-url", o.lcm_url,
                 "LCM URL (default: $LCM_DEFAULT_URL, else udpm://239.255.76.67:7667?ttl=0)");
  app.add_option("--remap", o.remaps, "rename a channel, FROM=TO (repeatable)");
}

int64_t now_utime() {
  using namespace std::chrono;
  return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
}

NodeRuntime::NodeRuntime(std::string name, const NodeOptions& options)
    : name_(std::move(name)), url_(resolve_lcm_url(options.lcm_url)), channels_(options.remaps) {
  lcm_ = options.shared_lcm ? options.shared_lcm : std::make_shared<lcm::LCM>(url_);
  if (!lcm_->good()) throw std::runtime_error(name_ + ": cannot start LCM on " + url_);
  publish_heartbeat();
}

void NodeRuntime::set_state(int8_t state, const std::string& text) {
  state_ = state;
  text_ = text;
  publish_heartbeat();
}

void NodeRuntime::tick() {
  if (std::chrono::steady_clock::now() - last_beat_ >= std::chrono::seconds(1)) publish_heartbeat();
}

void NodeRuntime::publish_heartbeat() {
  sphlcm::heartbeat_t hb;
  hb.utime = now_utime();
  hb.node = name_;
  hb.pid = static_cast<int32_t>(getpid());
  hb.state = state_;
  hb.text = text_;
  hb.run_id = run_id_;
  lcm_->publish(channel(channel::kHeartbeat), &hb);
  last_beat_ = std::chrono::steady_clock::now();
}

}  // namespace node
