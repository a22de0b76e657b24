// The implicit viscous step (sph/implicit_viscosity.hpp, docs/physics.md
// sec. 22): linear momentum on a periodic perturbed field, the decay of a
// shear wave at the backward-Euler rate, the solution against the
// explicit viscous term, the steady channel profile and the time step, and
// a solve that cannot converge.
#include "sph/implicit_viscosity.hpp"
#include "sph/kernel.hpp"
#include "sph/walls/adami_quadratic_wall.hpp"
#include "sph/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace {

sph::Config load(const std::string& name, std::vector<std::string> overrides) {
  return sph::Config::load(std::string(SPHLCM_SOURCE_DIR) + "/config/" + name + ".yaml", overrides);
}

// A built periodic case, an evaluator with (explicit) or without the
// viscous term, and its grid.
struct Field {
  sph::Config config;
  sph::CaseSetup setup;
  std::unique_ptr<sph::ForceEvaluator> inviscid, viscous;
  std::unique_ptr<sph::NeighborGrid> grid;
  sph::Particles& P() { return setup.particles; }
  // The explicit viscous term (19) at the particles' state.
  void viscous_acceleration(sph::Particles& Q, Eigen::ArrayXd& ax, Eigen::ArrayXd& ay) {
    viscous->evaluate(Q, *grid);
    ax = Q.ax;
    ay = Q.ay;
    inviscid->evaluate(Q, *grid);  // leaves the evaluator state of the implicit step
    ax -= Q.ax;
    ay -= Q.ay;
  }
  double explicit_limit() const { return 0.125 * setup.h * setup.h / config.fluid.nu; }
};

Field field(sph::Config config) {
  Field f{std::move(config), {}, nullptr, nullptr, nullptr};
  f.setup = sph::build_case(f.config);
  sph::ForceParams prm;
  prm.h = f.setup.h;
  prm.nu = f.config.fluid.nu;
  prm.rho0 = f.config.fluid.rho0;
  prm.viscosity_eta = f.config.sph.viscosity_eta;
  prm.eos = sph::Eos{sph::EosKind::Relative, 100.0, prm.rho0, 0.0};
  prm.explicit_viscosity = false;
  f.inviscid = sph::make_force_evaluator(f.config.sph, prm, f.setup.box, f.setup.solids);
  prm.explicit_viscosity = true;
  f.viscous = sph::make_force_evaluator(f.config.sph, prm, f.setup.box, f.setup.solids);
  f.grid = std::make_unique<sph::NeighborGrid>(f.setup.box, f.inviscid->support());
  return f;
}

Field periodic_field(double perturbation) {
  return field(load("taylor_green", {"geometry.particles_across=20", "sph.regularisation=none",
                                     "initial.perturbation=" + std::to_string(perturbation)}));
}

void add_noise(sph::Particles& P, double amplitude) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> d(-amplitude, amplitude);
  for (int a = 0; a < P.fluid; ++a) {
    P.u[a] += d(rng);
    P.v[a] += d(rng);
  }
}

// The largest rate |VI v| / |v| of the explicit term (19), by power
// iteration from the field's velocities.
double largest_rate(Field& f) {
  const int n = f.P().fluid;
  sph::Particles probe = f.P();
  Eigen::ArrayXd ax, ay;
  double lambda_max = 0;
  for (int i = 0; i < 30; ++i) {
    f.viscous_acceleration(probe, ax, ay);
    const double norm = std::sqrt(probe.u.head(n).square().sum() + probe.v.head(n).square().sum());
    lambda_max = std::sqrt(ax.head(n).square().sum() + ay.head(n).square().sum()) / norm;
    probe.u.head(n) = ax.head(n) / (lambda_max * norm);
    probe.v.head(n) = ay.head(n) / (lambda_max * norm);
  }
  return lambda_max;
}

// Fluid-fluid pairs carry equal and opposite terms in (66): the momentum
// sum m v is kept to round-off, at a loose and at a tight tolerance.
TEST(ImplicitViscosity, KeepsLinearMomentumOnAPeriodicPerturbedField) {
  Field f = periodic_field(0.2);
  add_noise(f.P(), 0.5);
  f.inviscid->evaluate(f.P(), *f.grid);
  f.inviscid->lag_walls(f.P(), *f.grid);  // no walls here: sizes its arrays
  const double dt = 50 * f.explicit_limit();
  for (const double tolerance : {1e-2, 1e-10}) {
    sph::Particles Q = f.P();
    const sph::ViscousSolve s = f.inviscid->viscous_step(Q, *f.grid, dt, 1.0, tolerance, 500);
    EXPECT_TRUE(s.converged);
    EXPECT_GT(s.iterations, 0);
    const int n = Q.fluid;
    const double scale = (Q.m.head(n) * f.P().u.head(n).abs()).sum();
    EXPECT_LT(std::abs((Q.m.head(n) * (Q.u.head(n) - f.P().u.head(n))).sum()), 1e-14 * scale) << tolerance;
    EXPECT_LT(std::abs((Q.m.head(n) * (Q.v.head(n) - f.P().v.head(n))).sum()), 1e-14 * scale) << tolerance;
    // It did damp the noise: not a trivial pass.
    EXPECT_GT((Q.u.head(n) - f.P().u.head(n)).abs().maxCoeff(), 0.1);
  }
}

// u = U sin(2 pi y / L) on a perfect periodic lattice is an eigenvector of
// the discrete operator (19) (the lattice is symmetric under y -> -y about
// every particle): VI = lambda u. Backward Euler then multiplies it by
// 1 / (1 - dt lambda) a step, to the CG tolerance. lambda = -nu k^2 (1 + eps),
// eps the discretisation error; since ln(1 + z) is concave and vanishes at 0,
// the decay rate per step ln(1 - dt lambda) lies within |eps| of the
// continuum backward-Euler rate ln(1 + dt nu k^2), relatively.
TEST(ImplicitViscosity, ShearWaveDecaysAtTheBackwardEulerRate) {
  Field f = periodic_field(0.0);
  sph::Particles& P = f.P();
  const double L = f.setup.box.ly(), k = 2 * M_PI / L, nu = f.config.fluid.nu;
  P.m.setConstant(f.config.fluid.rho0 * f.setup.dx * f.setup.dy);  // equal volumes: uniform density
  const Eigen::ArrayXd mode = (k * (P.y - f.setup.box.y0)).sin();
  P.u = mode;
  P.v.setZero();
  Eigen::ArrayXd ax, ay;
  f.viscous_acceleration(P, ax, ay);
  const int n = P.fluid;
  const double lambda = (ax.head(n) * mode.head(n)).sum() / mode.head(n).square().sum();
  const double eps = std::abs(lambda / (-nu * k * k) - 1);
  EXPECT_LT(eps, 0.05);  // the SPH Laplacian at 20 across, h = 1.5 dx
  EXPECT_LT((ax.head(n) - lambda * mode.head(n)).abs().maxCoeff(), 1e-9 * std::abs(lambda));  // an eigenvector

  f.inviscid->lag_walls(P, *f.grid);
  const double dt = 20 * f.explicit_limit();  // 20 times the explicit limit
  const int steps = 10;
  for (int i = 0; i < steps; ++i) {
    const sph::ViscousSolve s = f.inviscid->viscous_step(P, *f.grid, dt, 1.0, 1e-12, 500);
    ASSERT_TRUE(s.converged);
  }
  const double amplitude = (P.u.head(n) * mode.head(n)).sum() / mode.head(n).square().sum();
  EXPECT_NEAR(amplitude * std::pow(1 - dt * lambda, steps), 1.0, 1e-9);
  EXPECT_LT((P.u.head(n) - amplitude * mode.head(n)).abs().maxCoeff(), 1e-9);
  EXPECT_LT(P.v.head(n).abs().maxCoeff(), 1e-12);
  const double rate = -std::log(amplitude) / steps, continuum = std::log1p(dt * nu * k * k);
  EXPECT_LT(std::abs(rate / continuum - 1), eps + 1e-9);
  EXPECT_GT(dt * nu * k * k, 0.3);  // a step long enough for the rate to differ from exp(-nu k^2 dt)'s
}

// The returned velocities solve (62) with the explicit term (19) evaluated
// at them: v - dt VI(v) = v*. They are (66) at the CG solution x, off by
// M^-1 r from x, so m (v - dt VI(v) - v*) = -dt m VI(M^-1 r): at most
// (1 + dt lambda_max) tol |b| with lambda_max the operator's largest
// magnitude, estimated here by power iteration (doubled for its
// underestimate).
TEST(ImplicitViscosity, ReturnsVelocitiesThatSolveTheBackwardEulerStep) {
  Field f = periodic_field(0.2);
  add_noise(f.P(), 0.5);
  const int n = f.P().fluid;
  Eigen::ArrayXd ax, ay;
  const double lambda_max = largest_rate(f);
  const double dt = 50 * f.explicit_limit();
  for (const double tolerance : {1e-4, 1e-10}) {
    sph::Particles Q = f.P();
    f.inviscid->evaluate(Q, *f.grid);
    f.inviscid->lag_walls(Q, *f.grid);
    const sph::ViscousSolve s = f.inviscid->viscous_step(Q, *f.grid, dt, 1.0, tolerance, 500);
    ASSERT_TRUE(s.converged);
    EXPECT_LE(s.residual, tolerance);
    f.viscous_acceleration(Q, ax, ay);
    const Eigen::ArrayXd m = Q.m.head(n);
    const Eigen::ArrayXd ru = m * (Q.u.head(n) - dt * ax.head(n) - f.P().u.head(n));
    const Eigen::ArrayXd rv = m * (Q.v.head(n) - dt * ay.head(n) - f.P().v.head(n));
    const double b = std::sqrt((m * f.P().u.head(n)).square().sum() + (m * f.P().v.head(n)).square().sum());
    const double residual = std::sqrt(ru.square().sum() + rv.square().sum()) / b;
    EXPECT_LE(residual, tolerance * (1 + 2 * dt * lambda_max) + 1e-13) << tolerance;
    if (tolerance == 1e-4) {
      EXPECT_GT(residual, 1e-12);  // not solved by accident to round-off
    }
  }
}

// The quadratic wall's fit as weights (85) gives its update()'s velocity to
// round-off, on a random field; the weights of a boundary row sum to -1.34
// (first row) down to -15.0 (third row) on the channel's lattice (h = 1.5
// dx; Adami's mirror (24): -1), which is why the fit, lagged a step of the
// implicit dt, did not settle (docs/physics.md sec. 24).
TEST(ImplicitViscosity, QuadraticWallsWeightsGiveItsFit) {
  Field f = field(load("poiseuille", {"geometry.particles_across=16"}));
  sph::Particles& P = f.P();
  add_noise(P, 1e-5);
  f.viscous->evaluate(P, *f.grid);  // the walls' update(): P.wall_u, P.wall_v
  const sph::QuinticSpline kernel(f.setup.h);
  sph::ForceParams prm;
  const sph::PeriodicImage image(f.setup.box);
  const sph::WallContext<sph::QuinticSpline> ctx{kernel, prm, f.setup.box, image, f.setup.solids};
  std::vector<double> c;
  double lowest = 0, highest = -1e9, worst = 0;
  for (int w = P.fluid; w < P.size(); ++w) {
    const sph::NeighborGrid::Row row = f.grid->row(w);
    c.assign(row.end - row.begin, 0.0);
    double bu, bv;
    sph::AdamiQuadraticWall::fit_weights(ctx, P, *f.grid, w, c.data(), bu, bv);
    double su = bu, sv = bv, sum = 0;
    for (size_t k = 0; k < c.size(); ++k) {
      su += c[k] * P.u[row.begin[k]];
      sv += c[k] * P.v[row.begin[k]];
      sum += c[k];
    }
    worst = std::max({worst, std::abs(su - P.wall_u[w - P.fluid]), std::abs(sv - P.wall_v[w - P.fluid])});
    if (!c.empty()) {
      lowest = std::min(lowest, sum);
      highest = std::max(highest, sum);
    }
  }
  EXPECT_LT(worst, 1e-15);  // the velocities are 1e-5: 1e-10 relative
  EXPECT_NEAR(lowest, -15.0, 0.05);
  EXPECT_NEAR(highest, -1.344, 0.005);
}

// Between the quadratic walls the boundary velocities are the fit (85) of
// the unknowns themselves: the solution solves the backward-Euler step (62)
// with the explicit term (19) and the walls' update() at the new velocities
// (the fit of v^{n+1}, not of v^n), to the tolerance, for a field far from
// the steady profile (random on top of a shear) and dt 50 times the
// explicit limit.
TEST(ImplicitViscosity, SolvesTheBackwardEulerStepWithTheQuadraticWallsFitOfTheNewVelocities) {
  Field f = field(load("poiseuille", {"geometry.particles_across=16"}));
  ASSERT_EQ(f.config.sph.wall, sph::WallKind::AdamiQuadratic);
  sph::Particles& P0 = f.P();
  const int n = P0.fluid;
  for (int a = 0; a < n; ++a) P0.u[a] = 1e-5 * P0.y[a] / f.config.geometry.width;
  add_noise(P0, 2e-6);
  const double dt = 50 * f.explicit_limit(), lambda_max = largest_rate(f);
  auto residual_of = [&](sph::Particles& Q) {  // |m (v - dt VI(v) - v*)| / |m v*|
    Eigen::ArrayXd ax, ay;
    f.viscous_acceleration(Q, ax, ay);
    const Eigen::ArrayXd m = Q.m.head(n);
    const Eigen::ArrayXd ru = m * (Q.u.head(n) - dt * ax.head(n) - P0.u.head(n));
    const Eigen::ArrayXd rv = m * (Q.v.head(n) - dt * ay.head(n) - P0.v.head(n));
    const double b = std::sqrt((m * P0.u.head(n)).square().sum() + (m * P0.v.head(n)).square().sum());
    return std::sqrt(ru.square().sum() + rv.square().sum()) / b;
  };
  for (const double tolerance : {1e-4, 1e-10}) {
    sph::Particles Q = P0;
    f.inviscid->evaluate(Q, *f.grid);
    f.inviscid->lag_walls(Q, *f.grid);
    const sph::ViscousSolve s = f.inviscid->viscous_step(Q, *f.grid, dt, 1.0, tolerance, 500);
    ASSERT_TRUE(s.converged) << tolerance;
    EXPECT_LE(s.residual, tolerance);
    EXPECT_GT(s.iterations, 1);
    // (66) returns v^{n+1} = x + (b - A x) / m: off the exact solution by up
    // to (1 + 2 dt lambda_max) times the solver's bound, as above.
    EXPECT_LE(residual_of(Q), tolerance * (1 + 2 * dt * lambda_max) + 1e-13) << tolerance;
    if (tolerance == 1e-4) {
      EXPECT_GT(residual_of(Q), 1e-12);  // not solved by accident
    }
  }
}

// Adami walls unless overridden: the channels' shipped wall is the
// quadratic one (every wall is tested below).
sph::Simulation poiseuille(std::vector<std::string> overrides) {
  overrides.insert(overrides.begin(), "sph.wall=adami");
  overrides.push_back("geometry.particles_across=20");
  return sph::Simulation(load("poiseuille", overrides));
}

TEST(ImplicitViscosity, TimeStepLosesTheViscousLimit) {
  const sph::Simulation ex = poiseuille({}), im = poiseuille({"time.viscous=implicit"});
  const double h = ex.setup().h, c = ex.sound_speed();
  EXPECT_DOUBLE_EQ(ex.next_dt(), 0.125 * h * h / ex.config().fluid.nu);
  EXPECT_DOUBLE_EQ(im.next_dt(), 0.25 * h / c);  // the body-force limit is larger here
  EXPECT_GT(im.next_dt(), 8 * ex.next_dt());
  // A fixed dt between the two limits is refused only with the explicit term.
  EXPECT_THROW(poiseuille({"time.dt=1e-3"}), schema::KeyError);
  EXPECT_NO_THROW(poiseuille({"time.dt=1e-3", "time.viscous=implicit"}));
}

TEST(ImplicitViscosity, ASolveThatDoesNotConvergeStopsTheRunNamingTheKeys) {
  sph::Simulation sim = poiseuille({"time.viscous=implicit", "time.viscous_tolerance=1e-14",
                                    "time.viscous_max_iterations=1"});
  try {
    sim.advance();
    FAIL() << "converged in one iteration";
  } catch (const sph::ViscousSolveError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("time.viscous_tolerance"), std::string::npos) << what;
    EXPECT_NE(what.find("time.viscous_max_iterations"), std::string::npos) << what;
  }
}

// Every wall treatment reaches the explicit run's steady profile (1 s, 10
// decay times) in 8.4 times fewer steps at 20 across (the ratio of the
// acoustic to the viscous limit, 2 nu / (h c)).
TEST(ImplicitViscosity, PoiseuilleReachesTheExplicitSteadyProfile) {
  for (const char* wall : {"sph.wall=adami", "sph.wall=morris", "sph.wall=adami_quadratic"}) {
    sph::Simulation ex = poiseuille({wall, "time.t_end=1.0"}),
                    im = poiseuille({wall, "time.t_end=1.0", "time.viscous=implicit"});
    while (!ex.finished()) ex.advance();
    while (!im.finished()) im.advance();
    const auto e = sph::profile_errors(*ex.measure().profile), i = sph::profile_errors(*im.measure().profile);
    EXPECT_NEAR(i.linf_rel, e.linf_rel, 5e-4) << wall;
    EXPECT_NEAR(i.l2_rel, e.l2_rel, 5e-4) << wall;
    EXPECT_GT(ex.step(), 8 * im.step()) << wall;
    EXPECT_GT(im.viscous_stats().solves, 0);
    EXPECT_LE(im.viscous_stats().max_residual, im.config().time.viscous_tolerance);
  }
}

}  // namespace
