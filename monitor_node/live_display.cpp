#include "monitor_node/live_display.hpp"

#include <algorithm>
#include <cstdarg>
#include <unistd.h>
#include <vector>

namespace monitor {

namespace {
using Clock = std::chrono::steady_clock;

std::string fmt(const char* format, double x) {
  if (!std::isfinite(x)) return "-";
  char buf[48];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

std::string duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  char buf[32];
  if (s < 120) std::snprintf(buf, sizeof buf, "%.0fs", s);
  else if (s < 7200) std::snprintf(buf, sizeof buf, "%.0fm%02.0fs", std::floor(s / 60), std::fmod(s, 60));
  else std::snprintf(buf, sizeof buf, "%.0fh%02.0fm", std::floor(s / 3600), std::fmod(s / 60, 60));
  return buf;
}

double fraction(const MonitorView& v) {
  if (!(v.t_end > 0) || !std::isfinite(v.t)) return 0.0;
  return std::clamp(v.t / v.t_end, 0.0, 1.0);
}

std::string bar(double f, int width) {
  const int full = static_cast<int>(std::round(f * width));
  return "[" + std::string(full, '#') + std::string(width - full, '-') + "]";
}

std::string line(const char* format, ...) __attribute__((format(printf, 1, 2)));
std::string line(const char* format, ...) {
  char buf[512];
  va_list args;
  va_start(args, format);
  std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  return buf;
}
}  // namespace

LiveDisplay::Mode LiveDisplay::choose(bool quiet) {
  if (quiet) return Mode::Off;
  return isatty(STDOUT_FILENO) ? Mode::Table : Mode::Lines;
}

LiveDisplay::LiveDisplay(Mode mode, std::FILE* out) : mode_(mode), out_(out) {}

bool LiveDisplay::due() const {
  if (mode_ == Mode::Off) return false;
  const auto period = mode_ == Mode::Table ? std::chrono::milliseconds(250) : std::chrono::seconds(2);
  return last_ == Clock::time_point{} || Clock::now() - last_ >= period;
}

void LiveDisplay::show(const MonitorView& v) {
  last_ = Clock::now();
  if (mode_ == Mode::Table) show_table(v);
  else if (mode_ == Mode::Lines) show_line(v);
  std::fflush(out_);
}

void LiveDisplay::show_table(const MonitorView& v) {
  std::vector<std::string> rows;
  if (!v.have_run) {
    rows.push_back(line("sphlcm monitor: waiting for run info on %s (%lld messages ignored so far)",
                        v.run_info_channel.c_str(), static_cast<long long>(v.messages_before_run_info)));
  } else {
    rows.push_back(line("sphlcm monitor   run %lld   %s / %s", static_cast<long long>(v.run_id),
                        v.case_name.c_str(), v.formulation.c_str()));
    rows.push_back(line("step %-8lld t %s / %s s  %s %3.0f%%   steps/s %s   ETA %s",
                        static_cast<long long>(std::max<int64_t>(v.step, 0)), fmt("%.4g", v.t).c_str(),
                        fmt("%.4g", v.t_end).c_str(), bar(fraction(v), 24).c_str(),
                        100 * fraction(v), fmt("%.3g", v.steps_per_s).c_str(), duration(v.eta_s).c_str()));
    rows.push_back(line("L2 rel %s   Linf rel %s   density variation %s   (snapshot of step %lld)",
                        fmt("%.4e", v.l2_rel).c_str(), fmt("%.4e", v.linf_rel).c_str(),
                        fmt("%.3e", v.max_density_variation).c_str(),
                        static_cast<long long>(v.errors_step)));
    if (v.have_lattice)
      rows.push_back(line("superficial velocity %s m/s   drag %s N/m   steady-state change %s",
                          fmt("%.4e", v.superficial_velocity).c_str(), fmt("%.4e", v.drag_per_length).c_str(),
                          fmt("%.2e", v.steady_state_change).c_str()));
    rows.push_back(line("residual mean %s  max %s   snapshots %lld complete, %lld incomplete",
                        fmt("%.3e", v.residual_mean).c_str(), fmt("%.3e", v.residual_max).c_str(),
                        static_cast<long long>(v.snapshots_complete),
                        static_cast<long long>(v.snapshots_incomplete)));
    rows.push_back(line("messages: %lld bad, %lld of other runs, %lld before run info",
                        static_cast<long long>(v.messages_bad), static_cast<long long>(v.messages_foreign_run),
                        static_cast<long long>(v.messages_before_run_info)));
    rows.push_back("L2 rel = sqrt(sum (u-u_exact)^2 / sum u_exact^2) over y bins; "
                   "Linf rel = max|u-u_exact| / max|u_exact|;");
    rows.push_back("density variation = max |rho-rho0|/rho0 over fluid; "
                   "residual = h |sum_b (m_b/rho_b) grad_a W_ab|");
    if (v.have_lattice)
      rows.push_back("superficial velocity = mean u over the cell incl. cylinder; "
                     "steady-state change = |U(t) - U(0.9 t)| / |U(t)|");
  }
  // Back over the previous table, clear to the end of the screen, redraw.
  if (lines_drawn_ > 0) std::fprintf(out_, "\033[%dA\r\033[J", lines_drawn_);
  for (const auto& r : rows) std::fprintf(out_, "%s\n", r.c_str());
  lines_drawn_ = static_cast<int>(rows.size());
}

void LiveDisplay::show_line(const MonitorView& v) {
  if (!v.have_run) {
    std::fprintf(out_, "monitor_node: waiting for run info on %s\n", v.run_info_channel.c_str());
    return;
  }
  std::fprintf(out_,
               "monitor_node: run %lld step %lld t %s / %s s (%.0f%%) L2 rel %s Linf rel %s "
               "max|rho-rho0|/rho0 %s residual mean %s steps/s %s ETA %s\n",
               static_cast<long long>(v.run_id), static_cast<long long>(std::max<int64_t>(v.step, 0)),
               fmt("%.4g", v.t).c_str(), fmt("%.4g", v.t_end).c_str(), 100 * fraction(v),
               fmt("%.4e", v.l2_rel).c_str(), fmt("%.4e", v.linf_rel).c_str(),
               fmt("%.3e", v.max_density_variation).c_str(), fmt("%.3e", v.residual_mean).c_str(),
               fmt("%.3g", v.steps_per_s).c_str(), duration(v.eta_s).c_str());
  if (v.have_lattice)
    std::fprintf(out_, "monitor_node: superficial velocity %s m/s drag %s N/m steady-state change %s\n",
                 fmt("%.4e", v.superficial_velocity).c_str(), fmt("%.4e", v.drag_per_length).c_str(),
                 fmt("%.2e", v.steady_state_change).c_str());
}

}  // namespace monitor
