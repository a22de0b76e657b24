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
//   // The same for the implicit viscous step (sph/implicit_viscosity.hpp),
//   // one boundary neighbour b of a: v_aB = gain v_a - (wu, wv), the part
//   // proportional to v_a (gain) taken implicitly, the rest (wu, wv) as given,
//   // from the lagged velocities mirrored_velocity() gave at the step's start.
//   template <class Kernel>
//   static void implicit_split(const WallContext<Kernel>&, const Particles&, int a, int b,
//                              double dx, double dy, const double* lagged_u, const double* lagged_v,
//                              double& gain, double& wu, double& wv);
//   template <class Kernel>
//   static void mirrored_velocity(const WallContext<Kernel>&, const Particles&, const NeighborGrid&,
//                                 int w, double& su, double& sv);
// or, instead of those two, a treatment whose boundary velocity is a linear
// map of the fluid velocities that the implicit step takes inside its
// operator (docs/physics.md eqs. (85)-(88)) declares
//   static constexpr bool kImplicitFit = true;
//   // Boundary particle w: v_w = (base_u, base_v) + sum_k c[k] v_f(k), f(k)
//   // the k-th (fluid) entry of w's row.
//   template <class Kernel>
//   static void fit_weights(const WallContext<Kernel>&, const Particles&, const NeighborGrid&, int w,
//                           double* c, double& base_u, double& base_v);
// Adding one: a header here, a WallKind value and name (sph/config.*), a
// case of with_wall() in sph/forces.cpp, and its tests (docs/architecture.md).
#pragma once

#include "sph/boundary.hpp"
#include "sph/domain.hpp"
#include "sph/forces.hpp"
#include "sph/neighbor_grid.hpp"
#include "sph/particles.hpp"
#include "sph/simd.hpp"

#include <type_traits>
#include <vector>

namespace sph {

// Whether Wall takes the implicit step's boundary velocity inside the
// operator (Wall::kImplicitFit, see above); false where it is not declared.
template <class Wall, class = void>
struct ImplicitFit : std::false_type {};
template <class Wall>
struct ImplicitFit<Wall, std::void_t<decltype(Wall::kImplicitFit)>> : std::bool_constant<Wall::kImplicitFit> {};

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
