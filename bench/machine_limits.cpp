// What one core of this machine can do, for the performance estimate in
// docs/performance.md: the clock (a chain of dependent integer adds, one a
// cycle on every x86 core since the Pentium), and the throughput, in the
// pair loops' own vector type (sph/simd.hpp), of fused multiply-adds, square
// roots and divisions. Independent chains keep every pipeline busy, so each
// figure is the limit that operation alone would set. Also what OpenMP's
// fork and join cost: an empty parallel loop, and a barrier, on one thread
// and on the whole team (a pass over the particles pays one region); and the
// fused multiply-adds of the whole team together, each thread on its own
// registers: what the cores give when nothing is shared between them; and
// how long a cache line written by one thread takes to reach another and
// come back (what anything two threads share costs: on the development VM
// it changes by several times from one minute to the next,
// docs/performance.md); and how fast one thread, and the whole team,
// read and write memory beyond the caches.
//
//   build/bin/machine_limits [--seconds S]     (default 0.5 s a measurement)
#include "sph/simd.hpp"

#include <omp.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
using sph::simd::Vec;
constexpr int kChains = 12;  // independent accumulators: more than latency x ports

// Runs body(reps) with growing reps until it takes `budget` seconds; returns
// operations per second, `ops_per_rep` operations a repetition.
template <class F>
double rate(double budget, double ops_per_rep, F&& body) {
  for (long reps = 1 << 16;; reps *= 2) {
    const auto t0 = Clock::now();
    body(reps);
    const double s = std::chrono::duration<double>(Clock::now() - t0).count();
    if (s >= budget) return ops_per_rep * reps / s;
  }
}

// Keeps the compiler from folding a result away.
template <class T>
void keep(const T& v) {
  asm volatile("" : : "g"(&v) : "memory");
}

// Eight dependent adds an iteration, so the loop's own counter and branch
// (which run beside them) do not set the pace.
double add_chain(long reps) {
  long x = 0;
  for (long i = 0; i < reps; ++i)
    asm volatile(
        "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\t"
        "add $1, %0\n\tadd $1, %0\n\tadd $1, %0\n\tadd $1, %0"
        : "+r"(x));
  return static_cast<double>(x);
}

template <class Op>
void vector_chains(long reps, Op op) {
  Vec acc[kChains];
  for (int c = 0; c < kChains; ++c) acc[c] = 1.0 + 1e-3 * c;
  const Vec a = 0.999999, b = 1e-7;
  for (long i = 0; i < reps; ++i)
    for (int c = 0; c < kChains; ++c) acc[c] = op(acc[c], a, b);
  for (int c = 0; c < kChains; ++c) keep(acc[c]);
}

}  // namespace

// Seconds one empty `parallel for` over `threads` iterations takes (kind
// 0), or one barrier inside a region (kind 1: a region of 64 barriers, less
// a region's cost, over 64), on `threads` threads.
double omp_cost(double budget, int threads, int kind) {
  omp_set_num_threads(threads);
  std::vector<double> sink(threads);  // one slot a thread: no shared writes
  const auto region = [&](long reps) {
    for (long r = 0; r < reps; ++r) {
#pragma omp parallel for schedule(static)
      for (int i = 0; i < threads; ++i) sink[i] += 1.0;
    }
  };
  const double per_region = 1.0 / rate(budget, 1, region);
  if (kind == 0) return per_region;
  const double per_barriers = 1.0 / rate(budget, 1, [](long reps) {
    for (long r = 0; r < reps; ++r) {
#pragma omp parallel
      for (int k = 0; k < 64; ++k) {
#pragma omp barrier
      }
    }
  });
  return (per_barriers - per_region) / 64;
}

// Seconds a cache line takes from thread 0 to thread 1 and back: the two
// take turns advancing one counter, each spinning until it is its turn.
// 0 if the region did not get two threads.
double line_round_trip(double budget) {
  omp_set_num_threads(2);
  int team = 2;
  const double per = 1.0 / rate(budget, 1, [&team](long reps) {
    alignas(64) std::atomic<long> turn{0};
#pragma omp parallel
    {
      const long me = omp_get_thread_num();
      if (me == 0) team = omp_get_num_threads();
      if (omp_get_num_threads() == 2) {
        for (long r = 0; r < reps; ++r) {
          while (turn.load(std::memory_order_acquire) != 2 * r + me) {
          }
          turn.store(2 * r + me + 1, std::memory_order_release);
        }
      }
    }
  });
  return team == 2 ? per : 0.0;
}

// Bytes a second that `threads` threads read (write = false) or write
// in a buffer larger than the caches, each thread its own contiguous part,
// `budget` seconds of whole passes (the first, untimed, maps the pages).
double memory_rate(double budget, int threads, bool write, std::vector<double>& buffer) {
  omp_set_num_threads(threads);
  const long n = static_cast<long>(buffer.size());
  double* data = buffer.data();
  const auto pass = [&](double value) {
#pragma omp parallel
    {
      const long t = omp_get_thread_num(), k = omp_get_num_threads();
      const long lo = n * t / k / sph::simd::kLanes * sph::simd::kLanes;
      const long hi = n * (t + 1) / k / sph::simd::kLanes * sph::simd::kLanes;
      if (write) {
        std::fill(data + lo, data + hi, value);
      } else {
        Vec sum[4] = {0.0, 0.0, 0.0, 0.0};  // independent adds: the loads set the pace
        for (long i = lo; i + 4 * sph::simd::kLanes <= hi; i += 4 * sph::simd::kLanes)
          for (int c = 0; c < 4; ++c)
            sum[c] += Vec(data + i + c * sph::simd::kLanes, std::experimental::element_aligned);
        keep(sum);
      }
    }
  };
  pass(1.0);
  long passes = 0;
  double s = 0.0;
  const auto t0 = Clock::now();
  do {
    pass(static_cast<double>(passes));
    ++passes;
    s = std::chrono::duration<double>(Clock::now() - t0).count();
  } while (s < budget);
  return passes * static_cast<double>(n) * sizeof(double) / s;
}

int main(int argc, char** argv) {
  double budget = 0.5;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--seconds") && i + 1 < argc) budget = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "usage: machine_limits [--seconds S]\n");
      return 2;
    }
  }
  const int lanes = sph::simd::kLanes;
  const double hz = rate(budget, 8, [](long r) { keep(add_chain(r)); });
  const double fma = rate(budget, 2.0 * lanes * kChains, [](long r) {
    vector_chains(r, [](Vec x, Vec a, Vec b) { return x * a + b; });
  });
  const double sqrt = rate(budget, 1.0 * lanes * kChains, [](long r) {
    vector_chains(r, [](Vec x, Vec, Vec b) { return std::experimental::sqrt(x) + b; });
  });
  const double div = rate(budget, 1.0 * lanes * kChains, [](long r) {
    vector_chains(r, [](Vec x, Vec a, Vec) { return a / x; });
  });
  std::printf("| quantity | one core | per cycle |\n|---|---|---|\n");
  std::printf("| clock (dependent adds / s) | %.3g Hz | 1 |\n", hz);
  std::printf("| fused multiply-add, %d doubles a vector | %.3g flop/s | %.2f flop |\n", lanes, fma, fma / hz);
  std::printf("| square root (+ 1 add), %d doubles a vector | %.3g /s | %.2f |\n", lanes, sqrt, sqrt / hz);
  std::printf("| division, %d doubles a vector | %.3g /s | %.2f |\n", lanes, div, div / hz);
  const int team = omp_get_max_threads();
  for (int threads : {1, team}) {
    const double region = omp_cost(budget, threads, 0), barrier = omp_cost(budget, threads, 1);
    std::printf("| OpenMP parallel loop (fork and join), %d thread(s) | %.3g us | %.0f cycles |\n", threads,
                1e6 * region, region * hz);
    std::printf("| OpenMP barrier, %d thread(s) | %.3g us | %.0f cycles |\n", threads, 1e6 * barrier, barrier * hz);
    if (team == 1) break;
  }
  // Memory: 256 MB, beyond any cache here; the team together too.
  std::vector<double> buffer(32L << 20);
  for (const bool write : {false, true}) {
    const char* what = write ? "written" : "read";
    const double one = memory_rate(budget, 1, write, buffer);
    std::printf("| memory %s, 256 MB, one thread | %.3g GB/s | %.2f bytes |\n", what, one / 1e9, one / hz);
    if (team > 1) {
      const double all = memory_rate(budget, team, write, buffer);
      std::printf("| memory %s, 256 MB, %d threads together | %.3g GB/s | %.2f x one thread |\n", what, team,
                  all / 1e9, all / one);
    }
  }
  if (team > 1) {
    omp_set_num_threads(team);
    const double together = rate(budget, 2.0 * lanes * kChains * team, [](long r) {
#pragma omp parallel
      vector_chains(r, [](Vec x, Vec a, Vec b) { return x * a + b; });
    });
    std::printf("| fused multiply-add, %d threads together | %.3g flop/s | %.2f x one thread |\n", team, together,
                together / fma);
    if (omp_get_num_procs() > 1) {  // spinning threads on one core would take turns at the scheduler's pace
      const double trip = line_round_trip(budget);
      if (trip > 0)
        std::printf("| a cache line from thread 0 to thread 1 and back | %.3g ns | %.0f cycles |\n", 1e9 * trip,
                    trip * hz);
    }
  }
  return 0;
}
