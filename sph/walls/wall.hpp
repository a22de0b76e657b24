// What a wall treatment gives the pair loop (sph/forces.cpp), which is
// templated on it and has no wall-specific branch. A treatment is a type with
//   static constexpr const char* kName;
//   // Boundary particle w, before the pair loop: its pressure and density
//   // (P.p[w], P.rho[w]) and the velocity it shows the viscous term.
//   template <class Kernel>
//   static void update(const WallContext<Kernel>&, Particles&, const NeighborGrid&, int w,
//                      double& seen_u, double& seen_v);
//   // Fluid particle a and a block of kLanes of its boundary neighbours idx,
//   // the first `valid` of them in its row, at separations (dx, dy) = r_a - r_b:
//   // the velocity difference the viscous term takes.
//   template <class Kernel>
//   static void velocity_difference(const WallContext<Kernel>&, const Particles&, int a,
//                                   const double* seen_u, const double* seen_v, const int* idx,
//                                   int valid, const simd::Vec& dx, const simd::Vec& dy,
//                                   simd::Vec& du, simd::Vec& dv);
// Adding one: a header here, a WallKind value and name (sph/config.*), a
// case of with_wall() in sph/forces.cpp, and its tests (docs/architecture.md).
#pragma once

#include "sph/boundary.hpp"
#include "sph/domain.hpp"
#include "sph/forces.hpp"
#include "sph/neighbor_grid.hpp"
#include "sph/particles.hpp"
#include "sph/simd.hpp"

#include <vector>

namespace sph {

// What the hooks read of the pair loop, fixed at setup.
template <class Kernel>
struct WallContext {
  const Kernel& kernel;
  const ForceParams& params;
  const Box& box;
  const PeriodicImage& image;
  const std::vector<Solid>& solids;
};

}  // namespace sph
