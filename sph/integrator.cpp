#include "sph/integrator.hpp"

namespace sph {

namespace {
// Moves positions back into the box along periodic directions.
void wrap(const Box& box, Particles& P) { box.wrap(P.x.data(), P.y.data(), P.size()); }
}  // namespace

void ModifiedEuler::save(const Particles& P) {
  x0_ = P.x;  // Eigen reuses the storage once the size matches
  y0_ = P.y;
  u0_ = P.u;
  v0_ = P.v;
  rho0_ = P.rho;
}

void ModifiedEuler::step(Particles& P, double dt, const Evaluate& evaluate) {
  const int nf = P.fluid;
  save(P);
  // Predictor to the half step.
  const double half = 0.5 * dt;
  if (transport_) {
    P.x += half * (P.u + P.tu);
    P.y += half * (P.v + P.tv);
  } else {
    P.x += half * P.u;
    P.y += half * P.v;
  }
  P.u.head(nf) += half * P.ax.head(nf);
  P.v.head(nf) += half * P.ay.head(nf);
  if (density_) P.rho.head(nf) += half * P.drho.head(nf);
  wrap(box_, P);
  evaluate(P);
  // Corrector from the saved state with midpoint rates.
  if (transport_) {
    P.x = x0_ + dt * (P.u + P.tu);
    P.y = y0_ + dt * (P.v + P.tv);
  } else {
    P.x = x0_ + dt * P.u;
    P.y = y0_ + dt * P.v;
  }
  P.u.head(nf) = u0_.head(nf) + dt * P.ax.head(nf);
  P.v.head(nf) = v0_.head(nf) + dt * P.ay.head(nf);
  if (density_) P.rho.head(nf) = rho0_.head(nf) + dt * P.drho.head(nf);
  if (shifting_) shifting_->apply(P, dt);
  wrap(box_, P);
  evaluate(P);
}

void Leapfrog::step(Particles& P, double dt, const Evaluate& evaluate) {
  const int nf = P.fluid;
  const double half = 0.5 * dt;
  P.x += half * P.u;  // drift
  P.y += half * P.v;
  wrap(box_, P);
  evaluate(P);
  P.u.head(nf) += dt * P.ax.head(nf);  // kick
  P.v.head(nf) += dt * P.ay.head(nf);
  if (density_) P.rho.head(nf) += dt * P.drho.head(nf);
  P.x += half * P.u;  // drift
  P.y += half * P.v;
  if (transport_) {
    P.x += dt * P.tu;
    P.y += dt * P.tv;
  }
  if (shifting_) shifting_->apply(P, dt);
  wrap(box_, P);
}

std::unique_ptr<Integrator> make_integrator(IntegratorKind kind, const Box& box, bool integrate_density,
                                            std::optional<ParticleShifting> shifting, bool transport_velocity) {
  if (kind == IntegratorKind::Leapfrog)
    return std::make_unique<Leapfrog>(box, integrate_density, shifting, transport_velocity);
  return std::make_unique<ModifiedEuler>(box, integrate_density, shifting, transport_velocity);
}

}  // namespace sph
