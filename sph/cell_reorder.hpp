// Periodic reordering of the fluid particles by neighbour-grid cell, for
// memory locality. The pair loops gather each neighbour's fields by index;
// in cell order a particle's neighbours sit in three short runs of
// consecutive indices (its row of cells and the rows either side), so the
// gathers hit cache lines the previous particle already loaded. The order a
// case is built in (rows of particles) is nearly as good until the flow
// mixes the particles; reordering every sph.reorder_every steps (1000 by
// default), and sooner once a list rebuild finds over 5 % of the fluid
// particles out of cell order (sph::Simulation), keeps it so.
#pragma once

#include "sph/neighbor_grid.hpp"
#include "sph/particles.hpp"

#include <Eigen/Core>

#include <vector>

namespace sph {

class CellReorder {
 public:
  // Permutes the fluid particles [0, P.fluid) into the order of `grid`'s
  // cells at their current positions (stable within a cell), every
  // per-particle array alike; boundary particles keep their places. The
  // permutation depends only on the positions and the current order, so a
  // run resumed from a checkpoint reorders exactly as the original did.
  // The grid's lists are stale afterwards: build them again.
  void apply(Particles& P, const NeighborGrid& grid);

 private:
  std::vector<int> cell_, start_, order_;  // kept between calls: no allocation once sized
  Eigen::ArrayXd scratch_;
};

}  // namespace sph
