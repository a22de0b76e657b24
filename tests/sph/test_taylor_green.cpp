// The Taylor-Green case (docs/physics.md sec. 17) and particle shifting
// (sph/shifting.hpp): the initial field against the exact one, the viscous
// decay rate at low Re, momentum conservation of the symmetric form, the
// config checks, and shifting against a perfect and a perturbed lattice.
#include "scalars.hpp"
#include "sph/simulation.hpp"
#include "taylor_green_run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

sph::Config taylor_green(std::vector<std::string> overrides) {
  return sph::Config::load(std::string(SPHLCM_SOURCE_DIR) + "/config/taylor_green.yaml", overrides);
}

TEST(TaylorGreen, StartsFromTheExactVelocityAndPressure) {
  const sph::Simulation sim(taylor_green({"geometry.particles_across=20", "initial.perturbation=0"}));
  const sph::Measures m = sim.measure();
  EXPECT_LT(scalar(m.scalars, "l1_velocity"), 1e-14);
  // Summation smooths the density the masses carry: the pressure starts
  // near the exact field (45), not at a uniform value (l1_pressure = 1).
  EXPECT_LT(scalar(m.scalars, "l1_pressure"), 0.1);
  ASSERT_TRUE(m.profile && m.has_exact);
  EXPECT_LT(sph::profile_errors(*m.profile).linf_rel, 1e-14);
  EXPECT_EQ(sim.particles().fluid, 400);
  EXPECT_EQ(sim.particles().boundary(), 0);
}

TEST(TaylorGreen, DecaysAtTheViscousRateAtLowReynoldsNumber) {
  // Re = 1: the velocity falls by e^-1 in t = 1 / (8 pi^2).
  sph::Simulation sim(taylor_green({"geometry.particles_across=30", "fluid.nu=1", "time.t_end=0.0127",
                                    "initial.perturbation=0", "sph.regularisation=none"}));  // 2 % at 50 across
  sph::History history;
  while (!sim.finished()) {
    sim.advance();
    history.add(sim.time(), sim.measure().scalars);
  }
  sph::Scalars run;
  sim.case_unit().summarise(sim.config(), history, run);
  EXPECT_NEAR(scalar(run, "decay_rate_exact"), -8 * M_PI * M_PI, 1e-9);
  EXPECT_LT(scalar(run, "decay_rate_error"), 0.05);
  EXPECT_LT(scalar(sim.measure().scalars, "l1_velocity"), 0.06);
}

TEST(TaylorGreen, SymmetricFormConservesMomentumOnAPerturbedLattice) {
  sph::Simulation sim(taylor_green({"geometry.particles_across=20", "initial.perturbation=0.2",
                                    "sph.pressure_gradient=symmetric", "sph.regularisation=none",
                                    "time.t_end=0.02"}));
  const double drift = momentum_drift(sim);
  EXPECT_GT(sim.step(), 10);
  EXPECT_LT(drift, 1e-13);
}

TEST(TaylorGreen, PerturbationDisplacesWithinItsBoundAndRepeatsWithItsSeed) {
  const auto a = sph::build_case(taylor_green({"geometry.particles_across=20", "initial.perturbation=0.25"}));
  const auto b = sph::build_case(taylor_green({"geometry.particles_across=20", "initial.perturbation=0.25"}));
  const auto c = sph::build_case(taylor_green({"geometry.particles_across=20", "initial.perturbation=0.25",
                                               "initial.seed=7"}));
  const double dx = 1.0 / 20;
  double largest = 0;
  for (int j = 0, k = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i, ++k) {
      double ox = a.particles.x[k] - (i + 0.5) * dx, oy = a.particles.y[k] - (j + 0.5) * dx;
      a.box.min_image(ox, oy);
      largest = std::max({largest, std::abs(ox), std::abs(oy)});
    }
  EXPECT_LE(largest, 0.25 * dx + 1e-15);
  EXPECT_GT(largest, 0.2 * dx);
  EXPECT_TRUE((a.particles.x == b.particles.x).all());
  EXPECT_FALSE((a.particles.x == c.particles.x).all());
}

TEST(TaylorGreen, RejectsWhatItsExactSolutionCannotHave) {
  auto message = [](std::vector<std::string> overrides) {
    try {
      (void)taylor_green(overrides);
    } catch (const sph::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message({"initial.velocity=0"}).find("initial.velocity"), std::string::npos);
  EXPECT_NE(message({"forcing.body_force=1"}).find("forcing.body_force"), std::string::npos);
  EXPECT_NE(message({"initial.perturbation=0.6"}).find("initial.perturbation"), std::string::npos);
  EXPECT_NE(message({"geometry.spacing=0.1"}).find("geometry.spacing"), std::string::npos);
  try {
    (void)sph::build_case(taylor_green({"geometry.particles_across=8"}));
    ADD_FAILURE() << "a box narrower than three kernel supports was built";
  } catch (const schema::KeyError& e) {
    EXPECT_EQ(e.key(), "geometry.particles_across");
  }
}

// Shifting moves nothing on a perfect lattice in uniform motion, and moves
// the particles of a perturbed one, by no more than its cap.
TEST(Shifting, MovesNoParticleOnAPerfectLatticeAndAPerturbedOneWithinTheCap) {
  for (const double perturbation : {0.0, 0.2}) {
    const sph::Config c = taylor_green({"geometry.particles_across=20", "sph.regularisation=none",
                                        "initial.perturbation=" + std::to_string(perturbation)});
    sph::CaseSetup s = sph::build_case(c);
    sph::Particles& P = s.particles;
    P.m.setConstant(c.fluid.rho0 * s.dx * s.dy);  // equal volumes: a perfect lattice has grad C = 0
    P.u.setConstant(1.0);
    P.v.setZero();
    sph::ForceParams prm;
    prm.h = s.h;
    prm.rho0 = c.fluid.rho0;
    prm.eos = sph::Eos{sph::EosKind::Relative, 100.0, c.fluid.rho0, 0.0};
    auto forces = sph::make_force_evaluator(c.sph, prm, s.box, {});
    sph::NeighborGrid grid(s.box, forces->support());
    forces->evaluate(P, grid);
    const Eigen::ArrayXd x0 = P.x, y0 = P.y;
    sph::ParticleShifting{50.0, s.h}.apply(P, 1e-3);
    const double moved = std::sqrt(((P.x - x0).square() + (P.y - y0).square()).maxCoeff());
    if (perturbation == 0.0) {
      EXPECT_LT(P.residual.maxCoeff(), 1e-12);
      EXPECT_LT(moved, 1e-14 * s.h);
    } else {
      EXPECT_GT(moved, 1e-4 * s.h);
      EXPECT_LE(moved, 0.2 * s.h * (1 + 1e-12));
    }
  }
}

}  // namespace
