// Passes over the particles on the OpenMP team, in contiguous blocks of
// the range, one a thread, and the team itself for passes that split
// their work themselves (the list rebuild). Passes over all particles
// (the integrator's, the list's displacement check, the rebuild) take the
// fluid pass's block and the boundary pass's block on each thread
// (particle_blocks()), so each particle's state is written and read on
// one core from step to step. With one thread the pass runs
// in place, outside any parallel region: GCC's libgomp makes a futex
// system call at every join and barrier even for a team of one, about 1 us
// on the development VM, and a force evaluation has seven passes
// (docs/performance.md, "Parallel regions on one thread"). Each iteration
// must write only its own slots: the result is then the same on any thread
// count, bit for bit.
#pragma once

#include <array>
#include <utility>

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

// Waits for every thread of the team at this point of an on_team() part
// run on several threads (never call it on one: no region is open).
inline void team_barrier() {
#ifdef _OPENMP
#pragma omp barrier
#endif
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

// Thread t of `threads`' particles when the fluid ones are [0, fluid) and
// the boundary ones [fluid, n): its block of each kind, the blocks
// for_blocks() gives the fluid and the boundary passes.
struct ParticleBlocks {
  int fluid_lo, fluid_hi, boundary_lo, boundary_hi;
  int size() const { return fluid_hi - fluid_lo + boundary_hi - boundary_lo; }
  // Both blocks as [lo, hi) ranges, the fluid one first.
  std::array<std::pair<int, int>, 2> ranges() const { return {{{fluid_lo, fluid_hi}, {boundary_lo, boundary_hi}}}; }
};
inline ParticleBlocks particle_blocks(int fluid, int n, int t, int threads) {
  const long nf = fluid, nb = n - fluid;
  return {static_cast<int>(nf * t / threads), static_cast<int>(nf * (t + 1) / threads),
          fluid + static_cast<int>(nb * t / threads), fluid + static_cast<int>(nb * (t + 1) / threads)};
}

// Passes that do little per particle run on the team only from this many
// particles: below, a fork and join (about 2 us on two threads,
// docs/performance.md) costs more than the team saves.
constexpr int kLightPassTeamFrom = 8192;

// Calls rows(lo, hi) on each thread's fluid block and then its boundary
// block (particle_blocks()), in one region: passes over all particles (the
// integrator's updates) then write each particle's state on the thread
// whose pair loops and list rebuild read it next.
template <class Rows>
inline void for_particle_blocks(int fluid, int n, const Rows& rows) {
  const auto part = [&](int t, int threads) {
    for (const auto& [lo, hi] : particle_blocks(fluid, n, t, threads).ranges()) run_rows(rows, lo, hi);
  };
  if (n < kLightPassTeamFrom) return part(0, 1);
  on_team(part);
}

// most(lo, hi), compiled once, as run_rows().
template <class Most>
[[gnu::noinline]] double run_most(const Most& most, int lo, int hi) {
  return most(lo, hi);
}

// The largest of most(lo, hi) >= 0 over the blocks for_particle_blocks()
// gives, 0 for none: exact, and each block's value from one compiled
// copy, so the same on any thread count.
template <class Most>
inline double max_over_particle_blocks(int fluid, int n, const Most& most) {
  const auto part = [&](int t, int threads) {
    double result = 0.0;
    for (const auto& [lo, hi] : particle_blocks(fluid, n, t, threads).ranges()) {
      const double m = run_most(most, lo, hi);
      if (result < m) result = m;
    }
    return result;
  };
#ifdef _OPENMP
  if (omp_get_max_threads() > 1 && n >= kLightPassTeamFrom) {
    double result = 0.0;
#pragma omp parallel reduction(max : result)
    result = part(omp_get_thread_num(), omp_get_num_threads());
    return result;
  }
#endif
  return part(0, 1);
}

}  // namespace sph
