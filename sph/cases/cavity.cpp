// Lid-driven cavity (docs/physics.md sec. 18, eqs. (49)-(50)): a square box of side L with
// no-slip walls on all four sides, the lid y = L sliding at V0 along x, the
// fluid at rest at t = 0; Re = V0 L / nu. No exact solution: at Re = 100 it
// compares the centreline velocities with Ghia, Ghia & Shin (1982)
// (sph/cases/ghia_1982.hpp, docs/references.md [GGS82]).
//
// The wall particles fill a frame of the kernel depth around the box; those
// above the lid (corners included) belong to the lid. All of them stay put:
// the lid is a belt, its surface fixed while its material moves, so V0 enters
// through the wall treatment (sph/walls/) only.
#include "sph/case.hpp"
#include "sph/cases/ghia_1982.hpp"
#include "sph/cases/lattice_rows.hpp"
#include "sph/kernel.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace sph {

namespace {

enum Side { Lid = 0, Bottom = 1, Left = 2, Right = 3 };

// Shepard interpolation of u and v at (X, Y) from the fluid particles:
// sum_b q_b W(r - r_b) / sum_b W(r - r_b).
template <class Kernel>
std::pair<double, double> interpolate(const Kernel& k, const FieldView& f, double X, double Y) {
  double sw = 0, su = 0, sv = 0;
  for (int i = 0; i < f.n; ++i) {
    if (!f.is_fluid(i)) continue;
    const double r = std::hypot(f.x[i] - X, f.y[i] - Y);
    if (r >= k.support) continue;
    const double w = k.w(r);
    sw += w;
    su += w * f.u[i];
    sv += w * f.v[i];
  }
  if (!(sw > 0)) return {NAN, NAN};
  return {su / sw, sv / sw};
}

class Cavity final : public Case {
 public:
  void check(const Config& c, const FailKey& fail) const override {
    if (c.geometry.spacing) fail("geometry.spacing", "only cylinder_lattice takes a spacing; cavity uses particles_across");
    if (c.forcing.wall_velocity == 0.0) fail("forcing.wall_velocity", "cavity needs a non-zero lid velocity");
  }
  double velocity_scale(const Config& c) const override { return std::abs(c.forcing.wall_velocity); }
  double length_scale(const Config& c) const override { return c.geometry.cell; }
  double estimated_particles(const Config& c) const override {
    const double n = c.geometry.particles_across, wall = std::ceil(3.0 * c.sph.h_over_dx);
    return (n + 2 * wall) * (n + 2 * wall);
  }

  CaseSetup build(const Config& c) const override {
    CaseSetup s;
    const double L = c.geometry.cell;
    const int n = c.geometry.particles_across;
    s.dx = s.dy = L / n;
    s.h = c.sph.h_over_dx * s.dx;
    const int wall = static_cast<int>(std::ceil(kernel_support_factor(c.sph.kernel) * s.h / s.dx));
    const RowLattice lat{s.dx, s.dy, false};
    std::vector<std::pair<int, int>> boundary;
    for (int j = -wall; j < n + wall; ++j)
      for (int i = -wall; i < n + wall; ++i)
        if (i < 0 || i >= n || j < 0 || j >= n) boundary.emplace_back(i, j);
    Particles& P = s.particles;
    P.resize(n * n, static_cast<int>(boundary.size()));
    for (int j = 0, k = 0; j < n; ++j)
      for (int i = 0; i < n; ++i, ++k) {
        P.x[k] = lat.x(i, j);
        P.y[k] = lat.y(j);
      }
    for (size_t b = 0; b < boundary.size(); ++b) {
      const auto [i, j] = boundary[b];
      const int k = n * n + static_cast<int>(b);
      P.x[k] = lat.x(i, j);
      P.y[k] = lat.y(j);
      P.solid[static_cast<int>(b)] = j >= n ? Lid : j < 0 ? Bottom : i < 0 ? Left : Right;
    }
    P.m.setConstant(c.fluid.rho0 * s.dx * s.dy);
    P.rho.setConstant(c.fluid.rho0);
    Solid lid, bottom, left, right;
    lid.px = 0; lid.py = L; lid.nx = 0; lid.ny = -1; lid.vx = c.forcing.wall_velocity;
    bottom.px = 0; bottom.py = 0; bottom.nx = 0; bottom.ny = 1;
    left.px = 0; left.py = 0; left.nx = 1; left.ny = 0;
    right.px = L; right.py = 0; right.nx = -1; right.ny = 0;
    s.solids = {lid, bottom, left, right};
    const double frame = (wall + 0.5) * s.dx;
    s.box.x0 = s.box.y0 = -frame;
    s.box.x1 = s.box.y1 = L + frame;
    s.box.periodic_x = s.box.periodic_y = false;
    return s;
  }

  // The u(y) profile on x = L/2 (particles within dx of it, binned by y) and
  // the velocity at the centre; at Re = 100 also the largest deviation from
  // Ghia's interior points, Shepard-interpolated at each:
  //   ghia_u_max_error = max_k |u(L/2, y_k) - u_k| / V0, likewise v on y = L/2.
  Measures measure(const Config& c, const FieldView& f, double) const override {
    const double L = c.geometry.cell, V0 = c.forcing.wall_velocity;
    const int bins = c.geometry.particles_across;
    const double dx = L / bins;
    const bool ghia = std::abs(V0 * L / c.fluid.nu - ghia_1982::kReynolds) < 1e-6 * ghia_1982::kReynolds;
    Measures m;
    Profile prof = bin_line_profile(f.n, f.fluid, f.x, f.y, f.u, f.kind, 0.5 * L, dx, 0.0, L, bins);
    if (ghia)
      for (int b = 0; b < bins; ++b) prof.u_exact[b] = V0 * ghia_1982::interpolate(ghia_1982::kU, prof.y[b] / L);
    m.profile = std::move(prof);
    m.has_exact = ghia;
    const double h = dx;  // the interpolation (49) smooths over h = dx, whatever the run's h
    auto at = [&](double X, double Y) {
      return c.sph.kernel == KernelKind::WendlandC2 ? interpolate(WendlandC2(h), f, X, Y)
                                                     : interpolate(QuinticSpline(h), f, X, Y);
    };
    const auto centre = at(0.5 * L, 0.5 * L);
    m.scalars = {{"u_centre", centre.first}, {"v_centre", centre.second}};
    if (ghia) {
      double eu = 0, ev = 0;
      for (const auto& p : ghia_1982::kU)
        if (p.position > 0 && p.position < 1) eu = std::max(eu, std::abs(at(0.5 * L, p.position * L).first / V0 - p.velocity));
      for (const auto& p : ghia_1982::kV)
        if (p.position > 0 && p.position < 1) ev = std::max(ev, std::abs(at(p.position * L, 0.5 * L).second / V0 - p.velocity));
      m.scalars.emplace_back("ghia_u_max_error", eu);
      m.scalars.emplace_back("ghia_v_max_error", ev);
    }
    return m;
  }

  // Steadiness: the spread (max - min) of the centre velocity u over the
  // last third of the run, over the lid speed (the centre u is near zero
  // at low Re, so not over its own mean as spread_over_last_third is).
  void summarise(const Config& c, const History& history, Scalars& out) const override {
    const std::vector<double> u = history.series("u_centre");
    const std::vector<double>& t = history.times();
    double lo = INFINITY, hi = -INFINITY;
    for (size_t i = 0; i < u.size(); ++i)
      if (t[i] >= 2.0 / 3.0 * t.back()) {
        lo = std::min(lo, u[i]);
        hi = std::max(hi, u[i]);
      }
    out.emplace_back("u_centre_spread_last_third", u.empty() ? NAN : (hi - lo) / std::abs(c.forcing.wall_velocity));
  }
};

}  // namespace

const Case& cavity_case() {
  static const Cavity instance;
  return instance;
}

}  // namespace sph
