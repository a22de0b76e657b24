#include "sph/neighbor_grid.hpp"

#include <algorithm>
#include <cmath>
#include <string>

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

NeighborGrid::NeighborGrid(const Box& bounds, double support, double skin_fraction)
    : box_(bounds), image_(bounds), support_(support), skin_(skin_fraction * support) {
  // The largest skin <= the requested one that keeps 3 cells per periodic side.
  if (box_.periodic_x) skin_ = std::min(skin_, box_.lx() / 3.0 - support);
  if (box_.periodic_y) skin_ = std::min(skin_, box_.ly() / 3.0 - support);
  skin_ = std::max(skin_, 0.0);
  const double radius = support + skin_;
  support2_ = radius * radius;
  nx_ = std::max(1, static_cast<int>(std::floor(box_.lx() / radius * (1 + 1e-12))));
  ny_ = std::max(1, static_cast<int>(std::floor(box_.ly() / radius * (1 + 1e-12))));
  // A periodic direction with fewer than 3 cells would visit a cell twice.
  if (box_.periodic_x && nx_ < 3)
    throw std::invalid_argument("periodic length in x (" + std::to_string(box_.lx()) +
                                " m) must be at least 3 kernel supports (" +
                                std::to_string(3 * support) + " m)");
  if (box_.periodic_y && ny_ < 3)
    throw std::invalid_argument("periodic length in y (" + std::to_string(box_.ly()) +
                                " m) must be at least 3 kernel supports (" +
                                std::to_string(3 * support) + " m)");
  cell_w_ = box_.lx() / nx_;
  cell_h_ = box_.ly() / ny_;
  stencil_.assign(9 * static_cast<size_t>(nx_) * ny_, -1);
  for (int cy = 0; cy < ny_; ++cy)
    for (int cx = 0; cx < nx_; ++cx) {
      int k = 0;
      for (int oy = -1; oy <= 1; ++oy)
        for (int ox = -1; ox <= 1; ++ox, ++k) {
          int ix = cx + ox, iy = cy + oy;
          if (box_.periodic_x) ix = (ix + nx_) % nx_;
          if (box_.periodic_y) iy = (iy + ny_) % ny_;
          if (ix < 0 || ix >= nx_ || iy < 0 || iy >= ny_) continue;
          stencil_[9 * static_cast<size_t>(cy * nx_ + cx) + k] = iy * nx_ + ix;
        }
    }
  start_.assign(static_cast<size_t>(nx_) * ny_ + 1, 0);
}

int NeighborGrid::cell_index(double x, double y) const {
  int cx = static_cast<int>(std::floor((x - box_.x0) / cell_w_));
  int cy = static_cast<int>(std::floor((y - box_.y0) / cell_h_));
  if (box_.periodic_x) cx = ((cx % nx_) + nx_) % nx_;
  if (box_.periodic_y) cy = ((cy % ny_) + ny_) % ny_;
  cx = std::clamp(cx, 0, nx_ - 1);
  cy = std::clamp(cy, 0, ny_ - 1);
  return cy * nx_ + cx;
}

void NeighborGrid::append_candidates(int a, const Eigen::ArrayXd& x, const Eigen::ArrayXd& y,
                                     int fluid, std::vector<int>& fluid_out,
                                     std::vector<int>& boundary_out) const {
  const double xa = x[a], ya = y[a];
  const int* cells = &stencil_[9 * static_cast<size_t>(cell_of_[a])];
  for (int k = 0; k < 9; ++k) {
    const int c = cells[k];
    if (c < 0) continue;
    const int s0 = start_[c], s1 = start_[c + 1];
    // Branch-free appends: every candidate is written, and the end advances
    // only for accepted ones (about a third), which a branch would mispredict.
    size_t nf = fluid_out.size(), nb = boundary_out.size();
    fluid_out.resize(nf + (s1 - s0));
    boundary_out.resize(nb + (s1 - s0));
    int *fo = fluid_out.data(), *bo = boundary_out.data();
    for (int s = s0; s < s1; ++s) {
      const int b = order_[s];
      double dx = xa - x_sorted_[s], dy = ya - y_sorted_[s];
      image_.apply(dx, dy);
      const bool keep = (dx * dx + dy * dy < support2_) & (b != a);
      fo[nf] = b;
      nf += keep & (b < fluid);
      bo[nb] = b;
      nb += keep & (b >= fluid);
    }
    fluid_out.resize(nf);
    boundary_out.resize(nb);
  }
}

size_t NeighborGrid::bytes() const {
  return list_.capacity() * sizeof(int) + (list_start_.capacity() + list_split_.capacity()) * sizeof(size_t) +
         (cell_of_.capacity() + order_.capacity() + start_.capacity() +
          stencil_.capacity()) * sizeof(int) +
         (x_built_.size() + y_built_.size() + x_sorted_.size() + y_sorted_.size()) * sizeof(double);
}

void NeighborGrid::update(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y, int fluid) {
  if (x.size() != x_built_.size() || skin_ <= 0.0 || fluid != fluid_built_) return build(x, y, fluid);
  const double limit2 = 0.25 * skin_ * skin_;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    double dx = x[i] - x_built_[i], dy = y[i] - y_built_[i];
    box_.min_image(dx, dy);
    if (dx * dx + dy * dy > limit2) return build(x, y, fluid);
  }
}

void NeighborGrid::build(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y, int fluid) {
  const int n = static_cast<int>(x.size());
  fluid_built_ = fluid;
  if (fluid < 0 || fluid > n) fluid = n;
  x_built_ = x;
  y_built_ = y;
  ++builds_;
  cell_of_.resize(n);
  for (int i = 0; i < n; ++i) cell_of_[i] = cell_index(x[i], y[i]);
  counting_sort(cell_of_, cell_count(), start_, order_);
  x_sorted_.resize(n);
  y_sorted_.resize(n);
  for (int s = 0; s < n; ++s) {
    x_sorted_[s] = x[order_[s]];
    y_sorted_[s] = y[order_[s]];
  }

  // Neighbour lists: each thread lists a contiguous block of particles into
  // its own buffer, then the blocks are copied into place in thread order.
  list_start_.resize(static_cast<size_t>(n) + 1);
  list_split_.resize(static_cast<size_t>(n));
  list_start_[0] = 0;
#pragma omp parallel
  {
#ifdef _OPENMP
    const int threads = omp_get_num_threads(), t = omp_get_thread_num();
#else
    const int threads = 1, t = 0;
#endif
#pragma omp single
    thread_lists_.resize(threads);
    ThreadScratch& scratch = thread_lists_[t];
    std::vector<int>& mine = scratch.list;
    std::vector<int>& boundary_part = scratch.boundary;
    std::vector<int>& dropped = scratch.dropped;
    mine.clear();
    const int lo = static_cast<int>(static_cast<long>(n) * t / threads);
    const int hi = static_cast<int>(static_cast<long>(n) * (t + 1) / threads);
    for (int a = lo; a < hi; ++a) {
      boundary_part.clear();
      dropped.clear();
      append_candidates(a, x, y, fluid, mine, a < fluid ? boundary_part : dropped);
      list_split_[a] = mine.size();  // block-local for now
      mine.insert(mine.end(), boundary_part.begin(), boundary_part.end());
      list_start_[a + 1] = mine.size();
    }
#pragma omp barrier
#pragma omp single
    {
      size_t total = 0;
      for (auto& l : thread_lists_) total += l.list.size();
      // An eighth of headroom, so a later build with a few more pairs
      // does not reallocate (no allocation once sizes settle).
      if (total + kOverrun > list_.capacity()) list_.reserve((total + kOverrun) * 9 / 8);
      list_.resize(total + kOverrun);
      std::fill(list_.end() - kOverrun, list_.end(), 0);
    }
    size_t base = 0;
    for (int k = 0; k < t; ++k) base += thread_lists_[k].list.size();
    std::copy(mine.begin(), mine.end(), list_.begin() + static_cast<long>(base));
    for (int a = lo; a < hi; ++a) {
      list_start_[a + 1] += base;
      list_split_[a] += base;
    }
  }
}

}  // namespace sph
