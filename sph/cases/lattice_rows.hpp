// Initial particle lattices: rows at y = (j + 1/2) dy, particles at
// x = (i + 1/2) dx; hexagonal rows alternate a half-spacing shift in x so
// the pattern continues into walls and across periodic sides.
#pragma once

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

}  // namespace sph
