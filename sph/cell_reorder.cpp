#include "sph/cell_reorder.hpp"

namespace sph {

void CellReorder::apply(Particles& P, const NeighborGrid& grid) {
  const int nf = P.fluid;
  cell_.resize(nf);
  for (int i = 0; i < nf; ++i) cell_[i] = grid.cell_index(P.x[i], P.y[i]);
  counting_sort(cell_, grid.cell_count(), start_, order_);
  scratch_.resize(nf);
  for (Eigen::ArrayXd* a : P.per_particle()) {
    for (int k = 0; k < nf; ++k) scratch_[k] = (*a)[order_[k]];
    a->head(nf) = scratch_;
  }
}

}  // namespace sph
