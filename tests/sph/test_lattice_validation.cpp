// Both shipped cylinder-lattice configs run to steady state without
// diverging (labelled `validation`: about a minute each on one core).
#include "sph/lattice_flow.hpp"
#include "sph/simulation.hpp"

#include <gtest/gtest.h>

namespace {

struct Outcome {
  sph::LatticeFlow flow;
  double steady_change;
  bool finite;
  double density_variation;
};

Outcome run_to_end(const std::string& name) {
  sph::Simulation sim(sph::Config::load(std::string(SPHLCM_SOURCE_DIR) + "/config/" + name + ".yaml"));
  sph::SteadyStateIndicator steady;
  while (!sim.finished()) {
    sim.advance();
    if (sim.step() % 10 == 0)
      steady.add(sim.time(), sph::lattice_flow(sim.particles(), sim.config()).superficial_velocity);
  }
  const auto d = sim.diagnostics();
  return {sph::lattice_flow(sim.particles(), sim.config()), steady.relative_change(), d.finite,
          d.max_density_variation};
}

TEST(LatticeValidation, Re003ReachesSteadyStateNearMorrisFlux) {
  const Outcome o = run_to_end("cylinder_lattice_re003");
  EXPECT_TRUE(o.finite);
  EXPECT_LT(o.density_variation, 0.1);
  EXPECT_LT(o.steady_change, 1e-3);
  // Morris's SPH flux 1.70e-4 m/s; ours within 3 % with the shipped asymmetric form.
  EXPECT_NEAR(o.flow.superficial_velocity, 1.70e-4, 0.03 * 1.70e-4);
}

TEST(LatticeValidation, Re1ReachesSteadyState) {
  const Outcome o = run_to_end("cylinder_lattice");
  EXPECT_TRUE(o.finite);
  EXPECT_LT(o.density_variation, 0.1);
  // At c = 5.77e-4 m/s the flux keeps a weak acoustic wobble of about 1 %
  // (measured 2.5e-3 at t = 3000 s, 9.0e-3 at 4500 s).
  EXPECT_LT(o.steady_change, 2e-2);
  EXPECT_GT(o.flow.superficial_velocity, 0.0);
}

}  // namespace
