// Kernel gradient correction, `sph.gradient_correction: bonet_lok`: the
// mixed kernel and gradient correction of Bonet & Lok (1999) [BL99]
// (docs/physics.md sec. 26, eqs. (80)-(84); docs/references.md). With the
// volumes V_b = m_b / rho_b and sums over fluid and boundary neighbours,
// the particle itself included,
//   S_a = sum_b V_b W_ab,   gamma_a = sum_b V_b grad_a W_ab              (80)
//   grad~ W_ab = (grad_a W_ab - W_ab gamma_a / S_a) / S_a               (81)
//     (the gradient of the Shepard kernel W_ab / S_a)
//   M_a = sum_b V_b grad~ W_ab (x_b - x_a)^T,   L_a = M_a^-1              (82)
//   grad^ W_ab = L_a grad~ W_ab = A_a grad_a W_ab + W_ab c_a,
//     A_a = L_a / S_a,   c_a = -L_a gamma_a / S_a^2.                      (83)
// Then sum_b V_b grad^ W_ab = 0 and sum_b V_b (x_b - x_a) grad^ W_ab^T = I
// on any particle set, so in every pressure-gradient form a uniform pressure
// gives no force and a linear one its exact gradient (84). The pair loop
// (sph/forces.cpp) puts grad^ in place of grad in the pressure term and in
// the transport velocity's div A, and adds the self pair b = a
// (grad^ W_aa = W(0) c_a). The continuity rate, the viscous term, the
// transport velocity's background push and the residual (18) keep the plain
// gradient. grad^ W_ab is not -grad^ W_ba, so no form conserves momentum
// pair by pair with the correction on.
// Where M_a is nearly singular (a particle with too few neighbours on some
// side, which walls and the periodic lattice never leave) L_a is ill-posed;
// there the particle keeps the plain gradient (A = I, c = 0).
#pragma once

#include "sph/domain.hpp"
#include "sph/neighbor_grid.hpp"
#include "sph/particles.hpp"
#include "sph/simd.hpp"

#include <Eigen/Core>

namespace sph {

// The per-particle A_a (row-major) and c_a of (83).
struct KernelGradientCorrection {
  // det M_a below this keeps the plain gradient; M = I for a full support.
  static constexpr double kMinDeterminant = 0.1;

  Eigen::ArrayXd a00, a01, a10, a11, cx, cy;

  // Fills A_a and c_a for the fluid particles from positions and 1/rho of
  // every particle (fluid and boundary); a grid row lists b != a. The
  // pairs' W_ab and grad_a W_ab = (gx, gy) come from the force pass's pair
  // geometry (sph/forces.cpp), list entry e at w[e], gx[e], gy[e].
  template <class Kernel>
  void update(const Kernel& k, const PeriodicImage& image, const Particles& P, const NeighborGrid& grid,
              const double* inv_rho, const double* w, const double* grad_x, const double* grad_y) {
    using simd::gather;
    using simd::kLanes;
    using simd::reduce;
    using simd::Vec;
    using simd::zero_past;
    const int nf = P.fluid;
    for (Eigen::ArrayXd* c : {&a00, &a01, &a10, &a11, &cx, &cy}) c->resize(nf);  // no-op once sized
    const double *x = P.x.data(), *y = P.y.data(), *m = P.m.data();
    const double w0 = k.w(0.0);
    const int* first = grid.first_slot();
    auto stored = [](const double* v) { return Vec(v, simd::stdx::element_aligned); };
#pragma omp parallel for schedule(static)
    for (int a = 0; a < nf; ++a) {
      const NeighborGrid::Row row = grid.row(a);
      const int* nb = row.begin;
      const int count = static_cast<int>(row.end - row.begin);
      const size_t e0 = static_cast<size_t>(nb - first);
      // With d = x_a - x_b: x_b - x_a = -d.
      Vec s = 0.0, gx = 0.0, gy = 0.0, gxx = 0.0, gxy = 0.0, gyy = 0.0, mx = 0.0, my = 0.0;
      for (int i = 0; i < count; i += kLanes) {
        const int* idx = nb + i;
        Vec dx = x[a] - gather(x, idx), dy = y[a] - gather(y, idx);
        image.apply(dx, dy);
        Vec vb = gather(m, idx) * gather(inv_rho, idx);
        zero_past(vb, count - i);  // the entries past the row add exact zeros
        const size_t e = e0 + static_cast<size_t>(i);
        const Vec vw = vb * stored(w + e), vgx = vb * stored(grad_x + e), vgy = vb * stored(grad_y + e);
        s += vw;
        gx += vgx;
        gy += vgy;
        gxx += vgx * dx;
        gxy += vgx * dy;
        gyy += vgy * dy;
        mx += vw * dx;
        my += vw * dy;
      }
      const double S = m[a] * inv_rho[a] * w0 + reduce(s);
      const double gam_x = reduce(gx), gam_y = reduce(gy);
      // sum_b V_b W_ab (x_b - x_a) and sum_b V_b grad_a W_ab (x_b - x_a)^T
      const double mu_x = -reduce(mx), mu_y = -reduce(my);
      const double g00 = -reduce(gxx), g01 = -reduce(gxy), g11 = -reduce(gyy);
      // M_a = (G - gamma mu^T / S) / S, (82) with (81) expanded
      const double m00 = (g00 - gam_x * mu_x / S) / S, m01 = (g01 - gam_x * mu_y / S) / S;
      const double m10 = (g01 - gam_y * mu_x / S) / S, m11 = (g11 - gam_y * mu_y / S) / S;
      const double det = m00 * m11 - m01 * m10;
      if (!(det > kMinDeterminant)) {
        a00[a] = a11[a] = 1.0;
        a01[a] = a10[a] = cx[a] = cy[a] = 0.0;
        continue;
      }
      const double l00 = m11 / det, l01 = -m01 / det, l10 = -m10 / det, l11 = m00 / det;
      a00[a] = l00 / S;
      a01[a] = l01 / S;
      a10[a] = l10 / S;
      a11[a] = l11 / S;
      cx[a] = -(l00 * gam_x + l01 * gam_y) / (S * S);
      cy[a] = -(l10 * gam_x + l11 * gam_y) / (S * S);
    }
  }
};

}  // namespace sph
