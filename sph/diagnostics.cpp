#include "sph/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

Diagnostics compute_diagnostics(const Particles& P, double rho0) {
  Diagnostics d;
  const int nf = P.fluid;
  if (nf == 0) return d;
  d.rho_min = std::numeric_limits<double>::infinity();
  d.rho_max = -d.rho_min;
  double max_v2 = 0, residual_sum = 0;
  for (int a = 0; a < nf; ++a) {
    const double v2 = P.u[a] * P.u[a] + P.v[a] * P.v[a];
    if (!std::isfinite(v2) || !std::isfinite(P.rho[a])) d.finite = false;
    d.kinetic_energy += 0.5 * P.m[a] * v2;
    max_v2 = std::max(max_v2, v2);
    d.rho_min = std::min(d.rho_min, P.rho[a]);
    d.rho_max = std::max(d.rho_max, P.rho[a]);
    residual_sum += P.residual[a];
    d.residual_max = std::max(d.residual_max, P.residual[a]);
  }
  d.max_speed = std::sqrt(max_v2);
  d.max_density_variation = std::max(std::abs(d.rho_max - rho0), std::abs(d.rho_min - rho0)) / rho0;
  d.residual_mean = residual_sum / nf;
  if (!std::isfinite(d.max_density_variation)) d.finite = false;
  return d;
}

}  // namespace sph
