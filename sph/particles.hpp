// Particle data as struct-of-arrays. Fluid particles come first, [0, fluid),
// boundary particles after them, [fluid, size()), so each pass loops over a
// contiguous range with no per-particle kind test.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>

namespace sph {

enum class ParticleKind : int8_t { Fluid = 0, Boundary = 1 };

struct Particles {
  // Primary state, integrated in time.
  Eigen::ArrayXd x, y;      // position [m]
  Eigen::ArrayXd u, v;      // velocity [m/s]
  Eigen::ArrayXd rho;       // density [kg/m^3]
  Eigen::ArrayXd m;         // mass per unit depth [kg/m]
  // Derived each evaluation.
  Eigen::ArrayXd p;         // pressure [Pa]
  Eigen::ArrayXd ax, ay;    // acceleration [m/s^2]
  Eigen::ArrayXd drho;      // density rate [kg/m^3/s]
  Eigen::ArrayXd residual;  // h |sum_b (m_b/rho_b) grad_a W_ab| (fluid) [-]
  Eigen::ArrayXd grad_cx, grad_cy;  // sum_b (m_b/rho_b) grad_a W_ab (fluid): concentration gradient [1/m]
  Eigen::ArrayXd wall_ax, wall_ay;  // part of (ax, ay) from boundary neighbours (fluid) [m/s^2]
  Eigen::ArrayXd tu, tv;    // transport velocity minus velocity, v~ - v (zero unless transport_velocity) [m/s]
  // The last implicit viscous step's acceleration (v^{n+1} - v*) / dt (fluid;
  // zero unless time.viscous: implicit): the next solve's first guess and the
  // midpoint predictor's viscous part (sph/implicit_viscosity.hpp) [m/s^2].
  Eigen::ArrayXd visc_ax, visc_ay;
  // Boundary particles only (indexed from 0 = first boundary particle).
  Eigen::ArrayXi solid;     // which solid the particle belongs to
  Eigen::ArrayXd wall_u, wall_v;  // velocity the fluid sees in the viscous term [m/s]

  int fluid = 0;  // number of fluid particles

  int size() const { return static_cast<int>(x.size()); }
  int boundary() const { return size() - fluid; }
  ParticleKind kind(int i) const { return i < fluid ? ParticleKind::Fluid : ParticleKind::Boundary; }

  // The arrays holding one value per particle (not the boundary-only ones).
  std::array<Eigen::ArrayXd*, 19> per_particle() {
    return {&x, &y, &u, &v, &rho, &m, &p, &ax, &ay, &drho, &residual, &grad_cx, &grad_cy, &wall_ax, &wall_ay,
            &tu, &tv, &visc_ax, &visc_ay};
  }

  // Sizes every array for `fluid_count` fluid and `boundary_count` boundary
  // particles, zero-filled.
  void resize(int fluid_count, int boundary_count) {
    const int n = fluid_count + boundary_count;
    fluid = fluid_count;
    for (Eigen::ArrayXd* a : per_particle()) a->setZero(n);
    solid.setZero(boundary_count);
    wall_u.setZero(boundary_count);
    wall_v.setZero(boundary_count);
  }
};

}  // namespace sph
