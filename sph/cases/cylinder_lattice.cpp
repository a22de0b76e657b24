// Flow through a periodic square array of cylinders (Morris, Fox & Zhu 1997
// sec. 3.3; docs/physics.md eqs. (39)-(43)): a square cell of side L, periodic
// in x and y, a cylinder of radius a at its centre, the fluid driven by the
// body force F along x. No exact solution; it measures the flux, the drag and
// the permeability (sph/lattice_flow.hpp).
#include "sph/case.hpp"
#include "sph/cases/lattice_rows.hpp"
#include "sph/kernel.hpp"
#include "sph/lattice_flow.hpp"

#include <cmath>
#include <utility>
#include <vector>

namespace sph {

namespace {

class CylinderLattice final : public Case {
 public:
  void check(const Config& c, const FailKey& fail) const override {
    if (2.0 * c.geometry.radius >= c.geometry.cell)
      fail("geometry.radius", "the cylinder (diameter " + std::to_string(2 * c.geometry.radius) +
                                  " m) does not fit its cell of side " + std::to_string(c.geometry.cell) + " m");
    if (c.geometry.spacing) {
      const double n = c.geometry.cell / *c.geometry.spacing;
      if (std::abs(n - std::round(n)) > 1e-6 * n || std::round(n) < 4)
        fail("geometry.spacing", "expected a whole fraction (>= 4 per side) of geometry.cell = " +
                                     std::to_string(c.geometry.cell) + " m");
    }
    if (c.forcing.body_force == 0.0) fail("forcing.body_force", "cylinder_lattice needs a non-zero body force");
  }
  // Poiseuille peak through the gap between neighbouring cylinders.
  double velocity_scale(const Config& c) const override {
    const double gap = c.geometry.cell - 2.0 * c.geometry.radius;
    return std::abs(c.forcing.body_force) * gap * gap / (8.0 * c.fluid.nu);
  }
  double length_scale(const Config& c) const override { return c.geometry.radius; }
  double estimated_particles(const Config& c) const override {
    const double across = c.geometry.spacing ? c.geometry.cell / *c.geometry.spacing : c.geometry.particles_across;
    return across * across;
  }
  CaseSetup build(const Config& c) const override;
  // Flux, drag and permeability need the masses and the wall forces, which
  // only the solver holds; a snapshot (the monitor) gets them from the
  // solver's lattice_flow_t instead.
  Measures measure(const Config& c, const FieldView& f, double) const override {
    Measures m;
    if (!f.m || !f.wall_ax) return m;
    const LatticeFlow l = lattice_flow(f, c);
    // Sangani & Acrivos's flux at this solid fraction: U_s = F L^2 / (nu K).
    const double L = c.geometry.cell, a = c.geometry.radius;
    const double k_sa = sangani_acrivos_drag(M_PI * a * a / (L * L));
    m.scalars = {{"superficial_velocity", l.superficial_velocity},
                 {"mean_fluid_velocity", l.mean_fluid_velocity},
                 {"drag_per_length", l.drag_per_length},
                 {"body_force_per_length", l.body_force_per_length},
                 {"permeability", l.permeability},
                 {"drag_coefficient_K", l.drag_coefficient},
                 {"drag_coefficient_pair_force", l.drag_coefficient_pair_force},
                 {"drag_coefficient_sangani_acrivos", k_sa},
                 {"superficial_velocity_sangani_acrivos", c.forcing.body_force * L * L / (c.fluid.nu * k_sa)}};
    return m;
  }
  // The flux's relative change over the last tenth of the run (43), and its
  // spread over the last third (43).
  void summarise(const Config&, const History& history, Scalars& out) const override {
    out.emplace_back("steady_state_change",
                     SteadyStateIndicator::of(history.times(), history.series("superficial_velocity")));
    out.emplace_back("flux_spread_last_third", spread_over_last_third(history, "superficial_velocity"));
  }
};

// Lattice sites outside the cylinder are fluid; sites inside it and within
// the kernel support of its surface are boundary particles.
CaseSetup CylinderLattice::build(const Config& c) const {
  CaseSetup s;
  const double L = c.geometry.cell, a = c.geometry.radius;
  const int n = c.geometry.particles_across;
  const bool hex = c.geometry.lattice == LatticeKind::Hexagonal;
  s.dx = L / n;
  // Hexagonal rows need an even count that fits the periodic side in y.
  const int rows = hex ? 2 * static_cast<int>(std::lround(n / std::sqrt(3.0))) : n;
  s.dy = L / rows;
  s.h = c.sph.h_over_dx * s.dx;
  const double support = kernel_support_factor(c.sph.kernel) * s.h;
  if (support >= a)
    throw schema::KeyError("geometry.radius", "the cylinder (a = " + std::to_string(a) +
                      " m) must be larger than the kernel support (" + std::to_string(support) +
                      " m) to hold its boundary particles");
  const RowLattice lat{s.dx, s.dy, hex};
  const double cx = 0.5 * L, cy = 0.5 * L;
  std::vector<std::pair<double, double>> fluid, boundary;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = lat.x(i, j), y = lat.y(j);
      const double r = std::hypot(x - cx, y - cy);
      if (r >= a) fluid.emplace_back(x, y);
      else if (r >= a - support) boundary.emplace_back(x, y);
    }
  place_particles(s.particles, fluid, boundary, c.fluid.rho0 * s.dx * s.dy, c.fluid.rho0);
  Solid cylinder;
  cylinder.shape = Solid::Shape::Circle;
  cylinder.px = cx;
  cylinder.py = cy;
  cylinder.radius = a;
  s.solids = {cylinder};
  s.box.x0 = s.box.y0 = 0;
  s.box.x1 = s.box.y1 = L;
  s.box.periodic_x = s.box.periodic_y = true;
  return s;
}

}  // namespace

const Case& cylinder_lattice_case() {
  static const CylinderLattice instance;
  return instance;
}

}  // namespace sph
