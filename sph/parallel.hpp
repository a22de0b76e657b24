// Passes over the particles on the OpenMP team, in contiguous blocks of
// the range, one a thread, and the team itself for passes that split
// their work themselves (the list rebuild). With one thread the pass runs
// in place, outside any parallel region: GCC's libgomp makes a futex
// system call at every join and barrier even for a team of one, about 1 us
// on the development VM, and a force evaluation has seven passes
// (docs/performance.md, "Parallel regions on one thread"). Each iteration
// must write only its own slots: the result is then the same on any thread
// count, bit for bit.
#pragma once

#ifdef _OPENMP
#include <omp.h>
#endif

namespace sph {

// rows(lo, hi), compiled once: one thread and a team run the same code, so
// their results agree to the last bit (two inlined copies of a loop may be
// contracted into fused multiply-adds differently).
template <class Rows>
[[gnu::noinline]] void run_rows(const Rows& rows, int lo, int hi) {
  rows(lo, hi);
}

// part(t, threads) on every thread t of the OpenMP team, or part(0, 1) in
// place with one thread, outside any parallel region.
template <class Part>
inline void on_team(const Part& part) {
#ifdef _OPENMP
  if (omp_get_max_threads() > 1) {
#pragma omp parallel
    part(omp_get_thread_num(), omp_get_num_threads());
    return;
  }
#endif
  part(0, 1);
}

// Calls rows(lo, hi) for contiguous blocks [lo, hi) covering [begin, end),
// one a thread of the team, or rows(begin, end) with one thread. The hot
// passes give it a member function over [lo, hi) (compiled once, its own
// locals in registers), the light ones their loop in a lambda.
template <class Rows>
inline void for_blocks(int begin, int end, const Rows& rows) {
  on_team([&](int t, int threads) {
    const long n = end - begin;
    run_rows(rows, begin + static_cast<int>(n * t / threads), begin + static_cast<int>(n * (t + 1) / threads));
  });
}

template <class Rows>
inline void for_blocks(int n, const Rows& rows) {
  for_blocks(0, n, rows);
}

}  // namespace sph
