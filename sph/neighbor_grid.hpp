// Cell-linked list: particles binned into square cells no smaller than the
// kernel support, so all neighbours of a particle lie in its 3x3 block of
// cells. build() sorts particles into cells (counting sort, O(N)) and then
// records each particle's neighbours within the support once, so the
// density, boundary and force passes walk short lists instead of testing
// every candidate in nine cells three times. Lists reach `support + skin`
// (Verlet lists) and update() rebuilds them only once some particle has moved
// more than skin/2: pairs listed beyond the support add exact zeros, since
// the kernels vanish there. No allocation once sizes settle.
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
  // The skin is `skin_fraction * support`, reduced (to zero if need be) so a
  // periodic side still holds three cells.
  NeighborGrid(const Box& bounds, double support, double skin_fraction = 0.1);

  // Rebuilds the lists unconditionally.
  void build(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y);
  // Rebuilds only if a particle moved more than skin/2 since the last build.
  void update(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y);
  long builds() const { return builds_; }

  // Calls f(b, dx, dy, r2) for every particle b != a with |r_a - r_b| < support
  // at the last build(), where (dx, dy) = r_a - r_b under the minimum image
  // convention, in a fixed order (so sums do not depend on the thread count).
  template <class F>
  void for_each_neighbor(int a, const Eigen::ArrayXd& x, const Eigen::ArrayXd& y, F&& f) const {
    const double xa = x[a], ya = y[a];
    for (size_t k = list_start_[a], e = list_start_[a + 1]; k < e; ++k) {
      const int b = list_[k];
      double dx = xa - x[b], dy = ya - y[b];
      box_.min_image(dx, dy);
      f(b, dx, dy, dx * dx + dy * dy);
    }
  }

  // Neighbour pairs found by the last build (each pair counted twice).
  size_t pair_count() const { return list_start_.empty() ? 0 : list_start_.back(); }

  double support() const { return support_; }
  double skin() const { return skin_; }
  int cells_x() const { return nx_; }
  int cells_y() const { return ny_; }

 private:
  int cell_index(double x, double y) const;

  Box box_;
  double support_, skin_, support2_;  // support2_: (support + skin)^2, the list radius
  Eigen::ArrayXd x_built_, y_built_;  // positions at the last build
  long builds_ = 0;
  int nx_, ny_;
  double cell_w_, cell_h_;
  std::vector<int> stencil_;   // 9 neighbour cells per cell, -1 outside
  std::vector<int> cell_of_;   // cell of each particle
  std::vector<int> start_;     // first slot of each cell in order_, size cells+1
  std::vector<int> order_;     // particle indices sorted by cell
  std::vector<int> fill_;      // scratch for the counting sort
  // Neighbour lists in compressed rows: particle a's are list_[list_start_[a] ..
  // list_start_[a+1]). Each thread fills its own block first.
  std::vector<size_t> list_start_;
  std::vector<int> list_;
  std::vector<std::vector<int>> thread_lists_;

  template <class F>
  void for_each_candidate(int a, const Eigen::ArrayXd& x, const Eigen::ArrayXd& y, F&& f) const;
};

}  // namespace sph
