// Initial particle lattices: rows at y = (j + 1/2) dy, particles at
// x = (i + 1/2) dx; hexagonal rows alternate a half-spacing shift in x so
// the pattern continues into walls and across periodic sides.
#pragma once

#include "sph/particles.hpp"

#include <utility>
#include <vector>

namespace sph {

struct RowLattice {
  double dx, dy;
  bool hexagonal;
  double x(int i, int j) const {
    const double shift = hexagonal && ((j % 2 + 2) % 2 == 1) ? 0.5 * dx : 0.0;
    return (i + 0.5) * dx + shift;
  }
  double y(int j) const { return (j + 0.5) * dy; }
};

// Particles at the fluid sites, then at the boundary sites, each of mass m
// at density rho0 and at rest.
inline void place_particles(Particles& P, const std::vector<std::pair<double, double>>& fluid,
                            const std::vector<std::pair<double, double>>& boundary, double m, double rho0) {
  P.resize(static_cast<int>(fluid.size()), static_cast<int>(boundary.size()));
  int k = 0;
  for (const auto* set : {&fluid, &boundary})
    for (const auto& [x, y] : *set) {
      P.x[k] = x;
      P.y[k] = y;
      ++k;
    }
  P.m.setConstant(m);
  P.rho.setConstant(rho0);
}

}  // namespace sph
