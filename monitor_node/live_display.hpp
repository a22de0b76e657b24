// The monitor's live view: on a terminal a compact table redrawn in place
// (ANSI cursor-up + clear) at most ~4 Hz; otherwise a plain line at most
// every ~2 s, so logs of a long run stay short.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

namespace monitor {

// What the display shows; MonitorNode fills it only when a redraw is due.
struct MonitorView {
  bool have_run = false;
  std::string run_info_channel;  // shown while waiting for run info
  int64_t run_id = 0;
  std::string case_name, formulation;
  int64_t step = -1;             // latest step heard of (diagnostics or state) [-]
  double t = NAN, t_end = NAN;   // [s]
  int64_t errors_step = -1;      // step of the last analysed snapshot [-]
  double l2_rel = NAN, linf_rel = NAN, max_density_variation = NAN;  // [-]
  double residual_mean = NAN, residual_max = NAN;                    // [-]
  double steps_per_s = NAN;      // solver steps per wall second [1/s]
  double eta_s = NAN;            // wall time left [s]
  bool have_lattice = false;      // cylinder lattice quantities below are set
  double superficial_velocity = NAN, drag_per_length = NAN, steady_state_change = NAN;
  int64_t snapshots_complete = 0, snapshots_incomplete = 0;
  int64_t messages_bad = 0, messages_foreign_run = 0, messages_before_run_info = 0;
};

class LiveDisplay {
 public:
  enum class Mode { Off, Table, Lines };
  // Off when quiet, Table when stdout is a terminal, else Lines.
  static Mode choose(bool quiet);

  explicit LiveDisplay(Mode mode, std::FILE* out = stdout);
  Mode mode() const { return mode_; }
  // A redraw is due: enabled and its period has passed.
  bool due() const;
  void show(const MonitorView& view);

 private:
  void show_table(const MonitorView& v);
  void show_line(const MonitorView& v);

  Mode mode_;
  std::FILE* out_;
  int lines_drawn_ = 0;  // table lines to move back over on the next redraw
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace monitor
