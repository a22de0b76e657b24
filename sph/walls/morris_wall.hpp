// Morris, Fox & Zhu (1997) sec. 2.6 (docs/physics.md eqs. (22)-(23);
// docs/references.md): in the viscous term only, a boundary particle B seen
// from fluid particle a uses
//   v_aB = beta (v_a - v_wall),  beta = min(beta_max, 1 + d_B / d_a),
// d_a, d_B the normal distances of a and B to the solid's tangent plane at
// the point nearest to a. Boundary pressure follows the boundary density,
// which stays at its initial value (rho0).
#pragma once

#include "sph/walls/wall.hpp"

#include <algorithm>

namespace sph {

struct MorrisWall {
  static constexpr const char* kName = "morris";

  template <class Kernel>
  static void update(const WallContext<Kernel>& ctx, Particles& P, const NeighborGrid&, int w,
                     double& seen_u, double& seen_v) {
    P.p[w] = ctx.params.eos.pressure(P.rho[w]);
    seen_u = P.u[w];  // unused: beta replaces it
    seen_v = P.v[w];
  }

  // Lane by lane: beta comes from the distances to the solid's tangent plane.
  template <class Kernel>
  static void velocity_difference(const WallContext<Kernel>& ctx, const Particles& P, int a,
                                  const double*, const double*, const int* idx, int valid,
                                  const simd::Vec& dx, const simd::Vec& dy, simd::Vec& du,
                                  simd::Vec& dv) {
    for (int i = 0; i < simd::kLanes; ++i) {
      double dui = 0, dvi = 0;
      if (i < valid) relative_velocity(ctx, P, a, idx[i], dx[i], dy[i], dui, dvi);
      du[i] = dui;
      dv[i] = dvi;
    }
  }

  // v_aB for fluid a and boundary b at separation (dx, dy) = r_a - r_b.
  template <class Kernel>
  static void relative_velocity(const WallContext<Kernel>& ctx, const Particles& P, int a, int b,
                                double dx, double dy, double& du, double& dv) {
    const Solid& s = ctx.solids[P.solid[b - P.fluid]];
    double da, db;
    s.morris_distances(ctx.box, P.x[a], P.y[a], dx, dy, da, db);
    da = std::max(da, 1e-3 * ctx.params.h);  // a particle on the wall: beta -> cap
    const double beta = std::min(ctx.params.beta_max, 1.0 + std::max(db, 0.0) / da);
    du = beta * (P.u[a] - s.vx);
    dv = beta * (P.v[a] - s.vy);
  }
};

}  // namespace sph
