#include "sph/exact.hpp"

#include <cmath>

namespace sph {

namespace {
constexpr int kMaxTerms = 200000;
}

double poiseuille_velocity(double y, double t, double F, double nu, double L) {
  // At rest at t = 0, where the series converges only as 1/k^3 (it would
  // take all kMaxTerms terms a point).
  if (t <= 0.0) return 0.0;
  const double steady = F / (2.0 * nu) * y * (L - y);
  const double scale = 4.0 * F * L * L / (nu * M_PI * M_PI * M_PI);
  double sum = 0.0;
  for (int n = 0; n < kMaxTerms; ++n) {
    const double k = 2.0 * n + 1.0;
    const double amp = std::exp(-k * k * M_PI * M_PI * nu * t / (L * L)) / (k * k * k);
    sum += scale * amp * std::sin(k * M_PI * y / L);
    if (amp < 1e-17) break;  // relative to the first term's amplitude
  }
  return steady - sum;
}

double couette_velocity(double y, double t, double V0, double nu, double L) {
  // The initial state: at rest but for the moving plate (the series
  // converges only as 1/n there).
  if (t <= 0.0) return y >= L ? V0 : 0.0;
  double sum = 0.0;
  for (int n = 1; n < kMaxTerms; ++n) {
    const double decay = std::exp(-n * n * M_PI * M_PI * nu * t / (L * L));
    const double amp = 2.0 * V0 / (n * M_PI);
    sum += amp * ((n % 2) ? -1.0 : 1.0) * std::sin(n * M_PI * y / L) * decay;
    if (amp * decay < 1e-17 * std::abs(V0)) break;
  }
  return V0 * y / L + sum;
}

}  // namespace sph
