// Quantities of the periodic cylinder lattice (Morris, Fox & Zhu 1997 sec.
// 3.3), which has no exact solution: flux, drag, permeability and velocity
// profiles, docs/physics.md eqs. (39)-(43).
#pragma once

#include "sph/case.hpp"
#include "sph/config.hpp"

#include <vector>

namespace sph {

struct LatticeFlow {
  // Volume flux through a cross-section over the cell side: the mean of u
  // over the whole cell area, cylinder included, sum_f u_f (m_f/rho_f) / L^2 [m/s].
  double superficial_velocity = 0;
  double mean_fluid_velocity = 0;  // mean u over fluid particles [m/s]
  // x-force per unit length the fluid exerts on the cylinder, from the
  // fluid-boundary pair forces: -sum_f m_f a_f(boundary part) [N/m].
  double drag_per_length = 0;
  double body_force_per_length = 0;  // F times fluid mass per unit length [N/m]
  double permeability = 0;           // k = nu U_s / F [m^2]
  // Sangani & Acrivos (1982)'s K: the force per cylinder is the driving
  // force over the whole cell, K = rho0 F L^2 / (mu U_s) [-], eq. (42).
  double drag_coefficient = 0;
  // The drag from the fluid-boundary pair forces over mu U_s, D / (mu U_s):
  // at steady state and with the symmetric form the body force on the fluid
  // area only, rho0 F (L^2 - pi a^2) / (mu U_s) [-], eq. (42).
  double drag_coefficient_pair_force = 0;
};

// Sangani & Acrivos (1982)'s dilute expansion for a square array of
// cylinders at solid fraction c = pi a^2 / L^2 (their result for Stokes flow,
// good to a few per cent up to c ~ 0.4), eq. (42):
//   K = 4 pi / (-ln(c)/2 - 0.738 + c - 0.887 c^2 + 2.038 c^3).
double sangani_acrivos_drag(double solid_fraction);

// `field` must carry the masses and the wall forces (the solver's particles).
LatticeFlow lattice_flow(const FieldView& field, const Config& config);
inline LatticeFlow lattice_flow(const Particles& particles, const Config& config) {
  return lattice_flow(FieldView::of(particles), config);
}

// u of fluid particles within dx/2 of the line x = x_line, binned by y into
// `bins` bins over [0, L] (periodic images counted). Empty bins hold NaN.
struct LineProfile {
  std::vector<double> y, u;
};
LineProfile line_profile(const Particles& particles, const Config& config, double x_line, double dx);

// Relative change of a signal over the last tenth of its time series:
// |s(t) - s(0.9 t)| / |s(t)|, s(0.9 t) the latest sample at or before 0.9 t.
class SteadyStateIndicator {
 public:
  void add(double t, double value);
  double relative_change() const;
  // The same of a whole series (a case's History: times and one scalar).
  static double of(const std::vector<double>& t, const std::vector<double>& values);

 private:
  std::vector<double> t_, v_;
};

}  // namespace sph
