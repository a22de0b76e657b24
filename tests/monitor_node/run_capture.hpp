// Test support for monitor_node: one small solver run on a shared memq://
// LCM, monitored live, with every message the solver published recorded, so
// tests can replay it (reordered, damaged, foreign) into fresh monitors.
#pragma once

#include "monitor_node/monitor_node.hpp"

#include <lcm/lcm-cpp.hpp>
#include <nlohmann/json.hpp>
#include <sphlcm/monitor_result_t.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace monitor_test {

struct Message {
  std::string channel;
  std::vector<uint8_t> data;
  int64_t utime = 0;
};

// Records what the solver publishes (raw bytes); the monitor's own results
// and heartbeats are kept apart.
class Recorder {
 public:
  explicit Recorder(lcm::LCM& lcm);
  ~Recorder();
  std::vector<Message> solver;                     // in publish order
  std::vector<sphlcm::monitor_result_t> results;  // SPH_MONITOR

 private:
  void on_message(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  lcm::LCM& lcm_;
  lcm::Subscription* sub_;
};

struct LiveRun {
  nlohmann::json solver_summary;
  nlohmann::json monitor_summary;
  std::vector<monitor::ErrorSample> series;
  std::vector<Message> messages;                   // the solver's
  std::vector<sphlcm::monitor_result_t> results;  // the monitor's
  int64_t run_id = 0;
  int snapshots_published = 0;
  int chunks_per_snapshot = 0;
};

// The run, done once per process: ~1 s.
const LiveRun& live_run();

// A quiet monitor on the given handle.
monitor::MonitorOptions monitor_options(std::shared_ptr<lcm::LCM> lcm = nullptr);

// Publishes `messages` on a fresh memq:// LCM with a monitor subscribed,
// then runs the monitor to its end.
struct Replay {
  std::shared_ptr<lcm::LCM> lcm;
  std::unique_ptr<monitor::MonitorNode> monitor;
  int exit_code = -1;
};
Replay replay(const std::vector<Message>& messages, monitor::MonitorOptions options = monitor_options());

// Helpers over recorded messages.
bool is_channel(const Message& m, const char* base);
template <class T>
T decode(const Message& m) {
  T msg;
  if (msg.decode(m.data.data(), 0, static_cast<int>(m.data.size())) < 0) throw std::runtime_error("decode");
  return msg;
}
template <class T>
Message encode(const std::string& channel, const T& msg) {
  Message m{channel, std::vector<uint8_t>(msg.getEncodedSize()), 0};
  msg.encode(m.data.data(), 0, static_cast<int>(m.data.size()));
  return m;
}

// Relative difference, for comparing error numbers.
double rel_diff(double a, double b);

}  // namespace monitor_test
