#include "sph/cases/channel.hpp"

#include "sph/cases/lattice_rows.hpp"
#include "sph/kernel.hpp"

#include <cmath>

namespace sph {

CaseSetup build_channel(const Config& c, double wall_speed) {
  CaseSetup s;
  const double L = c.geometry.width;
  const int n = c.geometry.particles_across;
  const bool hex = c.geometry.lattice == LatticeKind::Hexagonal;
  s.dy = L / n;
  s.dx = hex ? s.dy * 2.0 / std::sqrt(3.0) : s.dy;
  s.h = c.sph.h_over_dx * s.dx;
  const double support = kernel_support_factor(c.sph.kernel) * s.h;

  // Periodic length: at least three cells of the neighbour grid.
  int nx = c.geometry.particles_along;
  const int nx_min = static_cast<int>(std::ceil(3.0 * support / s.dx)) + 1;
  if (nx == 0) nx = hex ? nx_min + (nx_min % 2) : nx_min;
  if (nx < nx_min)
    throw schema::KeyError("geometry.particles_along", std::to_string(nx) +
                      " is too short for the kernel support; expected >= " + std::to_string(nx_min));
  const int wall_rows = static_cast<int>(std::ceil(support / s.dy));
  const RowLattice lat{s.dx, s.dy, hex};

  const int fluid = nx * n, boundary = nx * 2 * wall_rows;
  Particles& P = s.particles;
  P.resize(fluid, boundary);
  const double mass = c.fluid.rho0 * s.dx * s.dy;
  int k = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < nx; ++i, ++k) {
      P.x[k] = lat.x(i, j);
      P.y[k] = lat.y(j);
    }
  for (int side = 0; side < 2; ++side)
    for (int r = 0; r < wall_rows; ++r) {
      const int j = side == 0 ? -1 - r : n + r;
      for (int i = 0; i < nx; ++i, ++k) {
        P.x[k] = lat.x(i, j);
        P.y[k] = lat.y(j);
        P.solid[k - fluid] = side;
        P.u[k] = side == 1 ? wall_speed : 0.0;
      }
    }
  P.m.setConstant(mass);
  P.rho.setConstant(c.fluid.rho0);

  Solid bottom, top;
  bottom.px = 0; bottom.py = 0; bottom.nx = 0; bottom.ny = 1;
  top.px = 0; top.py = L; top.nx = 0; top.ny = -1; top.vx = wall_speed;
  s.solids = {bottom, top};

  s.box.x0 = 0;
  s.box.x1 = nx * s.dx;
  s.box.periodic_x = true;
  s.box.periodic_y = false;
  s.box.y0 = -wall_rows * s.dy - 0.5 * s.dy;
  s.box.y1 = L + wall_rows * s.dy + 0.5 * s.dy;
  return s;
}

void summarise_channel(const History& history, Scalars& out) {
  out.emplace_back("flux_spread_last_third", spread_over_last_third(history, "mean_velocity"));
}

double channel_particles(const Config& c) {
  // The x period and the wall depth scale with the kernel support (at most
  // 3 h, sph/kernel.hpp); build_channel makes no more than this.
  const double across = c.geometry.particles_across;
  const double support_rows = std::ceil(3.0 * c.sph.h_over_dx * 2.0 / std::sqrt(3.0));
  const double along = std::max<double>(c.geometry.particles_along, 3.0 * support_rows + 2.0);
  return along * (across + 2.0 * support_rows);
}

void check_channel(const Config& c, const FailKey& fail) {
  if (c.geometry.spacing)
    fail("geometry.spacing", "only cylinder_lattice takes a spacing; channels use particles_across");
}

Measures measure_channel(const Config& c, const FieldView& f, double t,
                         const std::function<double(double, double)>& exact_u) {
  Measures m;
  m.profile = bin_profile(f.kind ? f.n : f.fluid, f.y, f.u, f.kind, 0.0, c.geometry.width,
                          c.geometry.particles_across);
  apply_exact(*m.profile, [&](double y) { return exact_u(y, t); });
  m.has_exact = true;
  double sum = 0;
  int count = 0;
  for (int i = 0; i < f.n; ++i)
    if (f.is_fluid(i)) sum += f.u[i], ++count;
  m.scalars = {{"mean_velocity", count ? sum / count : 0.0}};
  return m;
}

}  // namespace sph
