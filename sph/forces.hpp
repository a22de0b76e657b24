// One evaluation of the SPH right-hand side: density (summation), pressure,
// boundary values, then accelerations, density rates and the consistency
// residual. The kernel, pressure-gradient formulation and wall treatment are
// template parameters fixed once at setup (make_force_evaluator), so the pair
// loop has no branch on any option. Each particle gathers from its neighbours
// and writes only its own slots: OpenMP over particles, no atomics, and a
// sum over each row (fluid part, then boundary part) in blocks of four lanes
// (sph/simd.hpp).
// The equations: docs/physics.md eqs. (9)-(26); with
// `sph.regularisation: transport_velocity` also (52)-(55)
// (sph/transport_velocity.hpp), a fourth template parameter; with
// `sph.gradient_correction: bonet_lok` (80)-(84) (sph/gradient_correction.hpp).
#pragma once

#include "sph/boundary.hpp"
#include "sph/config.hpp"
#include "sph/domain.hpp"
#include "sph/eos.hpp"
#include "sph/neighbor_grid.hpp"
#include "sph/particles.hpp"

#include <memory>
#include <vector>

namespace sph {

// Physical parameters the pair loop needs, derived once from the config.
struct ForceParams {
  double h = 1.0;           // smoothing length [m]
  double nu = 1.0;          // kinematic viscosity [m^2/s]
  double rho0 = 1.0;        // reference density [kg/m^3]
  double gx = 0, gy = 0;    // body force per unit mass [m/s^2]
  double beta_max = 1.5;    // Morris wall cap [-]
  double viscosity_eta = 0.01;  // regularisation of the viscous term [-]
  Eos eos;
  DensityMethod density = DensityMethod::Summation;
  bool transport_velocity = false;  // sph.regularisation: transport_velocity
  double transport_pressure = 0.0;  // its background pressure p_b [Pa]
  // false with time.viscous: implicit: evaluate() leaves the viscous term
  // (19) out and viscous_step() takes it implicitly
  bool explicit_viscosity = true;
  // sph.gradient_correction: bonet_lok, the pressure term's kernel gradient
  // corrected (sph/gradient_correction.hpp)
  bool gradient_correction = false;
};

// What one implicit viscous step did (sph/implicit_viscosity.hpp).
struct ViscousSolve {
  int iterations = 0;     // conjugate-gradient (BiCGSTAB with adami_quadratic) iterations
  double residual = 0.0;  // |b - A x| / |b| at the end [-]
  bool converged = true;  // residual <= tolerance within the iteration cap
};

class ForceEvaluator {
 public:
  virtual ~ForceEvaluator() = default;
  // Fills p, ax, ay, drho, residual (and rho for summation density, boundary
  // values for the wall treatment) from positions, velocities and densities.
  virtual void evaluate(Particles& particles, NeighborGrid& grid) = 0;
  // Whether the next evaluations fill residual, grad_cx and grad_cy (the sum
  // of (m_b/rho_b) grad_a W_ab: a diagnostic, and the shifting's input); on
  // until set. Off, they keep the values of the last evaluation that filled
  // them, and the force pass skips a quarter of its multiplications.
  virtual void set_residual(bool on) = 0;
  // Kernel support radius [m].
  virtual double support() const = 0;
  // Kernel value at r, for diagnostics and tests.
  virtual double kernel(double r) const = 0;
  // The step dt the transport velocity v~ = v + (dt/2) a_b of the next
  // evaluations takes (sph/transport_velocity.hpp); ignored without it. 0
  // until set: v~ = v.
  virtual void set_transport_step(double dt) = 0;
  // The backward-Euler viscous step of docs/physics.md sec. 22 on the fluid
  // velocities, at the current positions with the last evaluation's
  // densities (sph/implicit_viscosity.hpp); lag_walls() first, at the
  // step's start, gives it the wall velocities it lags.
  virtual void lag_walls(const Particles& particles, const NeighborGrid& grid) = 0;
  virtual ViscousSolve viscous_step(Particles& particles, NeighborGrid& grid, double dt, double theta,
                                    double tolerance, int max_iterations) = 0;
};

std::unique_ptr<ForceEvaluator> make_force_evaluator(const SphConfig& sph, const ForceParams& params,
                                                     const Box& box, std::vector<Solid> solids);

}  // namespace sph
