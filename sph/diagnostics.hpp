// Scalar diagnostics over the fluid particles; the residual and density
// variation are docs/physics.md eqs. (18) and (38).
#pragma once

#include "sph/particles.hpp"

namespace sph {

struct Diagnostics {
  double kinetic_energy = 0;         // 0.5 sum m |v|^2 [J/m]
  double max_speed = 0;              // [m/s]
  double rho_min = 0, rho_max = 0;   // [kg/m^3]
  double max_density_variation = 0;  // max |rho - rho0| / rho0 [-]
  // Of the particles' residual: in a Simulation, of the latest diagnostics
  // step, the last step or (with shifting) any step (Simulation::advance).
  double residual_mean = 0;          // mean h |sum_b (m_b/rho_b) grad_a W_ab| [-]
  double residual_max = 0;           // max of the same [-]
  bool finite = true;                // no NaN or Inf in velocity or density
};

Diagnostics compute_diagnostics(const Particles& particles, double rho0);

}  // namespace sph
