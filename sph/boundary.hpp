// Solid boundaries: flat walls and cylinders. Boundary particles fill each
// solid to the kernel depth and enter the density and pressure sums; what
// velocity and pressure the fluid sees of them is the wall treatment's
// (sph/walls/: Morris, Adami).
#pragma once

#include "sph/domain.hpp"

#include <algorithm>
#include <cmath>

namespace sph {

struct Solid {
  enum class Shape { Plane, Circle };
  Shape shape = Shape::Plane;
  double px = 0, py = 0;  // plane: a point on it; circle: its centre [m]
  double nx = 0, ny = 1;  // plane: unit normal into the fluid [-]
  double radius = 0;      // circle radius [m]
  double vx = 0, vy = 0;  // solid velocity [m/s]

  // Normal distances of fluid particle a (at xa, ya) and of boundary particle
  // B = a - (dx, dy) to the tangent plane through the point of the solid
  // nearest to a; both positive on their own side.
  void morris_distances(const Box& box, double xa, double ya, double dx, double dy, double& da,
                        double& db) const {
    double ox = xa - px, oy = ya - py;  // solid reference point -> a
    box.min_image(ox, oy);
    double ux = nx, uy = ny;
    if (shape == Shape::Circle) {
      const double dist = std::sqrt(ox * ox + oy * oy);
      ux = ox / dist;
      uy = oy / dist;
      da = dist - radius;
    } else {
      da = ox * ux + oy * uy;
    }
    // B relative to the reference point is (ox - dx, oy - dy).
    const double along = (ox - dx) * ux + (oy - dy) * uy;
    db = (shape == Shape::Circle ? radius : 0.0) - along;
  }
};

}  // namespace sph
