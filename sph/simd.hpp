// The vector type of the pair loops: std::experimental::simd (the C++
// Parallelism TS 2, shipped with libstdc++), four doubles: one AVX register,
// or two SSE halves on machines without AVX. Loops over a neighbour row take
// kLanes entries at a time; the last, partial block is completed with
// entries read past the row's end (NeighborGrid::kOverrun) whose terms are
// zeroed with zero_past().
#pragma once

#include <array>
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

// Lanes i >= valid of a block (valid = entries of the block that belong to
// the row).
SPH_INLINE auto past(int valid) {
  const Vec lane([](auto i) { return static_cast<double>(i); });  // folded to a constant
  return lane >= static_cast<double>(valid);
}

// Sets lanes i >= valid to `value`; a no-op for full blocks.
SPH_INLINE void fill_past(Vec& v, int valid, double value) {
  if (valid >= kLanes) return;
  stdx::where(past(valid), v) = value;
}

SPH_INLINE void zero_past(Vec& v, int valid) { fill_past(v, valid, 0.0); }

// Stores lanes i < valid of v to p[0..valid), leaving p[valid..kLanes) alone:
// a row's last, partial block (the entries past it are the next row's).
SPH_INLINE void store_valid(const Vec& v, double* p, int valid) {
  stdx::where(!past(valid), v).copy_to(p, stdx::element_aligned);
}

// Where field kField of record `index` starts in records of kStride
// doubles. An index is never negative: as unsigned it widens to 64 bits for
// free (a 32-bit load zero-extends), where int took a shift and a sign
// extension.
template <int kStride, int kField>
SPH_INLINE size_t record_offset(int index) {
  return kStride * static_cast<size_t>(static_cast<unsigned>(index)) + kField;
}

// Field kField of the records of idx[0..kLanes), one load a lane.
template <int kStride, int kField>
SPH_INLINE Vec gather_field(const double* records, const int* idx) {
  return Vec([&](auto i) { return records[record_offset<kStride, kField>(idx[i])]; });
}

// Packed records: each particle's fields in one aligned record of kStride
// doubles (a multiple of 4), so a block's neighbours cost one vector load
// each per four fields and a 4x4 transpose, instead of one scalar load per
// field and lane plus the inserts that assemble them (docs/performance.md).
// Returns fields [kFirst, kFirst + 4) of the records of idx[0..kLanes):
// out[j][i] = records[kStride * idx[i] + kFirst + j]. The values are the
// same doubles as gathered one by one, so results do not change.
template <int kStride, int kFirst>
SPH_INLINE std::array<Vec, 4> gather_fields(const double* records, const int* idx) {
  static_assert(kStride % 4 == 0 && kFirst % 4 == 0 && kFirst + 4 <= kStride);
#if defined(__AVX__)  // Vec is one 256-bit register; records 32-byte aligned
  using V4 = double __attribute__((vector_size(32), may_alias));
  auto row = [&](int i) { return *reinterpret_cast<const V4*>(records + record_offset<kStride, kFirst>(idx[i])); };
  const V4 r0 = row(0), r1 = row(1), r2 = row(2), r3 = row(3);
  const V4 t0 = __builtin_shufflevector(r0, r1, 0, 4, 2, 6), t1 = __builtin_shufflevector(r0, r1, 1, 5, 3, 7);
  const V4 t2 = __builtin_shufflevector(r2, r3, 0, 4, 2, 6), t3 = __builtin_shufflevector(r2, r3, 1, 5, 3, 7);
  return {Vec(__builtin_shufflevector(t0, t2, 0, 1, 4, 5)), Vec(__builtin_shufflevector(t1, t3, 0, 1, 4, 5)),
          Vec(__builtin_shufflevector(t0, t2, 2, 3, 6, 7)), Vec(__builtin_shufflevector(t1, t3, 2, 3, 6, 7))};
#else
  return {gather_field<kStride, kFirst>(records, idx), gather_field<kStride, kFirst + 1>(records, idx),
          gather_field<kStride, kFirst + 2>(records, idx), gather_field<kStride, kFirst + 3>(records, idx)};
#endif
}

using stdx::reduce;

}  // namespace sph::simd
