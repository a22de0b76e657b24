// Transport-velocity formulation (Adami, Hu & Adams 2013 [AHA13];
// docs/physics.md sec. 20, eqs. (52)-(56); docs/references.md),
// `sph.regularisation: transport_velocity`. Particles are advected with
//   v~_a = v_a + (dt/2) a_b,a,
//   a_b,a = -(p_b / m_a) sum_b (V_a^2 + V_b^2) grad_a W_ab,   V = m / rho,
// a constant background pressure p_b (`sph.transport_pressure`, default
// rho0 c^2) acting on the particle positions only: it vanishes on a perfect
// lattice and pushes particles out of clusters into voids. The momentum
// equation gains the divergence of the artificial stress
//   A_a = rho_a v_a (v~_a - v_a)   (a tensor: A_kl = rho v_k (v~ - v)_l),
//   dv_a/dt += (1/rho) div A,
// which the pair loop (sph/forces.cpp) discretises in the shape of the
// chosen pressure gradient (sph/pressure_gradient.hpp) with -A in place of
// p I, component by component:
//   symmetric:  + sum_b m_b (A_a / rho_a^2 + A_b / rho_b^2) . grad_a W_ab
//               (pair-antisymmetric: conserves linear momentum, as (14) does);
//   asymmetric: + (1/rho_a) sum_b (m_b / rho_b) A_b . grad_a W_ab;
//   difference: + (1/rho_a) sum_b (m_b / rho_b) (A_b - A_a) . grad_a W_ab.
// [AHA13]'s own form, (V_a^2 + V_b^2) (A_a + A_b) / (2 m_a), is the
// symmetric one for equal masses. a_b itself has the one shape above for
// every form: the difference form of a uniform p_b would be zero.
// Boundary particles move with their wall (v~ = v, so A = 0 there) and take
// part in a_b as neighbours, so fluid is pushed off walls as off particles.
// Time integration (sph/integrator.hpp): the evaluation computes a_b first,
// sets v~ - v = (dt/2) a_b with the step's dt (set_transport_step; with the
// implicit viscous step, dt capped at the explicit viscous limit,
// sph::Simulation::transport_step, docs/physics.md sec. 22), then the
// rates with that A; the integrators move positions with v + (v~ - v), each
// step displacing a particle by dt^2/2 a_b beyond v dt as the kick-drift-kick
// scheme of [AHA13] does. Everything an evaluation uses comes from the state
// and dt, so a resumed run repeats the evaluations bit for bit.
#pragma once

#include "sph/simd.hpp"

namespace sph {

// Off (the default): the pair loop compiles none of the terms above.
struct NoTransportVelocity {
  static constexpr bool kOn = false;
};
struct TransportVelocity {
  static constexpr bool kOn = true;

  // The pair term of a_b,a / (-p_b) over grad_a W_ab: (V_a^2 + V_b^2) / m_a,
  // from V_a^2 / m_a, 1 / m_a and V_b^2; T is double or simd::Vec.
  template <class T>
  static T background_coefficient(double va2_over_ma, double inv_ma, T vb2) {
    return va2_over_ma + vb2 * inv_ma;
  }
};

}  // namespace sph
