// Taylor-Green vortex (docs/physics.md sec. 17, eqs. (44)-(48); Taylor & Green 1937,
// docs/references.md): a periodic square box of side L, no walls, no body
// force. With k = 2 pi / L the exact decaying solution is
//   u = -U e^{bt} cos(k x) sin(k y),   v = U e^{bt} sin(k x) cos(k y),
//   p = -rho0 U^2 e^{2bt} (cos(2 k x) + cos(2 k y)) / 4,   b = -2 k^2 nu,
// i.e. b = -8 pi^2 / Re in units of L and U. Only the formulation and the
// particle disorder act on it, so it isolates the pressure-gradient question.
// Measures: the fastest particle against U e^{bt}, the L1 velocity and
// pressure errors, the u(y) profile on the line x = L/2, and over the run the
// decay rate of the fastest particle against b.
#include "sph/case.hpp"
#include "sph/cases/lattice_rows.hpp"
#include "sph/kernel.hpp"

#include <algorithm>
#include <cmath>
#include <random>

namespace sph {

namespace {

struct Vortex {
  double U, k, b, rho0;
  explicit Vortex(const Config& c)
      : U(c.initial.velocity), k(2.0 * M_PI / c.geometry.cell),
        b(-2.0 * k * k * c.fluid.nu), rho0(c.fluid.rho0) {}
  double decay(double t) const { return std::exp(b * t); }
  double u(double x, double y, double t) const { return -U * decay(t) * std::cos(k * x) * std::sin(k * y); }
  double v(double x, double y, double t) const { return U * decay(t) * std::sin(k * x) * std::cos(k * y); }
  double p(double x, double y, double t) const {
    return -0.25 * rho0 * U * U * decay(2.0 * t) * (std::cos(2.0 * k * x) + std::cos(2.0 * k * y));
  }
};

class TaylorGreen final : public Case {
 public:
  void check(const Config& c, const FailKey& fail) const override {
    if (c.geometry.spacing) fail("geometry.spacing", "only cylinder_lattice takes a spacing; taylor_green uses particles_across");
    if (c.initial.velocity == 0.0) fail("initial.velocity", "taylor_green needs a non-zero velocity amplitude");
    if (c.forcing.body_force != 0.0 || c.forcing.wall_velocity != 0.0)
      fail(c.forcing.body_force != 0.0 ? "forcing.body_force" : "forcing.wall_velocity",
           "taylor_green has no body force and no walls; its exact solution would not hold");
  }
  double velocity_scale(const Config& c) const override { return std::abs(c.initial.velocity); }
  double length_scale(const Config& c) const override { return c.geometry.cell; }
  double estimated_particles(const Config& c) const override {
    const double n = c.geometry.particles_across;
    return n * n;
  }

  CaseSetup build(const Config& c) const override {
    CaseSetup s;
    const double L = c.geometry.cell;
    const int n = c.geometry.particles_across;
    s.dx = s.dy = L / n;
    s.h = c.sph.h_over_dx * s.dx;
    const double support = kernel_support_factor(c.sph.kernel) * s.h;
    const int n_min = static_cast<int>(std::ceil(3.0 * support / s.dx)) + 1;
    if (n < n_min)
      throw schema::KeyError("geometry.particles_across", std::to_string(n) +
                             " is too few for the kernel support across the periodic box; expected >= " +
                             std::to_string(n_min));
    const RowLattice lat{s.dx, s.dy, false};
    const Vortex vortex(c);
    const double sound_speed = c.resolved_sound_speed();
    std::mt19937 random(static_cast<unsigned>(c.initial.seed));
    std::uniform_real_distribution<double> shift(-c.initial.perturbation * s.dx, c.initial.perturbation * s.dx);
    Particles& P = s.particles;
    P.resize(n * n, 0);
    for (int j = 0, k = 0; j < n; ++j)
      for (int i = 0; i < n; ++i, ++k) {
        double x = lat.x(i, j), y = lat.y(j);
        if (c.initial.perturbation > 0) {
          x += shift(random);
          y += shift(random);
        }
        s.box.wrap(x, y);
        P.x[k] = x;
        P.y[k] = y;
        P.u[k] = vortex.u(x, y, 0.0);
        P.v[k] = vortex.v(x, y, 0.0);
        // The exact pressure (45) through the density, rho = rho0 + p / c^2
        // (either equation of state), in the mass, so that summation gives
        // it back: no acoustic transient from a pressure the flow lacks.
        P.rho[k] = c.fluid.rho0 + vortex.p(x, y, 0.0) / (sound_speed * sound_speed);
        P.m[k] = P.rho[k] * s.dx * s.dy;
      }
    s.box.x0 = s.box.y0 = 0;
    s.box.x1 = s.box.y1 = L;
    s.box.periodic_x = s.box.periodic_y = true;
    return s;
  }

  // L1 errors over the fluid particles, each normalised by the exact field's
  // maximum: sum |v - v_exact| / (N U e^{bt}) for the velocity (the vector
  // difference), sum |p - <p> - p_exact| / (N rho0 U^2 e^{2bt} / 2) for the
  // pressure (the mean <p> removed: the EOS sets an arbitrary background).
  Measures measure(const Config& c, const FieldView& f, double t) const override {
    const Vortex vortex(c);
    const double L = c.geometry.cell;
    double fastest = 0, p_mean = 0;
    int count = 0;
    for (int i = 0; i < f.n; ++i)
      if (f.is_fluid(i)) {
        fastest = std::max(fastest, std::hypot(f.u[i], f.v[i]));
        p_mean += f.p[i];
        ++count;
      }
    p_mean /= std::max(count, 1);
    double l1_v = 0, l1_p = 0;
    for (int i = 0; i < f.n; ++i) {
      if (!f.is_fluid(i)) continue;
      const double x = f.x[i], y = f.y[i];
      l1_v += std::hypot(f.u[i] - vortex.u(x, y, t), f.v[i] - vortex.v(x, y, t));
      l1_p += std::abs(f.p[i] - p_mean - vortex.p(x, y, t));
    }
    // u(y) on the line x = L/2: particles within dx of it, binned by y; the
    // exact value of a bin is the mean of the exact u at its particles.
    const int bins = c.geometry.particles_across;
    const double dx = L / bins;
    Profile prof = bin_line_profile(f.n, f.fluid, f.x, f.y, f.u, f.kind, 0.5 * L, dx, 0.0, L, bins,
                                    [&](double x, double y) { return vortex.u(x, y, t); });
    Measures m;
    m.profile = std::move(prof);
    m.has_exact = true;
    const double speed = vortex.U * vortex.decay(t), n = std::max(count, 1);
    m.scalars = {{"max_speed", fastest},
                 {"max_speed_exact", std::abs(speed)},
                 {"l1_velocity", l1_v / (n * std::abs(speed))},
                 {"l1_pressure", l1_p / (n * 0.5 * c.fluid.rho0 * speed * speed)}};
    return m;
  }

  // The decay rate: the least-squares slope of ln(max_speed) against t over
  // every sample, against the exact b; decay_rate_error = |slope - b| / |b|.
  void summarise(const Config& c, const History& history, Scalars& out) const override {
    const std::vector<double> speed = history.series("max_speed");
    const std::vector<double>& t = history.times();
    double st = 0, sl = 0, stt = 0, stl = 0;
    int n = 0;
    for (size_t i = 0; i < speed.size(); ++i) {
      if (!(speed[i] > 0)) continue;
      const double l = std::log(speed[i]);
      st += t[i];
      sl += l;
      stt += t[i] * t[i];
      stl += t[i] * l;
      ++n;
    }
    const double b = Vortex(c).b, det = n * stt - st * st;
    const double slope = n >= 2 && det > 0 ? (n * stl - st * sl) / det : NAN;
    out.emplace_back("decay_rate", slope);
    out.emplace_back("decay_rate_exact", b);
    out.emplace_back("decay_rate_error", std::abs(slope - b) / std::abs(b));
  }
};

}  // namespace

const Case& taylor_green_case() {
  static const TaylorGreen instance;
  return instance;
}

}  // namespace sph
