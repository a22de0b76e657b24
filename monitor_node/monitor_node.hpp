// monitor_node: follows one solver run over LCM, reassembles its chunked
// state snapshots, measures them against the exact solution, publishes the
// errors (monitor_result_t), shows them live and writes a summary at the end.
#pragma once

#include "node/exit_codes.hpp"
#include "monitor_node/live_display.hpp"
#include "node/runtime.hpp"
#include "node/snapshot_assembler.hpp"
#include "sph/config.hpp"
#include "sph/case.hpp"
#include "sph/profile.hpp"

#include <sphlcm/diagnostics_t.hpp>
#include <sphlcm/lattice_flow_t.hpp>
#include <sphlcm/monitor_result_t.hpp>
#include <sphlcm/state_chunk_t.hpp>

#include <nlohmann/json.hpp>

#include <array>
#include <cmath>
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace monitor {

struct MonitorOptions {
  node::NodeOptions node;
  std::optional<int64_t> run_id;  // follow this run; default: the first run info heard
  std::string summary_json;       // write the summary here at the end; empty: nowhere
  std::string csv_dir;            // errors_vs_time.csv and final_profile.csv; empty: none
  double timeout_s = 0;           // give up after this long without run info / progress; 0: never
  double drain_s = 0.5;           // after the solver ends, keep handling this long [s]
  size_t max_pending = 4;         // snapshots waiting for chunks at once
  bool quiet = false;             // no live display
  // The node's parameters: its command line, --params FILE and --set
  // (node/cli_fields.hpp, node/params.hpp).
  template <class V> void visit(V& v) {
    v.field("run-id", run_id, schema::non_negative(), "follow this run (default: the first run info heard)");
    v.field("summary-json", summary_json, schema::any_value(), "write the summary here at the end");
    v.field("csv", csv_dir, schema::any_value(), "write DIR/errors_vs_time.csv and DIR/final_profile.csv at the end");
    v.field("timeout", timeout_s, schema::non_negative(),
            "give up after SECONDS without run info or progress (default: never)");
    v.field("quiet", quiet, schema::any_value(), "no live display");
  }
};

// One analysed snapshot. Profile errors are NaN without an exact solution.
struct ErrorSample {
  double t = 0;                      // [s]
  int64_t step = 0;
  double l2_rel = NAN, linf_rel = NAN;  // [-]
  double max_density_variation = 0;  // max |rho - rho0| / rho0 over fluid [-]
  double residual_mean = NAN, residual_max = NAN;  // diagnostics of this step, else the latest [-]
};

// Cylinder-lattice quantities over time, from the solver's lattice_flow_t.
struct LatticeSample {
  double t = 0;                       // [s]
  int64_t step = 0;
  double superficial_velocity = 0;    // mean u over the cell area [m/s]
  double drag_per_length = 0;         // fluid force on the cylinder [N/m]
  double drag_coefficient = 0;        // K = rho0 F L^2 / (mu U_s) [-]
  double permeability = 0;            // k = nu U_s / F [m^2]
  double steady_state_change = 0;     // |U_s(t) - U_s(0.9 t)| / |U_s(t)| [-]
};

// Why run() returned.
enum class EndReason { None, FinalSnapshot, SolverEnded, EndOfLog, Stopped, Timeout };
const char* to_string(EndReason reason);

// Channels the monitor listens on, for per-channel counters.
enum class Input { State, Diagnostics, RunInfo, Heartbeat, LatticeFlow };
inline constexpr size_t kInputs = 5;
const char* to_string(Input input);

struct Counters {
  int64_t snapshots_complete = 0;
  int64_t snapshots_incomplete = 0;
  std::array<int64_t, kInputs> bad{};  // undecodable or inconsistent, per Input
  int64_t foreign_run = 0;             // messages of another run id
  int64_t before_run_info = 0;         // state / diagnostics before the run was known
  int64_t duplicate_chunks = 0;
  int64_t bad_total() const;
};

class MonitorNode {
 public:
  // Subscribes at once, so messages published after this are not missed
  // (memq:// drops those with no subscriber). Throws std::runtime_error when
  // LCM cannot start on the URL.
  explicit MonitorNode(MonitorOptions options);
  ~MonitorNode();
  MonitorNode(const MonitorNode&) = delete;
  MonitorNode& operator=(const MonitorNode&) = delete;

  // Handles messages until the run ends (see EndReason), then writes the
  // summary and CSV files; returns an ExitCode. Throws std::runtime_error
  // (or std::filesystem::filesystem_error) when an output cannot be written.
  int run();

  // "ok" (the snapshot at t_end was analysed), "interrupted" or "incomplete".
  std::string status() const;
  EndReason end_reason() const { return end_reason_; }
  bool has_run() const { return run_.has_value(); }
  std::optional<int64_t> run_id() const;
  // The followed run's config, from its run info; null before.
  const sph::Config* config() const { return run_ ? &run_->config : nullptr; }
  const std::vector<ErrorSample>& series() const { return series_; }
  const std::vector<LatticeSample>& lattice_series() const { return lattice_; }
  // Binned profile of the last analysed snapshot (cases with an exact solution).
  const std::optional<sph::Profile>& last_profile() const { return profile_; }
  const std::optional<sphlcm::diagnostics_t>& last_diagnostics() const { return diagnostics_; }
  const Counters& counters() const { return counters_; }
  // As written to --summary-json.
  nlohmann::json summary() const;

 private:
  struct Run {
    Run(int64_t id, sph::Config config, int particles, size_t max_pending);
    int64_t id;
    sph::Config config;
    int particles;
    const sph::Case& unit;
    sph::History history;  // the case's scalars at each analysed snapshot
    node::SnapshotAssembler assembler;
  };
  using Clock = std::chrono::steady_clock;

  void on_state(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void on_diagnostics(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void on_run_info(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void on_heartbeat(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void on_lattice_flow(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  // Runs a handler body; an exception must never escape into LCM.
  template <class F> void guarded(Input input, F&& body);
  void count_bad(Input input) { ++counters_.bad[static_cast<size_t>(input)]; }

  void analyse(const node::Snapshot& snap);
  void publish_result(const ErrorSample& sample);
  bool is_final(double t) const;
  // The run is over: keep handling what is queued for drain_s, then stop.
  void start_drain();
  void check_end();
  void finish();
  MonitorView view() const;
  void write_outputs() const;

  MonitorOptions options_;
  node::NodeRuntime runtime_;
  std::string monitor_channel_, run_info_channel_;
  std::vector<lcm::Subscription*> subscriptions_;
  LiveDisplay display_;

  std::optional<Run> run_;
  std::vector<ErrorSample> series_;
  std::vector<LatticeSample> lattice_;
  std::optional<sph::Profile> profile_;  // with exact values; absent for cases without
  sph::Scalars scalars_;                 // the case's scalars of the last snapshot
  std::optional<sphlcm::diagnostics_t> diagnostics_;
  Counters counters_;
  bool final_analysed_ = false;
  int64_t final_step_ = 0;
  std::optional<Clock::time_point> drain_until_;
  Clock::time_point last_progress_;
  // Last heartbeat of our run's solver: stopped long after it went silent
  // (the solver died), the run is "incomplete", not "interrupted".
  std::optional<Clock::time_point> solver_heard_;
  // First and latest step heard of, for rates when diagnostics carry none.
  struct Seen {
    Clock::time_point wall;
    int64_t step;
    double t;
  };
  std::optional<Seen> first_seen_, last_seen_;
  void saw(int64_t step, double t);
  EndReason end_reason_ = EndReason::None;
  int64_t unusable_run_id_ = 0;  // run whose config did not parse, reported once

  // Reused across messages: decode into these, no allocation per message.
  sphlcm::state_chunk_t chunk_;
  sphlcm::monitor_result_t result_;
};

}  // namespace monitor
