// The transport-velocity formulation (sph/transport_velocity.hpp,
// docs/physics.md sec. 20): the background-pressure offset vanishes on a
// perfect lattice (periodic, and next to Adami walls) and not on a perturbed
// one, the symmetric form with the artificial stress still conserves
// momentum, a resumed run repeats the uninterrupted one bit for bit, and on a
// short Taylor-Green run at Re = 100 it beats no regularisation by far.
#include "sph/simulation.hpp"
#include "taylor_green_run.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

sph::Config load(const std::string& name, std::vector<std::string> overrides) {
  return sph::Config::load(std::string(SPHLCM_SOURCE_DIR) + "/config/" + name + ".yaml", overrides);
}

// max |v~ - v| after one evaluation of the built case with step dt, against
// the scale (dt/2) p_b / (rho0 h) of one unbalanced neighbour.
double largest_offset(const sph::Config& c, bool equal_masses, double dt, double& scale) {
  sph::CaseSetup s = sph::build_case(c);
  sph::Particles& P = s.particles;
  if (equal_masses) P.m.setConstant(c.fluid.rho0 * s.dx * s.dy);
  sph::ForceParams prm;
  prm.h = s.h;
  prm.rho0 = c.fluid.rho0;
  prm.eos = sph::Eos{sph::EosKind::Relative, 100.0, c.fluid.rho0, 0.0};
  prm.transport_velocity = true;
  prm.transport_pressure = 1e5;
  auto forces = sph::make_force_evaluator(c.sph, prm, s.box, s.solids);
  forces->set_transport_step(dt);
  sph::NeighborGrid grid(s.box, forces->support());
  forces->evaluate(P, grid);
  scale = 0.5 * dt * prm.transport_pressure / (c.fluid.rho0 * s.h);
  EXPECT_TRUE((P.tu.tail(P.boundary()) == 0).all() && (P.tv.tail(P.boundary()) == 0).all())
      << "boundary particles move with their wall";
  return std::sqrt((P.tu.square() + P.tv.square()).maxCoeff());
}

TEST(TransportVelocity, BackgroundOffsetVanishesOnAPerfectLatticeOnly) {
  double scale = 0;
  for (const double perturbation : {0.0, 0.1}) {
    const sph::Config c = load("taylor_green", {"geometry.particles_across=20", "sph.regularisation=transport_velocity",
                                                "initial.perturbation=" + std::to_string(perturbation)});
    const double offset = largest_offset(c, true, 1e-3, scale);
    if (perturbation == 0.0)
      EXPECT_LT(offset, 1e-12 * scale);
    else
      EXPECT_GT(offset, 1e-3 * scale);
  }
  // A channel lattice with its Adami boundary layers: walls are neighbours
  // like any other, so the fluid next to them feels no push either.
  const double channel = largest_offset(load("poiseuille", {"geometry.particles_across=10"}), true, 1e-3, scale);
  EXPECT_LT(channel, 1e-12 * scale);
}

TEST(TransportVelocity, SymmetricFormStillConservesMomentum) {
  sph::Simulation sim(load("taylor_green", {"geometry.particles_across=20", "initial.perturbation=0.2",
                                            "sph.pressure_gradient=symmetric", "sph.eos=relative",
                                            "sph.regularisation=transport_velocity", "time.t_end=0.02"}));
  const double drift = momentum_drift(sim);
  EXPECT_GT(sim.step(), 10);
  const sph::Particles& P = sim.particles();
  EXPECT_GT(std::sqrt((P.tu.square() + P.tv.square()).maxCoeff()), 0.0) << "the term must act";
  EXPECT_LT(drift, 1e-13);
}

// Simulation::restore at a checkpoint step continues bit for bit: every
// evaluation depends only on the state and the step (set_transport_step).
TEST(TransportVelocity, ResumedRunIsBitIdentical) {
  for (const char* integrator : {"midpoint", "leapfrog"}) {
    const sph::Config c = load("poiseuille", {"geometry.particles_across=10", "forcing.body_force=1",
                                              "time.t_end=0.004", "output.checkpoint_every=20",
                                              "sph.regularisation=transport_velocity", "sph.eos=relative",
                                              std::string("time.integrator=") + integrator});
    sph::Simulation full(c);
    while (full.step() < 20) full.advance();
    const sph::RestartState saved = full.restart_state();
    while (!full.finished()) full.advance();
    ASSERT_GT(full.step(), 30);
    sph::Simulation resumed(c);
    resumed.restore(saved);
    while (!resumed.finished()) resumed.advance();
    const sph::Particles &a = full.particles(), &b = resumed.particles();
    for (auto field : {&sph::Particles::x, &sph::Particles::y, &sph::Particles::u, &sph::Particles::v,
                       &sph::Particles::rho, &sph::Particles::tu})
      EXPECT_TRUE(((a.*field) == (b.*field)).all()) << integrator;
  }
}

// Measured (decay_rate_error / l1_velocity / l1_pressure): none 0.31 / 0.114
// / 2.9, transport_velocity 0.076 / 0.034 / 0.78; the bounds leave a margin.
TEST(TransportVelocity, TaylorGreenAtRe100BeatsNoRegularisationByFar) {
  // Re = 100, 30 x 30, perturbed lattice (0.1 dx), relative EOS, t = 0.5.
  auto run = [](const std::string& regularisation) {
    return run_taylor_green({"geometry.particles_across=30", "time.t_end=0.5", "initial.perturbation=0.1",
                             "sph.eos=relative", "sph.regularisation=" + regularisation});
  };
  const TaylorGreenErrors none = run("none"), tv = run("transport_velocity");
  EXPECT_GT(none.decay, 0.2);
  EXPECT_LT(tv.decay, 0.12);
  EXPECT_GT(none.velocity, 0.09);
  EXPECT_LT(tv.velocity, 0.05);
  EXPECT_GT(none.pressure, 2.0);
  EXPECT_LT(tv.pressure, 1.2);
}

}  // namespace
