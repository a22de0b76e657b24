// The launcher's loop: starts nodes in order (waiting for READY where asked),
// relays their output, respawns, and ends the launch when the required node
// exits, a node fails to come up, or the launcher is told to stop. Stopping
// goes through the running nodes in reverse start order: SIGINT, then
// SIGTERM, then SIGKILL, to each node's whole process group.
#pragma once

#include "launcher/heartbeat_watch.hpp"
#include "launcher/output.hpp"
#include "launcher/process.hpp"
#include "launcher/resolve.hpp"

#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace launcher {

struct StopTimings {
  double after_sigint = 3.0;   // [s] before SIGTERM
  double after_sigterm = 2.0;  // [s] before SIGKILL
  double after_sigkill = 2.0;  // [s] before giving up on the node
};

struct NodeReport {
  std::string name;
  bool required = false;
  int starts = 0;
  std::optional<ExitStatus> exit;  // of the last run
  int stop_signal = 0;             // last signal the launcher sent, 0 if none
  std::string note;                // why the launch failed on this node, if it did
  std::string summary() const;     // one line for the end of the launch
};

struct SupervisorResult {
  int exit_code = 0;
  std::vector<NodeReport> nodes;
};

class Supervisor {
 public:
  // Node output goes to `terminal_fd` and <run_dir>/<name>.log; the
  // launcher's own messages to `console`. `watch` may be null if no node
  // has wait_ready. Stop requests come from node::stop_requested().
  Supervisor(std::vector<NodeCommand> nodes, const std::string& run_dir, int terminal_fd, LineWriter& console,
             HeartbeatWatch* watch, StopTimings timings = {});
  ~Supervisor();
  SupervisorResult run();

 private:
  using Clock = std::chrono::steady_clock;
  struct Slot;
  enum class Phase { Starting, Running, Grace, Stopping, Done };

  void step();
  void step_starting();
  void step_respawns();
  void step_stopping();
  void poll_io(int timeout_ms);
  void read_fd(Slot& s, int fd);
  void drain(Slot& s);
  void take_heartbeats();
  void reap();
  void on_exit(Slot& s);
  void on_stop_request();
  bool start(Slot& s);
  void fail(Slot& s, const std::string& why);
  void begin_grace(double seconds);
  void begin_stop();
  bool any_running() const;
  void say(const std::string& text) { console_.line(text); console_.flush(); }

  std::vector<std::unique_ptr<Slot>> slots_;
  int terminal_fd_;
  bool terminal_is_tty_;
  LineWriter& console_;
  HeartbeatWatch* watch_;
  StopTimings timings_;
  Phase phase_ = Phase::Starting;
  size_t next_ = 0;                 // next node to start
  Slot* awaiting_ready_ = nullptr;  // node whose READY gates the next start
  Clock::time_point deadline_{};    // of the READY wait or the grace period
  std::vector<Slot*> stop_order_;
  size_t stopping_ = 0;
  std::optional<int> exit_code_;
};

}  // namespace launcher
