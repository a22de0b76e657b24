#include "sph/neighbor_grid.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace sph {

NeighborGrid::NeighborGrid(const Box& bounds, double support)
    : box_(bounds), support_(support), support2_(support * support) {
  nx_ = std::max(1, static_cast<int>(std::floor(box_.lx() / support)));
  ny_ = std::max(1, static_cast<int>(std::floor(box_.ly() / support)));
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

void NeighborGrid::build(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y) {
  const int n = static_cast<int>(x.size());
  cell_of_.resize(n);
  order_.resize(n);
  std::fill(start_.begin(), start_.end(), 0);
  for (int i = 0; i < n; ++i) {
    cell_of_[i] = cell_index(x[i], y[i]);
    ++start_[cell_of_[i] + 1];
  }
  for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  fill_.assign(start_.begin(), start_.end() - 1);
  for (int i = 0; i < n; ++i) order_[fill_[cell_of_[i]]++] = i;
}

}  // namespace sph
