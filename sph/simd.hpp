// The vector type of the pair loops: std::experimental::simd (the C++
// Parallelism TS 2, shipped with libstdc++), four doubles: one AVX register,
// or two SSE halves on machines without AVX. Loops over a neighbour row take
// kLanes entries at a time; the last, partial block is completed with
// entries read past the row's end (NeighborGrid::kOverrun) whose terms are
// zeroed with zero_past().
#pragma once

#include <experimental/simd>

// Forces inlining of the small helpers of the pair loops: GCC's heuristics
// otherwise leave some of them as calls inside the innermost loop.
#define SPH_INLINE [[gnu::always_inline]] inline

namespace sph::simd {

namespace stdx = std::experimental;
using Vec = stdx::simd<double, stdx::simd_abi::deduce_t<double, 4>>;
constexpr int kLanes = static_cast<int>(Vec::size());

// x[idx[0]], ..., x[idx[kLanes - 1]].
SPH_INLINE Vec gather(const double* x, const int* idx) {
  return Vec([&](auto i) { return x[idx[i]]; });
}

// Sets lanes i >= valid to zero (valid = entries of the block that belong to
// the row); a no-op for full blocks.
SPH_INLINE void zero_past(Vec& v, int valid) {
  if (valid >= kLanes) return;
  const Vec lane([](auto i) { return static_cast<double>(i); });  // folded to a constant
  stdx::where(lane >= static_cast<double>(valid), v) = 0.0;
}

using stdx::reduce;

}  // namespace sph::simd
