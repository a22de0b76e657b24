#include "sph/integrator.hpp"

namespace sph {

void ModifiedEuler::save(const Particles& P) {
  x0_ = P.x;  // Eigen reuses the storage once the size matches
  y0_ = P.y;
  u0_ = P.u;
  v0_ = P.v;
  rho0_ = P.rho;
}

void ModifiedEuler::wrap(Particles& P) const {
  for (int i = 0; i < P.size(); ++i) box_.wrap(P.x[i], P.y[i]);
}

void ModifiedEuler::step(Particles& P, double dt, const Evaluate& evaluate) {
  const int nf = P.fluid;
  save(P);
  // Predictor to the half step. Boundary particles have zero acceleration,
  // so the same expressions move them at their solid's velocity.
  const double half = 0.5 * dt;
  P.x += half * P.u;
  P.y += half * P.v;
  P.u.head(nf) += half * P.ax.head(nf);
  P.v.head(nf) += half * P.ay.head(nf);
  if (density_) P.rho.head(nf) += half * P.drho.head(nf);
  wrap(P);
  evaluate(P);
  // Corrector from the saved state with midpoint rates.
  P.x = x0_ + dt * P.u;
  P.y = y0_ + dt * P.v;
  P.u.head(nf) = u0_.head(nf) + dt * P.ax.head(nf);
  P.v.head(nf) = v0_.head(nf) + dt * P.ay.head(nf);
  if (density_) P.rho.head(nf) = rho0_.head(nf) + dt * P.drho.head(nf);
  wrap(P);
  evaluate(P);
}

}  // namespace sph
