// Wall time of the phases of a parallel region, per thread, summed over
// its calls: what a benchmark reads to see where a region's time goes
// (sph_bench --phases times the list rebuild's, docs/performance.md). Off
// unless a PhaseTimes is attached: then a mark is one predictable branch
// and no clock is read, so the region's code stays the same either way.
#pragma once

#include <array>
#include <chrono>

namespace sph {

struct PhaseTimes {
  static constexpr int kThreads = 8;  // threads past these are not timed
  static constexpr int kPhases = 8;
  // seconds[t][p]: thread t's time in phase p, summed over the calls.
  std::array<std::array<double, kPhases>, kThreads> seconds{};
  long calls = 0;
  int threads = 0;  // the most threads a call had
};

// One thread's clock through one call of the region: mark(p) adds the
// time since the last mark (or since the clock was made) to phase p.
class PhaseClock {
 public:
  PhaseClock(PhaseTimes* times, int thread)
      : times_(times != nullptr && thread < PhaseTimes::kThreads ? times : nullptr), thread_(thread) {
    if (times_) last_ = Clock::now();
  }
  void mark(int phase) {
    if (!times_) return;
    const auto now = Clock::now();
    times_->seconds[thread_][phase] += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

 private:
  using Clock = std::chrono::steady_clock;
  PhaseTimes* times_;
  int thread_;
  Clock::time_point last_{};
};

}  // namespace sph
