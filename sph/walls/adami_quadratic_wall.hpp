// Adami, Hu & Adams (2012) pressure and density (docs/physics.md eqs.
// (25)-(26)) with the velocity of each boundary particle continued from a
// weighted least-squares fit, along the wall normal, of the fluid velocity
// through the wall's own velocity (docs/physics.md sec. 24, eqs. (71)-(73);
// the normal-distance extrapolation of Morris, Fox & Zhu 1997 carried to
// second order; docs/references.md). Boundary particle w at depth d_w below
// the surface, n_w the unit normal out of the solid at the surface point q_w
// nearest to w; its fluid neighbours f at distances d_f = (r_f - q_w) . n_w:
//   minimise  sum_f W_wf (v_f - v_wall - a d_f - b d_f^2)^2  over a, b,
//   v_w = v_wall - a d_w + b d_w^2,
// with b = 0 (the straight-line fit) where the d_f do not determine a
// curvature. A velocity that equals v_wall on the wall and is quadratic in
// the distance from it (Couette, Poiseuille) is continued exactly to every
// boundary particle; Adami's 2 v_wall - vbar (24) is exact only for a linear
// one whose Shepard average sits at distance d_w. The implicit viscous step
// takes this velocity as the linear map (85) of the fluid velocities inside
// its operator (fit_weights(), docs/physics.md sec. 22).
#pragma once

#include "sph/walls/adami_wall.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

// Kernel-weighted moments of w's fluid neighbours: S[k] = sum_f W_wf d_f^k,
// Tu[k] = sum_f W_wf d_f^k (u_f - u_wall), Tv likewise, d_f = (r_f - r_w) . n + phi.
struct WallMoments {
  double S[5] = {0, 0, 0, 0, 0}, Tu[3] = {0, 0, 0}, Tv[3] = {0, 0, 0};
};

template <class Kernel>
WallMoments wall_moments(const WallContext<Kernel>& ctx, const Particles& P, const NeighborGrid& grid,
                         int w, const Solid& solid, double nx, double ny, double phi) {
  WallMoments m;
  const NeighborGrid::Row row = grid.row(w);  // fluid neighbours only
  for (const int* it = row.begin; it != row.end; ++it) {
    const int f = *it;
    double dx = P.x[f] - P.x[w], dy = P.y[f] - P.y[w];
    ctx.box.min_image(dx, dy);
    const double d = dx * nx + dy * ny + phi;
    const double du = P.u[f] - solid.vx, dv = P.v[f] - solid.vy;
    double dk = ctx.kernel.w(std::sqrt(dx * dx + dy * dy));  // W_wf d^k
    for (int k = 0; k < 5; ++k, dk *= d) {
      m.S[k] += dk;
      if (k < 3) {
        m.Tu[k] += dk * du;
        m.Tv[k] += dk * dv;
      }
    }
  }
  return m;
}

struct AdamiQuadraticWall : ShowsSeenVelocity {
  static constexpr const char* kName = "adami_quadratic";
  // Below this det / (S2 S4) the fit is a straight line (b = 0): the fluid
  // seen by w lies at (nearly) one distance from the wall.
  static constexpr double kMinDeterminant = 1e-2;

  template <class Kernel>
  static void update(const WallContext<Kernel>& ctx, Particles& P, const NeighborGrid& grid, int w,
                     double& seen_u, double& seen_v) {
    const int nf = P.fluid;
    if (adami_pressure(ctx, P, w, adami_sums(ctx, P, grid, w)))
      fitted_velocity(ctx, P, grid, w, P.wall_u[w - nf], P.wall_v[w - nf]);
    seen_u = P.wall_u[w - nf];
    seen_v = P.wall_v[w - nf];
  }

  // The implicit viscous step takes this wall's velocity inside its operator
  // (sph/implicit_viscosity.hpp, docs/physics.md eqs. (85)-(88)), through
  // fit_weights(), not lagged: lagged a step of the implicit dt the fit does
  // not settle.
  static constexpr bool kImplicitFit = true;

  // The fit (72)-(74) of boundary particle w as a linear map of its fluid
  // neighbours' velocities (eq. (85)):
  //   v_w = v_wall + sum_f c_wf (v_f - v_wall),
  //   curved:   c_wf = W_wf [ -d_w (d_f S_4 - d_f^2 S_3) + d_w^2 (S_2 d_f^2 - S_3 d_f) ] / D,
  //   straight: c_wf = -d_w W_wf d_f / S_2   (0 if S_2 = 0),
  // c_wf written to c[k] for the k-th entry of w's row (the same d_f and
  // W_wf as fitted_velocity(), which gives the same v_w to round-off); base
  // = v_wall (1 - sum_f c_wf), so v_w = base + sum_f c_wf v_f. A row without
  // fluid neighbours gives base = v_wall, as update() leaves it.
  template <class Kernel>
  static void fit_weights(const WallContext<Kernel>& ctx, const Particles& P, const NeighborGrid& grid, int w,
                          double* c, double& base_u, double& base_v) {
    const Solid& solid = ctx.solids[P.solid[w - P.fluid]];
    double nx, ny, phi;
    solid.nearest_normal(ctx.box, P.x[w], P.y[w], nx, ny, phi);
    const double depth = std::max(-phi, 0.0);
    const NeighborGrid::Row row = grid.row(w);  // fluid neighbours only
    const int count = static_cast<int>(row.end - row.begin);
    double S[5] = {0, 0, 0, 0, 0};
    for (int k = 0; k < count; ++k) {  // c[k] holds W_wf, then d_f, until the weights
      const int f = row.begin[k];
      double dx = P.x[f] - P.x[w], dy = P.y[f] - P.y[w];
      ctx.box.min_image(dx, dy);
      const double d = dx * nx + dy * ny + phi;
      double dk = ctx.kernel.w(std::sqrt(dx * dx + dy * dy));
      for (int i = 0; i < 5; ++i, dk *= d) S[i] += dk;
      c[k] = d;
    }
    const double det = S[2] * S[4] - S[3] * S[3];
    const bool curved = det > kMinDeterminant * S[2] * S[4];
    double sum = 0;
    for (int k = 0; k < count; ++k) {
      const int f = row.begin[k];
      double dx = P.x[f] - P.x[w], dy = P.y[f] - P.y[w];
      ctx.box.min_image(dx, dy);
      const double d = c[k], W = ctx.kernel.w(std::sqrt(dx * dx + dy * dy));
      const double a = curved ? (d * S[4] - d * d * S[3]) / det : (S[2] > 0 ? d / S[2] : 0.0);
      const double b = curved ? (S[2] * d * d - S[3] * d) / det : 0.0;
      c[k] = W * (-a * depth + b * depth * depth);
      sum += c[k];
    }
    base_u = solid.vx * (1.0 - sum);
    base_v = solid.vy * (1.0 - sum);
  }

 private:
  // v_w of (73): the fit continued to w's depth.
  template <class Kernel>
  static void fitted_velocity(const WallContext<Kernel>& ctx, const Particles& P, const NeighborGrid& grid,
                              int w, double& wu, double& wv) {
    const Solid& solid = ctx.solids[P.solid[w - P.fluid]];
    double nx, ny, phi;  // phi = -d_w, the signed distance of w (negative inside)
    solid.nearest_normal(ctx.box, P.x[w], P.y[w], nx, ny, phi);
    const double depth = std::max(-phi, 0.0);
    const WallMoments m = wall_moments(ctx, P, grid, w, solid, nx, ny, phi);
    const double* S = m.S;
    const double det = S[2] * S[4] - S[3] * S[3];
    const bool curved = det > kMinDeterminant * S[2] * S[4];
    // a, b of the fit for one velocity component, T its moments.
    auto ghost = [&](const double* T, double v_wall) {
      const double a = curved ? (T[1] * S[4] - T[2] * S[3]) / det : (S[2] > 0 ? T[1] / S[2] : 0.0);
      const double b = curved ? (S[2] * T[2] - S[3] * T[1]) / det : 0.0;
      return v_wall - a * depth + b * depth * depth;
    };
    wu = ghost(m.Tu, solid.vx);
    wv = ghost(m.Tv, solid.vy);
  }
};

}  // namespace sph
