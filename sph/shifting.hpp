// Particle shifting, Fickian form (Lind, Xu, Stansby & Rogers 2012; the
// coefficient as in Skillen, Lind, Stansby & Rogers 2013; docs/physics.md
// sec. 19, eq. (51); docs/references.md): after each step every fluid
// particle moves down the gradient of the particle concentration C,
//   dr_a = -D grad C_a,   grad C_a = sum_b (m_b / rho_b) grad_a W_ab,
//   D = A h |v_a| dt,
// boundary neighbours included, so a particle is not pushed into a wall.
// The shift is capped at 0.2 h a step. It carries no velocity or density
// correction. On a perfect lattice grad C = 0 and nothing moves; a particle
// at rest is never shifted, so the shift is of the order of the distance a
// particle travels. `sph.regularisation: shifting`, `sph.shifting_coefficient`.
#pragma once

#include "sph/domain.hpp"
#include "sph/parallel.hpp"
#include "sph/particles.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

struct ParticleShifting {
  double coefficient = 2.0;  // A [-]
  double h = 0;              // smoothing length [m]

  // Shifts the fluid particles of P by the concentration gradient of the last
  // evaluation (P.grad_cx, P.grad_cy) over a step of dt.
  void apply(Particles& P, double dt) const {
    const double cap = 0.2 * h, cap2 = cap * cap;
    for_blocks(0, P.fluid, [&](int lo, int hi) {
      for (int a = lo; a < hi; ++a) {
        const double d = coefficient * h * std::sqrt(P.u[a] * P.u[a] + P.v[a] * P.v[a]) * dt;
        double sx = -d * P.grad_cx[a], sy = -d * P.grad_cy[a];
        const double s2 = sx * sx + sy * sy;
        if (s2 > cap2) {
          const double scale = cap / std::sqrt(s2);
          sx *= scale;
          sy *= scale;
        }
        P.x[a] += sx;
        P.y[a] += sy;
      }
    });
  }
};

}  // namespace sph
