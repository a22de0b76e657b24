// Cell-linked list: particles binned into square cells no smaller than the
// kernel support, so all neighbours of a particle lie in its 3x3 block of
// cells. Rebuilt by counting sort in O(N); no allocation after the first
// build at a given size.
#pragma once

#include "sph/domain.hpp"

#include <Eigen/Core>

#include <array>
#include <stdexcept>
#include <vector>

namespace sph {

class NeighborGrid {
 public:
  // `bounds` must contain every particle along non-periodic directions.
  NeighborGrid(const Box& bounds, double support);

  void build(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y);

  // Calls f(b, dx, dy, r2) for every particle b != a with |r_a - r_b| < support,
  // where (dx, dy) = r_a - r_b under the minimum image convention.
  template <class F>
  void for_each_neighbor(int a, const Eigen::ArrayXd& x, const Eigen::ArrayXd& y, F&& f) const {
    const double xa = x[a], ya = y[a];
    const int* cells = &stencil_[9 * static_cast<size_t>(cell_of_[a])];
    for (int k = 0; k < 9; ++k) {
      const int c = cells[k];
      if (c < 0) continue;
      for (int s = start_[c], e = start_[c + 1]; s < e; ++s) {
        const int b = order_[s];
        if (b == a) continue;
        double dx = xa - x[b], dy = ya - y[b];
        box_.min_image(dx, dy);
        const double r2 = dx * dx + dy * dy;
        if (r2 < support2_) f(b, dx, dy, r2);
      }
    }
  }

  double support() const { return support_; }
  int cells_x() const { return nx_; }
  int cells_y() const { return ny_; }

 private:
  int cell_index(double x, double y) const;

  Box box_;
  double support_, support2_;
  int nx_, ny_;
  double cell_w_, cell_h_;
  std::vector<int> stencil_;   // 9 neighbour cells per cell, -1 outside
  std::vector<int> cell_of_;   // cell of each particle
  std::vector<int> start_;     // first slot of each cell in order_, size cells+1
  std::vector<int> order_;     // particle indices sorted by cell
  std::vector<int> fill_;      // scratch for the counting sort
};

}  // namespace sph
