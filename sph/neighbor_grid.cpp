#include "sph/neighbor_grid.hpp"

#include "sph/parallel.hpp"
#include "sph/simd.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#ifdef __AVX512F__
#include <immintrin.h>
#endif

#ifdef _OPENMP
#include <omp.h>
#endif

namespace sph {
void counting_sort(const std::vector<int>& keys, int key_count, std::vector<int>& start,
                   std::vector<int>& order) {
  const int n = static_cast<int>(keys.size());
  start.assign(static_cast<size_t>(key_count) + 1, 0);
  for (int k : keys) ++start[k + 1];
  for (int k = 0; k < key_count; ++k) start[k + 1] += start[k];
  order.resize(n);
  // Placing advances start[k] to the end of key k, the old start[k + 1];
  // shifting down by one restores the starts without a second array.
  for (int i = 0; i < n; ++i) order[start[keys[i]]++] = i;
  for (int k = key_count; k > 0; --k) start[k] = start[k - 1];
  start[0] = 0;
}

NeighborGrid::NeighborGrid(const Box& bounds, double support, Skin skin)
    : box_(bounds), policy_(skin), support_(support) {
  // The largest skin <= the requested one that keeps 3 cells per periodic side.
  max_skin_ = (skin.adaptive ? std::max(skin.max_fraction, skin.fraction) : skin.fraction) * support;
  if (box_.periodic_x) max_skin_ = std::min(max_skin_, box_.lx() / 3.0 - support);
  if (box_.periodic_y) max_skin_ = std::min(max_skin_, box_.ly() / 3.0 - support);
  max_skin_ = std::max(max_skin_, 0.0);
  skin_ = std::min(skin.fraction * support, max_skin_);
  support2_ = (support + skin_) * (support + skin_);
  size_cells();
}

void NeighborGrid::size_cells() {
  const double radius = support_ + skin_;
  const int nx = std::max(1, static_cast<int>(std::floor(box_.lx() / radius * (1 + 1e-12))));
  const int ny = std::max(1, static_cast<int>(std::floor(box_.ly() / radius * (1 + 1e-12))));
  if (nx == nx_ && ny == ny_) return;
  nx_ = nx;
  ny_ = ny;
  // A periodic direction with fewer than 3 cells would visit a cell twice.
  if (box_.periodic_x && nx_ < 3)
    throw std::invalid_argument("periodic length in x (" + std::to_string(box_.lx()) +
                                " m) must be at least 3 kernel supports (" +
                                std::to_string(3 * support_) + " m)");
  if (box_.periodic_y && ny_ < 3)
    throw std::invalid_argument("periodic length in y (" + std::to_string(box_.ly()) +
                                " m) must be at least 3 kernel supports (" +
                                std::to_string(3 * support_) + " m)");
  cell_w_ = box_.lx() / nx_;
  cell_h_ = box_.ly() / ny_;
  // Each cell's 3x3 block, row by row, as runs of consecutive cells in one
  // image: a cell reached across a periodic side is shifted by the length.
  const double lx = box_.lx(), ly = box_.ly();
  runs_.clear();
  run_start_.assign(1, 0);
  for (int cy = 0; cy < ny_; ++cy)
    for (int cx = 0; cx < nx_; ++cx) {
      const size_t first_run = runs_.size();
      for (int oy = -1; oy <= 1; ++oy)
        for (int ox = -1; ox <= 1; ++ox) {
          int ix = cx + ox, iy = cy + oy;
          double shift_x = 0.0, shift_y = 0.0;
          if (box_.periodic_x && ix < 0) ix += nx_, shift_x = lx;
          if (box_.periodic_x && ix >= nx_) ix -= nx_, shift_x = -lx;
          if (box_.periodic_y && iy < 0) iy += ny_, shift_y = ly;
          if (box_.periodic_y && iy >= ny_) iy -= ny_, shift_y = -ly;
          if (ix < 0 || ix >= nx_ || iy < 0 || iy >= ny_) continue;
          const int c = iy * nx_ + ix;
          Run* last = runs_.size() > first_run ? &runs_.back() : nullptr;
          if (last && last->last + 1 == c && last->shift_x == shift_x && last->shift_y == shift_y)
            last->last = c;
          else
            runs_.push_back({c, c, shift_x, shift_y});
        }
      run_start_.push_back(static_cast<int>(runs_.size()));
    }
}

namespace {

// Slots past the last one that the list loops may read (whole blocks of 16).
constexpr int kBlock = 16;

// Copies n >= 1 elements from `from` to `to` in whole 64-byte vectors: reads
// and writes up to 64 bytes past the n-th (both must be readable or
// writable there).
template <class T>
[[gnu::always_inline]] inline void copy_overrun(const T* from, T* to, int n) {
  constexpr int kPer = 64 / sizeof(T);
#ifdef __AVX512F__
  for (int i = 0; i < n; i += kPer)
    _mm512_storeu_si512(to + i, _mm512_loadu_si512(from + i));
#else
  std::copy(from, from + (n + kPer - 1) / kPer * kPer, to);
#endif
}

// Copies exactly n >= 0 ints, whole 64-byte vectors and then a masked one:
// nothing past to[n - 1] is written.
[[gnu::always_inline]] inline void copy_exact(const int* from, int* to, int n) {
#ifdef __AVX512F__
  int i = 0;
  for (; i + 16 <= n; i += 16) _mm512_storeu_si512(to + i, _mm512_loadu_si512(from + i));
  if (i < n) {
    const __mmask16 rest = static_cast<__mmask16>((1u << (n - i)) - 1);
    _mm512_mask_storeu_epi32(to + i, rest, _mm512_maskz_loadu_epi32(rest, from + i));
  }
#else
  std::copy(from, from + n, to);
#endif
}

// For each of K particles k: writes idx[s] for the candidates s in [s0, s1)
// whose positions lie within r2 of (xa[k], ya[k]), r_a - r_b = (xa - x[s] +
// shift_x[s], ya - y[s] + shift_y[s]), but particle self[k], to
// out[k][n[k]...], advancing n[k]. K > 1: particles of one cell share the
// candidates' loads and the loop. Shifted = false: all shifts are zero (no
// cell of the block lies across a periodic side; most cells), and the adds
// are skipped. Adding +-L after the difference is what the minimum image
// d - L nearbyint(d / L) computes for these cells, to the last bit. Reads up
// to kBlock - 1 candidates past s1 and writes up to kBlock entries past each
// new n[k].
template <bool Shifted, int K>
[[gnu::always_inline]] inline void append_within(const NeighborGrid::Candidates& c, int s0, int s1,
                                                 const double* xa, const double* ya, double r2,
                                                 const int* self, int* const* out, size_t* n) {
  const double *xs = c.x.data(), *ys = c.y.data(), *sx = c.shift_x.data(), *sy = c.shift_y.data();
  const int* idx = c.index.data();
#ifdef __AVX512F__
  // Sixteen candidates at a time: the distance test gives a mask, and a
  // compress packs the accepted indices into one store.
  __m512d vxa[K], vya[K];
  __m512i vself[K];
  for (int k = 0; k < K; ++k) {
    vxa[k] = _mm512_set1_pd(xa[k]);
    vya[k] = _mm512_set1_pd(ya[k]);
    vself[k] = _mm512_set1_epi32(self[k]);
  }
  const __m512d vr2 = _mm512_set1_pd(r2);
  for (int s = s0; s < s1; s += kBlock) {
    const __m512d x0 = _mm512_loadu_pd(xs + s), x1 = _mm512_loadu_pd(xs + s + 8);
    const __m512d y0 = _mm512_loadu_pd(ys + s), y1 = _mm512_loadu_pd(ys + s + 8);
    __m512d sx0 = _mm512_setzero_pd(), sx1 = sx0, sy0 = sx0, sy1 = sx0;
    if constexpr (Shifted) {
      sx0 = _mm512_loadu_pd(sx + s), sx1 = _mm512_loadu_pd(sx + s + 8);
      sy0 = _mm512_loadu_pd(sy + s), sy1 = _mm512_loadu_pd(sy + s + 8);
    }
    const __m512i id = _mm512_loadu_si512(idx + s);
    const unsigned tail = s1 - s < kBlock ? (1u << (s1 - s)) - 1 : 0xffffu;
    for (int k = 0; k < K; ++k) {
      __m512d dx0 = _mm512_sub_pd(vxa[k], x0), dx1 = _mm512_sub_pd(vxa[k], x1);
      __m512d dy0 = _mm512_sub_pd(vya[k], y0), dy1 = _mm512_sub_pd(vya[k], y1);
      if constexpr (Shifted) {
        dx0 = _mm512_add_pd(dx0, sx0), dx1 = _mm512_add_pd(dx1, sx1);
        dy0 = _mm512_add_pd(dy0, sy0), dy1 = _mm512_add_pd(dy1, sy1);
      }
      const auto within = [vr2](__m512d dx, __m512d dy) {
        return _mm512_cmp_pd_mask(_mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)), vr2, _CMP_LT_OQ);
      };
      const unsigned near = within(dx0, dy0) | static_cast<unsigned>(within(dx1, dy1)) << 8;
      const unsigned keep = near & _mm512_cmpneq_epi32_mask(id, vself[k]) & tail;
      _mm512_storeu_si512(out[k] + n[k], _mm512_maskz_compress_epi32(static_cast<__mmask16>(keep), id));
      n[k] += static_cast<size_t>(__builtin_popcount(keep));
    }
  }
#else
  // Branch-free appends: every candidate is written, and the end advances
  // only for accepted ones (about a third), which a branch would mispredict.
  for (int s = s0; s < s1; ++s)
    for (int k = 0; k < K; ++k) {
      double dx = xa[k] - xs[s], dy = ya[k] - ys[s];
      if constexpr (Shifted) {
        dx += sx[s];
        dy += sy[s];
      }
      out[k][n[k]] = idx[s];
      n[k] += (dx * dx + dy * dy < r2) & (idx[s] != self[k]);
    }
#endif
}

// The rows of K particles a0, a0 + 1, ... of one cell, all fluid or all
// boundary, from the candidates: each row's fluid part, then (fluid only)
// its boundary part. The first row goes to out[0][n[0]...], the others to
// out[k][0...]; returns each row's split (fluid part's end) in split[k] and
// end in n[k].
template <bool Shifted, int K>
[[gnu::always_inline]] inline void rows_of(const NeighborGrid::Candidates& c, int a0, bool fluid,
                                           const double* xs, const double* ys, const int* slot, double r2,
                                           int* const* out, size_t* n, size_t* split) {
  double xa[K], ya[K];
  int self[K], none[K];
  for (int k = 0; k < K; ++k) {
    xa[k] = xs[slot[a0 + k]];
    ya[k] = ys[slot[a0 + k]];
    self[k] = a0 + k;
    none[k] = -1;
  }
  append_within<Shifted, K>(c, 0, c.fluid_end, xa, ya, r2, self, out, n);
  for (int k = 0; k < K; ++k) split[k] = n[k];
  if (fluid) append_within<Shifted, K>(c, c.fluid_end, c.end, xa, ya, r2, none, out, n);
}

// each(key, first, size) for each run [first, first + size) of equal keys
// in key[lo, hi), in order: the particles are mostly sorted by cell, so a
// run's count is added once, not once a particle (a chain of increments
// through one memory slot; measured faster for the counts, not for the
// placing, which the memory's speed bounds, docs/performance.md).
template <class Each>
[[gnu::always_inline]] inline void for_key_runs(const int* key, int lo, int hi, const Each& each) {
  for (int i = lo; i < hi;) {
    const int k = key[i];
    int j = i + 1;
    while (j < hi && key[j] == k) ++j;
    each(k, i, j - i);
    i = j;
  }
}

// bits[w] bit b = (flags[64 w + b] != 0), for the n flags (the last word's
// bits past n zero).
inline void pack_bits(const unsigned char* flags, int n, std::uint64_t* bits) {
  int c = 0;
#ifdef __AVX512BW__
  for (; c + 64 <= n; c += 64)
    bits[c / 64] = _mm512_test_epi8_mask(_mm512_loadu_si512(flags + c), _mm512_set1_epi8(-1));
#endif
  for (; c < n; c += 64) {
    std::uint64_t word = 0;
    for (int b = 0; b < 64 && c + b < n; ++b) word |= static_cast<std::uint64_t>(flags[c + b] != 0) << b;
    bits[c / 64] = word;
  }
}

}  // namespace

void NeighborGrid::gather(int cell, const Sorted& sorted, Candidates& c) const {
  const int* start = sorted.start.data();
  const int cells = cell_count();
  const Run* r0 = runs_.data() + run_start_[cell];
  const Run* r1 = runs_.data() + run_start_[cell + 1];
  int total = 0;
  bool shifted = false;
  for (const Run* r = r0; r != r1; ++r) {
    total += start[r->last + 1] - start[r->first] + start[cells + r->last + 1] - start[cells + r->first];
    shifted |= r->shift_x != 0.0 || r->shift_y != 0.0;
  }
  const size_t size = static_cast<size_t>(total) + kBlock;
  if (c.index.size() < size) {  // grows only: no allocation once sizes settle
    const size_t grown = size * 9 / 8 + 64;
    for (auto* v : {&c.x, &c.y, &c.shift_x, &c.shift_y}) v->resize(grown);
    c.index.resize(grown);
  }
  // Whole vectors at a time: the copies may run up to a vector past a run's
  // end (the sources and c hold kBlock readable slots past their ends), the
  // next run overwriting the excess.
  int m = 0;
  for (const int part : {0, cells}) {
    for (const Run* r = r0; r != r1; ++r) {
      const int s0 = start[part + r->first], len = start[part + r->last + 1] - s0;
      if (len == 0) continue;
      copy_overrun(sorted.x.data() + s0, c.x.data() + m, len);
      copy_overrun(sorted.y.data() + s0, c.y.data() + m, len);
      copy_overrun(sorted.index.data() + s0, c.index.data() + m, len);
      if (shifted) {
        std::fill(c.shift_x.data() + m, c.shift_x.data() + m + len, r->shift_x);
        std::fill(c.shift_y.data() + m, c.shift_y.data() + m + len, r->shift_y);
      }
      m += len;
    }
    if (part == 0) c.fluid_end = m;
  }
  // kBlock readable candidates past the last (zeros, masked by the loops).
  std::fill(c.x.data() + m, c.x.data() + m + kBlock, 0.0);
  std::fill(c.y.data() + m, c.y.data() + m + kBlock, 0.0);
  std::fill(c.shift_x.data() + m, c.shift_x.data() + m + kBlock, 0.0);
  std::fill(c.shift_y.data() + m, c.shift_y.data() + m + kBlock, 0.0);
  std::fill(c.index.data() + m, c.index.data() + m + kBlock, 0);
  c.end = m;
  c.cell = cell;
  c.shifted = shifted;
}

size_t NeighborGrid::bytes() const {
  size_t scratch = 0;
  for (const auto& t : thread_lists_) {
    const Sorted& s = t.sorted;
    scratch += (t.own.capacity() + t.key_of.capacity() + t.count.capacity() + s.index.capacity() + s.start.capacity() +
                s.next.capacity()) * sizeof(int) +
               (s.x.capacity() + s.y.capacity()) * sizeof(double) + s.read.capacity() +
               s.read_bits.capacity() * sizeof(std::uint64_t) + s.held.capacity() + s.across.capacity();
    for (const Halo& h : t.halo)
      scratch += (h.index.capacity() + h.key.capacity()) * sizeof(int) +
                 (h.x.capacity() + h.y.capacity()) * sizeof(double);
    for (const Candidates& c : t.candidates)
      scratch += c.index.capacity() * sizeof(int) +
                 (c.x.capacity() + c.y.capacity() + c.shift_x.capacity() + c.shift_y.capacity()) * sizeof(double);
  }
  return scratch + (list_.capacity() + building_.capacity()) * sizeof(int) +
         (list_begin_.capacity() + list_split_.capacity() + list_end_.capacity() + place_.capacity()) * sizeof(size_t) +
         (slot_of_.capacity() + run_start_.capacity()) * sizeof(int) +
         runs_.capacity() * sizeof(Run) + (x_built_.size() + y_built_.size()) * sizeof(double);
}

void NeighborGrid::set_skin(double skin) {
  skin_ = std::clamp(skin, 0.0, max_skin_);
  support2_ = (support_ + skin_) * (support_ + skin_);
  size_cells();
}

double NeighborGrid::adapted_skin(double d) const {
  if (!(d > 0)) return skin_;  // nothing moved: keep the skin
  // The positive root of 2 s^2 + q s - q = 0, in supports (see Skin).
  const double q = 2.0 * policy_.rebuild_cost * d / support_;
  const double s = 0.25 * (std::sqrt(q * q + 8.0 * q) - q);
  return std::clamp(s * support_, std::min(policy_.min_fraction * support_, max_skin_), max_skin_);
}

void NeighborGrid::update(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y, int fluid) {
  if (x.size() != x_built_.size() || skin_ <= 0.0 || fluid != fluid_built_) return build(x, y, fluid);
  ++calls_since_build_;
  // The largest displacement since the build (it also sets the adaptive
  // skin), on the blocks the integrator moved (sph/parallel.hpp):
  // Box::min_image without branches, kLanes particles at a time.
  namespace stdx = std::experimental;
  using simd::Vec;
  const double lx = box_.periodic_x ? box_.lx() : 0.0, ly = box_.periodic_y ? box_.ly() : 0.0;
  const int n = static_cast<int>(x.size());
  const double *px = x.data(), *py = y.data(), *bx = x_built_.data(), *by = y_built_.data();
  const double moved2 = max_over_particle_blocks(fluid < 0 || fluid > n ? n : fluid, n, [&](int lo, int hi) {
    Vec most = 0.0;
    int i = lo;
    for (; i + simd::kLanes <= hi; i += simd::kLanes) {
      Vec dx = Vec(px + i, stdx::element_aligned) - Vec(bx + i, stdx::element_aligned);
      Vec dy = Vec(py + i, stdx::element_aligned) - Vec(by + i, stdx::element_aligned);
      Vec sx = 0.0, sy = 0.0;
      stdx::where(dx > 0.5 * lx, sx) = lx;
      stdx::where(dx < -0.5 * lx, sx) = -lx;
      stdx::where(dy > 0.5 * ly, sy) = ly;
      stdx::where(dy < -0.5 * ly, sy) = -ly;
      dx -= sx;
      dy -= sy;
      most = stdx::max(most, dx * dx + dy * dy);
    }
    double block_most = stdx::hmax(most);
    for (; i < hi; ++i) {
      double dx = px[i] - bx[i], dy = py[i] - by[i];
      box_.min_image(dx, dy);
      block_most = std::max(block_most, dx * dx + dy * dy);
    }
    return block_most;
  });
  const bool stale = moved2 > 0.25 * skin_ * skin_;
  if (policy_.adaptive) {
    // Rebuilding early pays too once the best skin is under half the
    // current one (slow flows: lists much longer than they need be); ten
    // calls first, so the displacement per call is a fair estimate.
    const double best = adapted_skin(std::sqrt(moved2) / calls_since_build_);
    if (!stale && (calls_since_build_ < 10 || best >= 0.5 * skin_)) return;
    set_skin(best);
  } else if (!stale) {
    return;
  }
  build(x, y, fluid);
}

bool NeighborGrid::sort_keys(const double* x, const double* y, int lo, int hi, int fluid, int* key_of, bool record) {
  const int cells = cell_count();
  bool moved = false;
  // The cell of particles [i, i + count), cell_of() one by one.
  const auto scalar = [&](int i, int count) {
    for (int e = i + count; i < e; ++i) {
      double xi = x[i], yi = y[i];
      if (record) x_built_[i] = xi, y_built_[i] = yi;
      key_of[i] = cell_of(xi, yi) + (i >= fluid ? cells : 0);
      moved |= (xi != x[i]) | (yi != y[i]);
    }
  };
  int i = lo;
#ifdef __AVX512F__
  // Eight at a time, the same divisions and floors as cell_of(); a block
  // with a particle outside the box along a periodic side (rare) goes
  // through cell_of().
  const __m512d x0 = _mm512_set1_pd(box_.x0), y0 = _mm512_set1_pd(box_.y0);
  const __m512d w = _mm512_set1_pd(cell_w_), h = _mm512_set1_pd(cell_h_);
  const __m256i zero = _mm256_setzero_si256(), nx = _mm256_set1_epi32(nx_), ny = _mm256_set1_epi32(ny_);
  const __m256i last_x = _mm256_set1_epi32(nx_ - 1), last_y = _mm256_set1_epi32(ny_ - 1);
  const __m256i lanes = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7), boundary = _mm256_set1_epi32(cells);
  constexpr int kFloor = _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC;
  for (; i + 8 <= hi; i += 8) {
    const __m512d vx = _mm512_loadu_pd(x + i), vy = _mm512_loadu_pd(y + i);
    if (record) {
      _mm512_storeu_pd(x_built_.data() + i, vx);
      _mm512_storeu_pd(y_built_.data() + i, vy);
    }
    // (maskz forms: GCC 12 warns about the plain ones' undefined sources.)
    const auto cell = [](__m512d v, __m512d origin, __m512d width) {
      const __m512d u = _mm512_div_pd(_mm512_sub_pd(v, origin), width);
      return _mm512_maskz_cvttpd_epi32(0xff, _mm512_maskz_roundscale_pd(0xff, u, kFloor));
    };
    const __m256i cx = cell(vx, x0, w), cy = cell(vy, y0, h);
    const __mmask8 out_x = _mm256_cmplt_epi32_mask(cx, zero) | _mm256_cmpge_epi32_mask(cx, nx);
    const __mmask8 out_y = _mm256_cmplt_epi32_mask(cy, zero) | _mm256_cmpge_epi32_mask(cy, ny);
    if ((box_.periodic_x && out_x) || (box_.periodic_y && out_y)) {
      scalar(i, 8);
      continue;
    }
    const __m256i kx = _mm256_min_epi32(_mm256_max_epi32(cx, zero), last_x);
    const __m256i ky = _mm256_min_epi32(_mm256_max_epi32(cy, zero), last_y);
    __m256i key = _mm256_add_epi32(_mm256_mullo_epi32(ky, nx), kx);
    const __mmask8 is_boundary = _mm256_cmpge_epi32_mask(_mm256_add_epi32(_mm256_set1_epi32(i), lanes),
                                                         _mm256_set1_epi32(fluid));
    key = _mm256_mask_add_epi32(key, is_boundary, key, boundary);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(key_of + i), key);
  }
#endif
  scalar(i, hi - i);
  return moved;
}

// Where the place after one starting at `at` for a block whose rows had
// `last` entries at the last build begins: an eighth and 1024 entries to
// spare, kOverrun zeros, the next block on 64 bytes.
size_t NeighborGrid::place_after(size_t at, size_t last) {
  return (at + last * 9 / 8 + 1024 + kOverrun + 15) / 16 * 16;
}

void NeighborGrid::build(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y, int fluid) {
  const int n = static_cast<int>(x.size());
  const size_t previous = pair_count();  // sizes the row buffers at once, not by doubling
  fluid_built_ = fluid;
  if (fluid < 0 || fluid > n) fluid = n;
  ++builds_;
  calls_since_build_ = 0;
  const int cells = cell_count(), keys = 2 * cells;
  x_built_.resize(n);
  y_built_.resize(n);
  slot_of_.resize(n);
  for (auto* v : {&list_begin_, &list_split_, &list_end_}) v->resize(static_cast<size_t>(n));

  // Each thread builds the rows of its particles: its block of the fluid
  // ones and its block of the boundary ones, the blocks the step's passes
  // give it (sph::particle_blocks()), so the rows, their offsets and the
  // built positions are written on the thread that reads them in the
  // steps that follow. It finds its particles' keys, swaps halos with the
  // other threads (build_part()), sorts the particles its rows read (a
  // stable counting sort, so their order is the serial sort's whatever
  // the thread count), and builds its rows. Buffers for the most threads
  // the region can have, sized before it.
#ifdef _OPENMP
  const int team = omp_get_max_threads();
#else
  const int team = 1;
#endif
  if (static_cast<int>(thread_lists_.size()) < team) thread_lists_.resize(team);
  for (int t = 0; t < team; ++t) {
    Sorted& sorted = thread_lists_[t].sorted;
    sorted.start.resize(static_cast<size_t>(keys) + 1);
    sorted.next.resize(keys);
    sorted.read.resize(cells);
    sorted.read_bits.resize(cells / 64 + 1);
    sorted.held.resize(cells);
    sorted.across.resize(cells);
    thread_lists_[t].key_of.resize(n);
    thread_lists_[t].count.resize(keys);
    thread_lists_[t].halo.resize(team);
  }
  // Each block's rows go straight to their place in the list: where the
  // last build's rows of the same block would leave an eighth to spare
  // (the blocks' shares of its list if the blocks changed), so no thread
  // waits for another's count and no rows are copied. A block that
  // outgrows its place (rare: the first build, a list grown by more than
  // an eighth) is built again in its thread's own buffer, and then every
  // block is copied to one contiguous list after the region.
  const bool same_blocks = split_n_ == n && split_fluid_ == fluid && split_threads_ == team;
  place_.assign(static_cast<size_t>(team) + 1, 0);
  for (int t = 0; t < team; ++t) {
    const long size = particle_blocks(fluid, n, t, team).size();
    const size_t last = same_blocks ? thread_lists_[t].used : previous * size / std::max(n, 1);
    place_[t + 1] = place_after(place_[t], last);
  }
  if (building_.size() < place_[team]) {
    building_.reserve(place_[team]);  // exactly: no doubling
    building_.resize(place_[team]);
  }
  // One thread: the phases in place, outside any parallel region (sph/parallel.hpp).
  int threads = 1;
  on_team([&](int t, int team_size) {
    if (t == 0) threads = team_size;
    build_part(x.data(), y.data(), n, fluid, previous, t, team_size);
  });
  if (phases_) {
    ++phases_->calls;
    phases_->threads = std::max(phases_->threads, threads);
  }
  split_n_ = n;
  split_fluid_ = fluid;
  split_threads_ = threads;
  entries_ = 0;
  bool moved = false;
  long descents = 0;
  for (int t = 0; t < threads; ++t) {
    entries_ += thread_lists_[t].used;
    moved |= thread_lists_[t].in_own;
    descents += thread_lists_[t].descents;
  }
  out_of_order_ = fluid > 1 ? static_cast<double>(descents) / (fluid - 1) : 0.0;
  if (!moved) {
    span_ = n > 0 ? list_end_[n - 1] : 0;
    list_.swap(building_);  // the old list is the next build's buffer
    return;
  }
  // A block outgrew its place: all blocks into list_ (the last build's,
  // no longer read), one after the other, kOverrun zeros after the last;
  // sized for the places the next build takes too, as building_ will be.
  size_t next_places = 0;
  for (int t = 0; t < threads; ++t) next_places = place_after(next_places, thread_lists_[t].used);
  const size_t size = std::max((entries_ + kOverrun) * 9 / 8, next_places);
  if (list_.size() < size) {
    list_.reserve(size);
    list_.resize(size);
  }
  size_t at = 0;
  for (int t = 0; t < threads; ++t) {
    const ParticleBlocks b = particle_blocks(fluid, n, t, threads);
    ThreadScratch& scratch = thread_lists_[t];
    if (b.size() == 0) continue;
    const size_t from = scratch.first;
    const int* source = (scratch.in_own ? scratch.own.data() : building_.data()) + from;
    std::copy(source, source + scratch.used, list_.data() + at);
    for (const auto& [lo, hi] : b.ranges())
      for (int a = lo; a < hi; ++a)
        for (auto* v : {&list_begin_, &list_split_, &list_end_}) (*v)[a] = (*v)[a] - from + at;
    at += scratch.used;
    IntList().swap(scratch.own);  // the next build has room in place
  }
  std::fill(list_.data() + at, list_.data() + at + kOverrun, 0);
  span_ = at;
}

void NeighborGrid::blocks_holding(const unsigned char* held, unsigned char* across, unsigned char* read) const {
  const int nx = nx_, ny = ny_;
  // held[] of cell (cx, cy) of a row, 0 past a side that is not periodic.
  const auto at = [&](const unsigned char* row, int cx) -> unsigned char {
    if (cx < 0 || cx >= nx) {
      if (!box_.periodic_x) return 0;
      cx = cx < 0 ? cx + nx : cx - nx;
    }
    return row[cx];
  };
  // Along x, then along y: a 3x3 block is a row of three of three cells each.
  for (int cy = 0; cy < ny; ++cy) {
    const unsigned char* h = held + static_cast<size_t>(cy) * nx;
    unsigned char* a = across + static_cast<size_t>(cy) * nx;
    for (int cx = 1; cx < nx - 1; ++cx) a[cx] = h[cx - 1] | h[cx] | h[cx + 1];
    a[0] = at(h, -1) | h[0] | at(h, 1);
    a[nx - 1] = at(h, nx - 2) | h[nx - 1] | at(h, nx);
  }
  const auto row = [&](int cy) -> const unsigned char* {
    if (cy < 0 || cy >= ny) {
      if (!box_.periodic_y) return nullptr;
      cy = cy < 0 ? cy + ny : cy - ny;
    }
    return across + static_cast<size_t>(cy) * nx;
  };
  for (int cy = 0; cy < ny; ++cy) {
    const unsigned char *mid = row(cy), *below = row(cy - 1), *above = row(cy + 1);
    unsigned char* r = read + static_cast<size_t>(cy) * nx;
    for (int cx = 0; cx < nx; ++cx) r[cx] = mid[cx];
    if (below)
      for (int cx = 0; cx < nx; ++cx) r[cx] |= below[cx];
    if (above)
      for (int cx = 0; cx < nx; ++cx) r[cx] |= above[cx];
  }
}

void NeighborGrid::send_halos(int t, int threads, const ParticleBlocks& own, const double* x, const double* y,
                              bool outside) {
  const int cells = cell_count();
  ThreadScratch& scratch = thread_lists_[t];
  const int* key_of = scratch.key_of.data();
  for (int u = 0; u < threads; ++u) {
    if (u == t) continue;
    const std::uint64_t* wants = thread_lists_[u].sorted.read_bits.data();
    Halo& h = scratch.halo[u];
    const size_t most = static_cast<size_t>(own.size());
    if (h.index.size() < most) {  // grows only: at most the thread's particles
      const size_t grown = most * 9 / 8 + 64;
      h.index.resize(grown);
      h.key.resize(grown);
      h.x.resize(grown);
      h.y.resize(grown);
    }
    int m = 0;
    const auto send = [&](int i) {
      h.index[m] = i;
      h.key[m] = key_of[i];
      h.x[m] = x[i];
      h.y[m] = y[i];
      ++m;
    };
    for (int part = 0; part < 2; ++part) {
      const auto [lo, hi] = own.ranges()[part];
      const int base = part == 0 ? 0 : cells;  // a key's cell: key - base
      const auto test = [&](int i) {
        const int cell = key_of[i] - base;
        if (wants[cell / 64] >> (cell % 64) & 1) send(i);
      };
      // Sixteen at a time: the particles are sorted by cell, so sixteen in
      // a row mostly lie in cells within two words of the bits, and when
      // those are zero (most: only cells near another block's are read by
      // it) none is sent.
      constexpr int kScan = 16;
      int i = lo;
      for (; i + kScan <= hi; i += kScan) {
        int low = key_of[i], high = low;
        for (int k = 1; k < kScan; ++k) low = std::min(low, key_of[i + k]), high = std::max(high, key_of[i + k]);
        low -= base;
        high -= base;
        if (high / 64 - low / 64 <= 1 && (wants[low / 64] | wants[high / 64]) == 0) continue;
        for (int k = 0; k < kScan; ++k) test(i + k);
      }
      for (; i < hi; ++i) test(i);
      if (part == 0) h.fluid_end = m;
    }
    h.size = m;
    h.outside = outside;
  }
}

// The counting sort of all particles, restricted to those the rows of
// thread t's particles `own` read: its own and the halos the other threads
// sent it, counted by key and placed in index order, so each key's
// particles keep their order (the serial sort's, whatever the thread
// count). `outside`: one of them lay outside the box along a periodic side.
void NeighborGrid::sort_read_cells(int t, int threads, const ParticleBlocks& own, const double* x, const double* y,
                                   bool outside) {
  const int keys = 2 * cell_count();
  ThreadScratch& scratch = thread_lists_[t];
  Sorted& sorted = scratch.sorted;
  const int* key_of = scratch.key_of.data();
  // The halo thread u sent this one.
  const auto halo_from = [&](int u) -> const Halo& { return thread_lists_[u].halo[t]; };
  int* count = scratch.count.data();  // its own particles' counts (build_part())
  for (int u = 0; u < threads; ++u) {
    if (u == t) continue;
    const Halo& h = halo_from(u);
    for_key_runs(h.key.data(), 0, h.size, [&](int key, int, int size) { count[key] += size; });
    outside |= h.outside;
  }
  // Each key's slots; keys no row reads have none.
  int* start = sorted.start.data();
  int* next = sorted.next.data();
  int m = 0;
  for (int k = 0; k < keys; ++k) {
    start[k] = next[k] = m;
    m += count[k];
  }
  start[keys] = m;
  // kBlock readable slots past the last (zeros; the list loops mask them).
  const size_t size = static_cast<size_t>(m) + kBlock;
  if (sorted.index.size() < size) {  // grows only: no allocation once sizes settle
    const size_t grown = threads == 1 ? size : size * 9 / 8 + 64;
    sorted.x.resize(grown);
    sorted.y.resize(grown);
    sorted.index.resize(grown);
  }
  std::fill(sorted.x.data() + m, sorted.x.data() + m + kBlock, 0.0);
  std::fill(sorted.y.data() + m, sorted.y.data() + m + kBlock, 0.0);
  std::fill(sorted.index.data() + m, sorted.index.data() + m + kBlock, 0);
  // In index order: each thread's fluid block (this one's, or its halo's
  // fluid part), then each thread's boundary block.
  double *xs = sorted.x.data(), *ys = sorted.y.data();
  int* index = sorted.index.data();
  const auto place = [&](int i, int key, double xi, double yi) {
    const int s = next[key]++;
    index[s] = i;
    xs[s] = xi;
    ys[s] = yi;
    return s;
  };
  for (int part = 0; part < 2; ++part)
    for (int u = 0; u < threads; ++u) {
      if (u == t) {
        const auto [lo, hi] = own.ranges()[part];
        for (int i = lo; i < hi; ++i) slot_of_[i] = place(i, key_of[i], x[i], y[i]);
        continue;
      }
      const Halo& h = halo_from(u);
      const int from = part == 0 ? 0 : h.fluid_end, to = part == 0 ? h.fluid_end : h.size;
      for (int s = from; s < to; ++s) place(h.index[s], h.key[s], h.x[s], h.y[s]);
    }
  // The sorted positions in their cells' images (the runs' shifts assume them).
  if (outside)
    for (int s = 0; s < m; ++s) cell_of(xs[s], ys[s]);
}

// Thread t of `threads`' share of build(): its particles' keys (their
// positions recorded for update()); on several threads the cells its rows
// read, a barrier, its halos for the other threads, a barrier; its sort of
// the particles its rows read, then those rows, in their place in the list.
void NeighborGrid::build_part(const double* x, const double* y, int n, int fluid, size_t previous, int t,
                              int threads) {
  PhaseClock clock(phases_, t);
  const ParticleBlocks own = particle_blocks(fluid, n, t, threads);
  ThreadScratch& scratch = thread_lists_[t];
  int* key = scratch.key_of.data();
  const bool outside = sort_keys(x, y, own.fluid_lo, own.fluid_hi, fluid, key, true) |
                       sort_keys(x, y, own.boundary_lo, own.boundary_hi, fluid, key, true);
  // Fluid particles sorted before the one they follow (out_of_order()), the
  // first of the block against the last of the one before (a fluid one).
  {
    int descents = 0;
    if (own.fluid_lo >= 1 && own.fluid_lo < own.fluid_hi) {
      double xb = x[own.fluid_lo - 1], yb = y[own.fluid_lo - 1];
      descents += key[own.fluid_lo] < cell_of(xb, yb);
    }
    for (int i = own.fluid_lo + 1; i < own.fluid_hi; ++i) descents += key[i] < key[i - 1];
    scratch.descents = descents;
  }
  clock.mark(kKeys);
  // Its particles' counts by key, and on several threads the cells they lie in.
  const int cells = cell_count();
  Sorted& sorted = scratch.sorted;
  int* count = scratch.count.data();
  unsigned char* held = sorted.held.data();
  std::fill(count, count + 2 * cells, 0);
  if (threads > 1) std::fill(held, held + cells, 0);
  for (int part = 0; part < 2; ++part) {
    const auto [lo, hi] = own.ranges()[part];
    const int base = part == 0 ? 0 : cells;  // a key's cell: key - base
    for_key_runs(key, lo, hi, [&](int k, int, int size) {
      count[k] += size;
      if (threads > 1) held[k - base] = 1;
    });
  }
  clock.mark(kCounts);
  if (threads > 1) {
    // The cells this thread's rows read: the 3x3 blocks of its particles' cells.
    blocks_holding(held, sorted.across.data(), sorted.read.data());
    pack_bits(sorted.read.data(), cells, sorted.read_bits.data());
    clock.mark(kReadCells);
    team_barrier();  // every thread's read cells known
    clock.mark(kWaitReadCells);
    send_halos(t, threads, own, x, y, outside);
    clock.mark(kHalos);
    team_barrier();  // every halo sent
    clock.mark(kWaitHalos);
  }
  sort_read_cells(t, threads, own, x, y, outside);
  clock.mark(kSort);

  // The block's rows in its place (one thread: the whole list, growing it
  // as need be), else, if they outgrow it, in the thread's own buffer.
  const bool placed = threads + 1 <= static_cast<int>(place_.size());  // place_ is for this many threads
  scratch.in_own = false;
  if (threads == 1) {
    build_rows(scratch, building_, 0, building_.size(), true, own, fluid);
  } else if (!placed || !build_rows(scratch, building_, place_[t], place_[t + 1], false, own, fluid)) {
    const size_t expect = previous / std::max(n, 1) * own.size() * 9 / 8 + 1024;
    if (scratch.own.size() < expect) scratch.own.resize(expect);
    build_rows(scratch, scratch.own, 0, scratch.own.size(), true, own, fluid);
    scratch.in_own = true;
  }
  clock.mark(kRows);
}

// Rows of the particles `own`: the fluid part over the candidates' fluid
// slots, then (fluid particles only) their boundary slots, both gathered
// into one contiguous candidate array per cell, reused while consecutive
// particles share a cell.
bool NeighborGrid::build_rows(ThreadScratch& scratch, IntList& buf, size_t at, size_t limit, bool growable,
                              const ParticleBlocks& own, int fluid) {
  const int cells = cell_count();
  for (Candidates& c : scratch.candidates) c.cell = -1;  // positions changed since the last build
  int victim = 0;  // the cache entry a new cell takes, round robin
  const double *xs = scratch.sorted.x.data(), *ys = scratch.sorted.y.data();
  const int* key_of = scratch.key_of.data();
  const double r2 = support2_;
  size_t used = at;
  scratch.first = at;
  // A pair's second row, built into a spare buffer, is copied into place
  // only once the next rows are built: at once, the copy's loads would
  // wait for the row's many overlapping stores to reach the cache. The
  // two spare buffers alternate.
  int spare = 0;
  const int* pending = nullptr;
  size_t pending_at = 0, pending_size = 0;
  // The fluid block's rows, then the boundary block's, one after the other.
  for (const auto& [lo, hi] : own.ranges()) {
    for (int a = lo; a < hi;) {
      const int key = key_of[a], cell = key < cells ? key : key - cells;
      // The last few cells' candidates stay: particles sorted by a grid of
      // slightly other cells (the solver's, another skin) alternate
      // between neighbouring cells of this one, up to the four a cell of
      // the other grid overlaps.
      int hit = 0;
      while (hit < kCached && scratch.candidates[hit].cell != cell) ++hit;
      if (hit == kCached) {
        hit = victim;
        victim = (victim + 1) % kCached;
        gather(cell, scratch.sorted, scratch.candidates[hit]);
      }
      const Candidates& cand = scratch.candidates[hit];
      const size_t room = static_cast<size_t>(cand.end) + kBlock;  // one row's most writes
      if (used + 2 * room > limit) {
        if (!growable) return false;
        buf.resize((used + 2 * room) * 9 / 8 + 1024);
        limit = buf.size();
      }
      if (scratch.spare[spare].size() < room) scratch.spare[spare].resize(room * 9 / 8 + 64);
      // Two rows at once when the next particle shares the cell and kind:
      // the second row into a spare buffer, later after the first.
      const bool pair = a + 1 < hi && key_of[a + 1] == key;
      int* out[2] = {buf.data(), scratch.spare[spare].data()};
      size_t ends[2] = {used, 0}, splits[2];
      const bool is_fluid = a < fluid;
      if (pair) {
        if (cand.shifted)
          rows_of<true, 2>(cand, a, is_fluid, xs, ys, slot_of_.data(), r2, out, ends, splits);
        else
          rows_of<false, 2>(cand, a, is_fluid, xs, ys, slot_of_.data(), r2, out, ends, splits);
      } else {
        if (cand.shifted)
          rows_of<true, 1>(cand, a, is_fluid, xs, ys, slot_of_.data(), r2, out, ends, splits);
        else
          rows_of<false, 1>(cand, a, is_fluid, xs, ys, slot_of_.data(), r2, out, ends, splits);
      }
      list_begin_[a] = used;
      list_split_[a] = splits[0];
      list_end_[a] = used = ends[0];
      // The previous pair's second row, before these rows (exactly: the
      // row after it is in place).
      if (pending) copy_exact(pending, out[0] + pending_at, static_cast<int>(pending_size));
      pending = nullptr;
      if (pair) {
        if (ends[1] > 0) {
          pending = out[1];
          pending_at = used;
          pending_size = ends[1];
          spare ^= 1;
        }
        list_begin_[a + 1] = used;
        list_split_[a + 1] = used + splits[1];
        list_end_[a + 1] = used += ends[1];
      }
      a += pair ? 2 : 1;
    }
  }
  if (used + kOverrun > limit) {  // an empty block: no row checked the room
    if (!growable) return false;
    buf.resize(used + kOverrun);
  }
  if (pending) copy_exact(pending, buf.data() + pending_at, static_cast<int>(pending_size));
  std::fill(buf.data() + used, buf.data() + used + kOverrun, 0);  // readable past the last row
  scratch.used = used - at;
  return true;
}

}  // namespace sph
