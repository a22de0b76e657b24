// Both shipped cylinder-lattice configs hold a steady flux over long runs
// (labelled `validation`: about 5 min each on one core).
#include "sph/lattice_flow.hpp"
#include "sph/simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace {

// Issue 11's Done-when for a shipped lattice run to its t_end (at least
// min_t_end): over the last third the flux stays within 0.5 %, the density
// within 1 % of rho0, and the flux is within 2 % of Sangani & Acrivos
// (1982) (docs/physics.md eq. (42)), whose value for the config is sa_expected.
void expect_long_run_holds(const std::string& name, double min_t_end, double sa_expected) {
  sph::Simulation sim(sph::Config::load(std::string(SPHLCM_SOURCE_DIR) + "/config/" + name + ".yaml"));
  ASSERT_GE(sim.config().time.t_end, min_t_end);
  sph::History history;
  double density_variation = 0;  // max over the last third
  while (!sim.finished()) {
    sim.advance();
    if (sim.step() % 10 != 0 && !sim.finished()) continue;
    const auto f = sph::lattice_flow(sim.particles(), sim.config());
    history.add(sim.time(), {{"superficial_velocity", f.superficial_velocity}});
    const auto d = sim.diagnostics();
    ASSERT_TRUE(d.finite) << "t = " << sim.time();
    if (sim.time() >= 2.0 / 3.0 * sim.config().time.t_end)
      density_variation = std::max(density_variation, d.max_density_variation);
  }
  const double spread = sph::spread_over_last_third(history, "superficial_velocity");
  const auto f = sph::lattice_flow(sim.particles(), sim.config());
  const double L = sim.config().geometry.cell, a = sim.config().geometry.radius;
  const double sa = sim.config().forcing.body_force * L * L /
                    (sim.config().fluid.nu * sph::sangani_acrivos_drag(M_PI * a * a / (L * L)));
  EXPECT_NEAR(sa, sa_expected, 1e-3 * sa_expected);
  EXPECT_LT(spread, 0.005);
  EXPECT_LT(density_variation, 0.01);
  EXPECT_NEAR(f.superficial_velocity, sa, 0.02 * sa);
  std::printf("%s: U_s = %.4g m/s (SA %.4g), flux_spread_last_third = %.3g, max density variation (last third) = %.3g\n",
              name.c_str(), f.superficial_velocity, sa, spread, density_variation);
}

// The shipped Re = 0.03 defaults at 2e-3 m and their t_end = 1000 s (about
// 5 min of one core).
TEST(LatticeValidation, Re003HoldsSanganiAcrivosFluxOverALongRun) {
  expect_long_run_holds("cylinder_lattice_re003", 1000.0, 1.650e-4);
}

// The Re = 1 case (Re = U_s a / nu = 0.98) to t_end = 13 500 s, 34 viscous
// times a^2 / nu (about 5 min of one core). Sangani & Acrivos's value is the
// Stokes limit; at this Re the flux is measured 0.57 % below it
// (docs/validation.md, "Cylinder lattice (Re = 1)").
TEST(LatticeValidation, Re1HoldsItsFluxOverALongRun) {
  expect_long_run_holds("cylinder_lattice", 13500.0, 4.951e-5);
}

}  // namespace
