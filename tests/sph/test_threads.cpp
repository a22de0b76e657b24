// Results do not depend on the OpenMP thread count: every particle gathers
// from its neighbours in a fixed order and writes only its own slots. The
// small runs keep the integrator's passes on one thread (under
// sph::kLightPassTeamFrom particles); the large ones run them on the team.
#include "sph/parallel.hpp"
#include "sph/simulation.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <string>
#include <vector>

namespace {

sph::Particles run_with_threads(const std::string& name, int threads, const std::vector<std::string>& extra,
                                bool large = false) {
  omp_set_num_threads(threads);
  std::vector<std::string> overrides{"time.t_end=0.02", "geometry.particles_across=16", "sph.reorder_every=5"};
  // The lattice at 1e-3 m spacing: 10 000 sites, about 9 200 fluid particles.
  if (large) overrides = {"geometry.spacing=1.0e-3", "sph.reorder_every=5"};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  auto config = sph::Config::load(std::string(SPHLCM_SOURCE_DIR) + "/config/" + name + ".yaml", overrides);
  if (name == "cylinder_lattice_re003") config.time.t_end = 0.5;
  if (large) config.time.t_end = 1.5;  // 10 steps of 0.15 s
  sph::Simulation sim(config);
  while (!sim.finished()) sim.advance();
  return sim.particles();
}

void expect_identical(const std::string& name, const std::vector<std::string>& extra = {}, bool large = false) {
  const sph::Particles one = run_with_threads(name, 1, extra, large);
  if (large) {
    ASSERT_GE(one.size(), sph::kLightPassTeamFrom);
  }
  for (int threads : large ? std::vector<int>{2, 3} : std::vector<int>{2}) {
    const sph::Particles other = run_with_threads(name, threads, extra, large);
    for (auto field : {&sph::Particles::x, &sph::Particles::y, &sph::Particles::u, &sph::Particles::v,
                       &sph::Particles::rho, &sph::Particles::p})
      EXPECT_TRUE(((one.*field) == (other.*field)).all()) << name << ", " << threads << " threads";
  }
  omp_set_num_threads(1);
}

TEST(Threads, PoiseuilleIsBitIdenticalOnOneAndTwoThreads) { expect_identical("poiseuille"); }
TEST(Threads, CylinderLatticeIsBitIdenticalOnOneAndTwoThreads) { expect_identical("cylinder_lattice_re003"); }
TEST(Threads, ImplicitViscousStepIsBitIdenticalOnOneAndTwoThreads) {
  expect_identical("poiseuille", {"time.viscous=implicit", "sph.wall=adami"});
  expect_identical("poiseuille", {"time.viscous=implicit"});  // adami_quadratic: BiCGSTAB
  expect_identical("couette", {"time.viscous=implicit", "time.viscous_theta=0.5"});
  expect_identical("cylinder_lattice_re003", {"time.viscous=implicit"});
}
TEST(Threads, TransportVelocityIsBitIdenticalOnOneAndTwoThreads) {
  expect_identical("poiseuille", {"sph.regularisation=transport_velocity"});
}
TEST(Threads, LargeLatticeIsBitIdenticalOnOneTwoAndThreeThreads) {
  expect_identical("cylinder_lattice_re003", {"time.integrator=leapfrog"}, true);
  expect_identical("cylinder_lattice_re003", {"time.integrator=midpoint"}, true);
  expect_identical("cylinder_lattice_re003", {"time.integrator=leapfrog", "sph.regularisation=shifting"}, true);
  expect_identical("cylinder_lattice_re003", {"time.integrator=midpoint", "sph.regularisation=shifting"}, true);
}
TEST(Threads, GradientCorrectionIsBitIdenticalOnOneAndTwoThreads) {
  expect_identical("poiseuille", {"sph.gradient_correction=bonet_lok"});
  expect_identical("cylinder_lattice_re003", {"sph.gradient_correction=bonet_lok"});
}

}  // namespace
