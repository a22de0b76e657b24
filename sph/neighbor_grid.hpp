// Cell-linked list: particles binned into square cells no smaller than the
// list radius, so all neighbours of a particle lie in its 3x3 block of
// cells. build() sorts particles into cells (counting sort, O(N) over the
// threads, stable) and then records each particle's neighbours within the
// support once, so the density, boundary and force passes walk short lists
// instead of testing every candidate in nine cells three times. Lists reach
// `support + skin` (Verlet lists) and update() rebuilds them only once some
// particle has moved more than skin/2: pairs listed beyond the support add
// exact zeros, since the kernels vanish there. No allocation once sizes
// settle. (Verlet lists: Verlet 1967, docs/references.md.)
//
// A rebuild costs a fraction of a step (docs/performance.md): the cells of a
// block that sit side by side in the sorted order form runs of contiguous
// positions, each seen through one periodic image (a shift per run, no
// minimum image per candidate); a cell's runs are copied once into one
// contiguous candidate array that consecutive particles of the cell share,
// two rows at a time, and the distance test and the packing of accepted
// indices run sixteen candidates at a time where AVX-512 is available. On
// several threads each thread takes the particles the step's passes give
// it (its block of the fluid ones and its block of the boundary ones,
// sph::particle_blocks()) and finds their cells; it tells the other
// threads which cells its rows read (its particles' cells and their
// neighbours) and, after a barrier, hands each of them the particles of
// its blocks in the cells that thread reads (its halo: index, key,
// position); after a second barrier it sorts its own particles and the
// halos it was handed into its own arrays. So a thread reads only its own
// particles' positions and the halos, which the block boundaries size,
// and the sort's work shrinks with more threads. It writes its rows
// straight into their place in the list, sized from the last build, so no
// rows are copied (see entry_span()). (docs/performance.md, "Halos, and
// the rebuild timed on fresh positions".)
//
// Particles [0, fluid) are fluid, the rest boundary. A fluid particle's row
// lists its fluid neighbours first, then its boundary neighbours, so the pair
// loops run over each part without a per-pair test; a boundary particle's row
// holds only fluid neighbours, the only ones any pass asks of it.
#pragma once

#include "sph/domain.hpp"
#include "sph/parallel.hpp"
#include "sph/phase_clock.hpp"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <utility>
#include <vector>

namespace sph {

// Allocator handing out 64-byte aligned storage (a cache line, an AVX-512 vector).
template <class T>
struct AlignedAllocator {
  using value_type = T;
  AlignedAllocator() = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U>&) {}
  T* allocate(size_t n) {
    const size_t bytes = (n * sizeof(T) + 63) / 64 * 64;
    if (void* p = std::aligned_alloc(64, bytes)) return static_cast<T*>(p);
    throw std::bad_alloc();
  }
  void deallocate(T* p, size_t) { std::free(p); }
  // resize() leaves new elements uninitialised (every user overwrites them):
  // no pass over fresh pages just to zero them.
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
  template <class U>
  bool operator==(const AlignedAllocator<U>&) const { return true; }
  template <class U>
  bool operator!=(const AlignedAllocator<U>&) const { return false; }
};

// Stable counting sort of the indices [0, keys.size()) by key, keys in
// [0, key_count): `order` lists them key by key, `start[k]` is the first slot
// of key k (key_count + 1 entries). O(n + key_count), no allocation once sized.
void counting_sort(const std::vector<int>& keys, int key_count, std::vector<int>& start,
                   std::vector<int>& order);

class NeighborGrid {
 public:
  // The skin: fixed at `fraction * support` (the default), or chosen at every
  // rebuild update() triggers from the largest displacement per update()
  // call since the previous build, d (adaptive), between `min_fraction` and
  // `max_fraction` of the support, the cells following it; update() also
  // rebuilds early when that choice falls under half the current skin.
  // With a skin of s supports a call costs about (1 + s)^2 (lists and cells
  // reach 1 + s supports) times 1 + rebuild_cost / (calls between rebuilds),
  // a rebuild coming once the fastest particle has moved s/2 supports; the
  // minimum is at 2 s^2 + q s - q = 0, q = 2 rebuild_cost d / support. A
  // function of the positions only, so the same on any thread count; a run
  // resumed from a checkpoint starts from `fraction` again, so it is not
  // bit-identical to the uninterrupted one in adaptive mode unless it sets the
  // saved skin (set_skin()) before its first build.
  struct Skin {
    double fraction = 0.1;      // the fixed skin, the adaptive one's start [supports]
    bool adaptive = false;
    double min_fraction = 0.01;  // adaptive bounds [supports]
    double max_fraction = 0.3;
    double rebuild_cost = 0.25;  // one rebuild / the work between two update() calls
  };

  // `bounds` must contain every particle along non-periodic directions.
  // Skins are reduced (to zero if need be) so a periodic side still holds
  // three cells.
  NeighborGrid(const Box& bounds, double support, Skin skin);
  NeighborGrid(const Box& bounds, double support, double skin_fraction = 0.1)
      : NeighborGrid(bounds, support, Skin{skin_fraction}) {}

  // Rebuilds the lists unconditionally; `fluid` < 0 means all particles are fluid.
  void build(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y, int fluid = -1);
  // Rebuilds if a particle moved more than skin/2 since the last build (or,
  // adaptive, when a much thinner skin would pay).
  void update(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y, int fluid = -1);
  long builds() const { return builds_; }
  // The share of fluid particles (after the first) that the last build
  // sorted into an earlier cell than the particle before them: 0 right
  // after sph::CellReorder, growing as the flow mixes them. A function of
  // the positions and the order only, so the same on any thread count.
  double out_of_order() const { return out_of_order_; }
  // Sets the skin of the next build [m] (at most the largest the box allows):
  // a resumed run takes the skin its checkpoint saved.
  void set_skin(double skin);

  // Entries readable past the end of any row: the list carries this many
  // valid particle indices after its last row, so loops that walk rows in
  // fixed-size blocks may overrun a row (masking the extra entries).
  static constexpr int kOverrun = 8;

  // Particle a's row: indices [begin, fluid_end) are fluid neighbours,
  // [fluid_end, end) boundary neighbours, each part in a fixed order (so sums
  // do not depend on the thread count): the 3x3 block of cells around a's
  // cell row by row (bottom to top, left to right), within a cell by index.
  struct Row {
    const int* begin;
    const int* fluid_end;
    const int* end;
  };
  Row row(int a) const {
    const int* base = list_.data();
    return {base + list_begin_[a], base + list_split_[a], base + list_end_[a]};
  }

  // Calls f(b, dx, dy, r2) for every listed neighbour b of a (the row in
  // order), where (dx, dy) = r_a - r_b under the minimum image convention.
  // Every particle within the support at the last build() is listed.
  template <class F>
  void for_each_neighbor(int a, const Eigen::ArrayXd& x, const Eigen::ArrayXd& y, F&& f) const {
    const double xa = x[a], ya = y[a];
    const Row r = row(a);
    for (const int* k = r.begin; k != r.end; ++k) {
      const int b = *k;
      double dx = xa - x[b], dy = ya - y[b];
      box_.min_image(dx, dy);
      f(b, dx, dy, dx * dx + dy * dy);
    }
  }

  // Neighbour entries listed by the last build, all rows together.
  size_t pair_count() const { return entries_; }
  // The list's first slot: entry j of particle a's row is slot
  // (row(a).begin - first_slot()) + j. Not row(0).begin: with more threads
  // than fluid particles the first thread's fluid block is empty and
  // particle 0's rows follow another block's.
  const int* first_slot() const { return list_.data(); }
  // The slots the rows span: every row's entries lie in slots below
  // entry_span(). With several threads each thread's rows start where the
  // last build's rows of its block would leave an eighth to spare, so the
  // span may hold unused slots between the blocks (no row lists them);
  // arrays of one value per entry take entry_span() + kOverrun slots.
  size_t entry_span() const { return span_; }
  // Bytes held by the grid and its lists.
  size_t bytes() const;

  // The cell holding (x, y): cy * cells_x() + cx, the binning build() uses.
  int cell_index(double x, double y) const { return cell_of(x, y); }
  int cell_count() const { return nx_ * ny_; }

  // The phases of build() on each thread, in order (the waits and the
  // halos only on several threads; what build() does outside its
  // parallel region is in none).
  enum BuildPhase { kKeys, kCounts, kReadCells, kWaitReadCells, kHalos, kWaitHalos, kSort, kRows, kBuildPhases };
  static constexpr std::array<const char*, kBuildPhases> kBuildPhaseNames{
      "keys", "counts", "cells read", "wait", "halos", "wait", "sort", "rows"};
  static_assert(kBuildPhases <= PhaseTimes::kPhases, "PhaseTimes holds every phase of build()");
  // Adds every later build()'s phase times to *times, thread by thread
  // (nullptr: stops), for benchmarks (sph_bench --phases).
  void time_phases(PhaseTimes* times) { phases_ = times; }

  double support() const { return support_; }
  // The skin of the current lists [m].
  double skin() const { return skin_; }
  // After update(), every listed pair is closer than this [m]: within
  // support + skin at the build, and both ends have since moved under half
  // the skin (else update() rebuilt).
  double pair_reach() const { return support_ + 2.0 * skin_; }
  int cells_x() const { return nx_; }
  int cells_y() const { return ny_; }

 private:
  // Consecutive cells [first, last] of one cell's 3x3 block, all seen
  // through one periodic image: their particles sit in consecutive slots of
  // the sorted order, and r_a - r_b is (x_a - x_b + shift_x, y_a - y_b +
  // shift_y), the shift 0 or a box length (nonzero only for cells reached
  // across a periodic side).
  struct Run {
    int first, last;
    double shift_x, shift_y;
  };
  using IntList = std::vector<int, AlignedAllocator<int>>;
  using DoubleList = std::vector<double, AlignedAllocator<double>>;

 public:
  // One cell's candidates: the particles of its block's cells, run by run
  // (the rows' order), fluid ones [0, fluid_end), then boundary ones
  // [fluid_end, end), with their positions (in the cell's sorted image) and
  // the periodic shifts r_a - r_b adds (all zero unless `shifted`).
  struct Candidates {
    DoubleList x, y, shift_x, shift_y;
    IntList index;
    int fluid_end = 0, end = 0;
    int cell = -1;  // the cell gathered, -1: none
    bool shifted = false;
  };

 private:
  static constexpr int kCached = 4;  // cells whose candidates a thread keeps
  // The particles a thread's rows read, those of the cells in the blocks of
  // its own particles' cells, sorted by key as the whole sort would
  // (stable): key k's at [start[k], start[k + 1]), empty for a key it does
  // not read. Each thread sorts its own from its particles and the halos
  // the others handed it, so its rows read no sorted positions another
  // core has just written.
  struct Sorted {
    DoubleList x, y;  // positions, in their cells' images (the runs' shifts assume them)
    IntList index;    // particle indices
    std::vector<int> start, next;  // each key's first slot; the next free one while sorting
    std::vector<unsigned char> held, across, read;  // per cell: blocks_holding()'s input, scratch, output
    // read[] a bit a cell (cell c: bit c % 64 of word c / 64), which the
    // other threads test their particles against: an eighth of the lines
    // to fetch from this thread's core.
    std::vector<std::uint64_t> read_bits;
  };
  // A thread's particles in the cells another thread's rows read, in index
  // order, its fluid ones [0, fluid_end), then its boundary ones [fluid_end,
  // size); positions as given. `outside`: one of the thread's particles lay
  // outside the box along a periodic side.
  struct Halo {
    IntList index, key;
    DoubleList x, y;
    int fluid_end = 0, size = 0;
    bool outside = false;
  };
  struct ThreadScratch {
    IntList own;      // this thread's rows when they outgrow their place in the list
    size_t first = 0;  // the slot of its first row at the last build (in `own` if in_own)
    size_t used = 0;  // entries of this thread's block at the last build
    bool in_own = false;  // whether the last build's rows went to `own`
    int descents = 0;     // its block's share of out_of_order()
    // The sort key of each of the thread's particles (slots of other
    // threads' particles unset): its cell for fluid particles,
    // cell_count() + its cell for boundary ones, so each cell's fluid and
    // boundary particles form two slot ranges; and each key's count over
    // the particles the thread sorts.
    std::vector<int> key_of, count;
    std::vector<Halo> halo;  // halo[u]: this thread's particles thread u's rows read
    Sorted sorted;
    std::array<Candidates, kCached> candidates;  // the last cells gathered
    std::array<IntList, 2> spare;  // second rows built beside the first, in turn
  };

  Box box_;
  Skin policy_;
  double support_, skin_, max_skin_, support2_;  // support2_: (support + skin)^2, the list radius
  Eigen::ArrayXd x_built_, y_built_;  // positions at the last build
  int fluid_built_ = -1;              // the fluid count given to the last build
  long builds_ = 0;
  size_t entries_ = 0;                // pair_count()
  double out_of_order_ = 0.0;
  int split_n_ = -1, split_fluid_ = -1, split_threads_ = 0;  // the last build's blocks: particles, fluid ones, threads
  long calls_since_build_ = 0;        // update() calls since the last build
  int nx_ = 0, ny_ = 0;
  double cell_w_, cell_h_;
  std::vector<Run> runs_;       // each cell's block, cell c's at [run_start_[c], run_start_[c+1])
  std::vector<int> run_start_;
  std::vector<int> slot_of_;   // each particle's slot in its own thread's Sorted
  // Neighbour lists in compressed rows: particle a's are list_[list_begin_[a] ..
  // list_end_[a]), its boundary part from list_split_[a]; a block's rows
  // follow each other, kOverrun zeros after its last. 64-byte
  // aligned: a cache line, an AVX-512 vector.
  std::vector<size_t> list_begin_, list_split_, list_end_;
  size_t span_ = 0;              // entry_span()
  std::vector<size_t> place_;    // where each thread's block of rows goes in building_, and its limit
  IntList building_;             // the list a build writes (then swapped with list_)
  IntList list_;
  std::vector<ThreadScratch> thread_lists_;
  PhaseTimes* phases_ = nullptr;  // time_phases()

  // The cell holding (x, y), a position along a periodic side outside the
  // box (or on its upper edge) belonging to the cell the box length(s) bring
  // it to; (x, y) is moved by those lengths, into the image its cell's runs
  // assume. Positions are kept in the box: the division is rarely needed.
  int cell_of(double& x, double& y) const {
    int cx = static_cast<int>(std::floor((x - box_.x0) / cell_w_));
    int cy = static_cast<int>(std::floor((y - box_.y0) / cell_h_));
    if (box_.periodic_x && (cx < 0 || cx >= nx_)) {
      const int k = cx >= 0 ? cx / nx_ : -((nx_ - 1 - cx) / nx_);  // floor(cx / nx_)
      cx -= k * nx_;
      x -= k * box_.lx();
    }
    if (box_.periodic_y && (cy < 0 || cy >= ny_)) {
      const int k = cy >= 0 ? cy / ny_ : -((ny_ - 1 - cy) / ny_);
      cy -= k * ny_;
      y -= k * box_.ly();
    }
    cx = std::clamp(cx, 0, nx_ - 1);
    cy = std::clamp(cy, 0, ny_ - 1);
    return cy * nx_ + cx;
  }
  // Cells (and their blocks' runs) no smaller than the list radius, support + skin.
  void size_cells();
  // The adaptive skin for a largest displacement per update() call of `d` [m].
  double adapted_skin(double d) const;
  // Particles [lo, hi)'s sort keys into key_of (their positions into
  // x_built_, y_built_ if `record`); whether one lay outside the box along
  // a periodic side.
  bool sort_keys(const double* x, const double* y, int lo, int hi, int fluid, int* key_of, bool record);
  // Cell `cell`'s candidates from a thread's sorted particles into c.
  void gather(int cell, const Sorted& sorted, Candidates& c) const;
  // read[c] for every cell c: whether a cell of c's 3x3 block (the cells
  // its runs cover) has held[] set; `across` is scratch of a cell each.
  void blocks_holding(const unsigned char* held, unsigned char* across, unsigned char* read) const;
  // Thread t's particles `own` in the cells each other thread's rows read
  // (their Sorted::read_bits, complete) into its halos for them.
  void send_halos(int t, int threads, const ParticleBlocks& own, const double* x, const double* y, bool outside);
  // The Sorted of thread t, whose particles are `own`, from its keys and
  // the halos the other threads sent it.
  void sort_read_cells(int t, int threads, const ParticleBlocks& own, const double* x, const double* y, bool outside);
  static size_t place_after(size_t at, size_t last);
  // Thread t of `threads`' part of build() (in a parallel region, or alone).
  void build_part(const double* x, const double* y, int n, int fluid, size_t previous, int t, int threads);
  // Rows of the particles `own` (fluid block, then boundary block) into buf
  // from slot `at` on, below `limit` (growing buf if `growable`); false if
  // they do not fit.
  bool build_rows(ThreadScratch& scratch, IntList& buf, size_t at, size_t limit, bool growable,
                  const ParticleBlocks& own, int fluid);
};

}  // namespace sph
