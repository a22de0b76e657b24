#include "sph/integrator.hpp"

#include "sph/parallel.hpp"

#include <algorithm>

namespace sph {

void ModifiedEuler::step(Particles& P, double dt, const Evaluate& evaluate) {
  const int nf = P.fluid, n = P.size();
  for (Eigen::ArrayXd* a : {&x0_, &y0_, &u0_, &v0_, &rho0_}) a->resize(n);  // no-op once sized
  double *x = P.x.data(), *y = P.y.data(), *u = P.u.data(), *v = P.v.data(), *rho = P.rho.data();
  const double *ax = P.ax.data(), *ay = P.ay.data(), *drho = P.drho.data(), *tu = P.tu.data(), *tv = P.tv.data();
  double *x0 = x0_.data(), *y0 = y0_.data(), *u0 = u0_.data(), *v0 = v0_.data(), *rho0 = rho0_.data();
  const bool transport = transport_, density = density_;
  // Predictor to the half step, from the state saved.
  const double half = 0.5 * dt;
  for_particle_blocks(nf, n, [&](int lo, int hi) {
    const int fluid_end = std::max(lo, std::min(hi, nf));
    for (int i = lo; i < hi; ++i) {
      x0[i] = x[i];
      y0[i] = y[i];
      u0[i] = u[i];
      v0[i] = v[i];
      rho0[i] = rho[i];
    }
    if (transport)
      for (int i = lo; i < hi; ++i) {
        x[i] += half * (u[i] + tu[i]);
        y[i] += half * (v[i] + tv[i]);
      }
    else
      for (int i = lo; i < hi; ++i) {
        x[i] += half * u[i];
        y[i] += half * v[i];
      }
    for (int i = lo; i < fluid_end; ++i) {
      u[i] += half * ax[i];
      v[i] += half * ay[i];
    }
    if (density)
      for (int i = lo; i < fluid_end; ++i) rho[i] += half * drho[i];
    box_.wrap(x + lo, y + lo, hi - lo);
  });
  evaluate(P);
  // Corrector from the saved state with midpoint rates.
  for_particle_blocks(nf, n, [&](int lo, int hi) {
    const int fluid_end = std::max(lo, std::min(hi, nf));
    if (transport)
      for (int i = lo; i < hi; ++i) {
        x[i] = x0[i] + dt * (u[i] + tu[i]);
        y[i] = y0[i] + dt * (v[i] + tv[i]);
      }
    else
      for (int i = lo; i < hi; ++i) {
        x[i] = x0[i] + dt * u[i];
        y[i] = y0[i] + dt * v[i];
      }
    for (int i = lo; i < fluid_end; ++i) {
      u[i] = u0[i] + dt * ax[i];
      v[i] = v0[i] + dt * ay[i];
    }
    if (density)
      for (int i = lo; i < fluid_end; ++i) rho[i] = rho0[i] + dt * drho[i];
    if (!shifting_) box_.wrap(x + lo, y + lo, hi - lo);
  });
  if (shifting_) {
    shifting_->apply(P, dt);
    for_particle_blocks(nf, n, [&](int lo, int hi) { box_.wrap(x + lo, y + lo, hi - lo); });
  }
  evaluate(P);
}

void Leapfrog::step(Particles& P, double dt, const Evaluate& evaluate) {
  const int nf = P.fluid, n = P.size();
  double *x = P.x.data(), *y = P.y.data(), *u = P.u.data(), *v = P.v.data(), *rho = P.rho.data();
  const double *ax = P.ax.data(), *ay = P.ay.data(), *drho = P.drho.data(), *tu = P.tu.data(), *tv = P.tv.data();
  const bool transport = transport_, density = density_;
  const double half = 0.5 * dt;
  for_particle_blocks(nf, n, [&](int lo, int hi) {
    for (int i = lo; i < hi; ++i) {  // drift
      x[i] += half * u[i];
      y[i] += half * v[i];
    }
    box_.wrap(x + lo, y + lo, hi - lo);
  });
  evaluate(P);
  for_particle_blocks(nf, n, [&](int lo, int hi) {
    const int fluid_end = std::max(lo, std::min(hi, nf));
    for (int i = lo; i < fluid_end; ++i) {  // kick
      u[i] += dt * ax[i];
      v[i] += dt * ay[i];
    }
    if (density)
      for (int i = lo; i < fluid_end; ++i) rho[i] += dt * drho[i];
    for (int i = lo; i < hi; ++i) {  // drift
      x[i] += half * u[i];
      y[i] += half * v[i];
    }
    if (transport)
      for (int i = lo; i < hi; ++i) {
        x[i] += dt * tu[i];
        y[i] += dt * tv[i];
      }
    if (!shifting_) box_.wrap(x + lo, y + lo, hi - lo);
  });
  if (shifting_) {
    shifting_->apply(P, dt);
    for_particle_blocks(nf, n, [&](int lo, int hi) { box_.wrap(x + lo, y + lo, hi - lo); });
  }
}

std::unique_ptr<Integrator> make_integrator(IntegratorKind kind, const Box& box, bool integrate_density,
                                            std::optional<ParticleShifting> shifting, bool transport_velocity) {
  if (kind == IntegratorKind::Leapfrog)
    return std::make_unique<Leapfrog>(box, integrate_density, shifting, transport_velocity);
  return std::make_unique<ModifiedEuler>(box, integrate_density, shifting, transport_velocity);
}

}  // namespace sph
