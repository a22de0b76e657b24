// Results do not depend on the OpenMP thread count: every particle gathers
// from its neighbours in a fixed order and writes only its own slots.
#include "sph/simulation.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <string>
#include <vector>

namespace {

sph::Particles run_with_threads(const std::string& name, int threads, const std::vector<std::string>& extra) {
  omp_set_num_threads(threads);
  std::vector<std::string> overrides{"time.t_end=0.02", "geometry.particles_across=16", "sph.reorder_every=5"};
  overrides.insert(overrides.end(), extra.begin(), extra.end());
  auto config = sph::Config::load(std::string(SPHLCM_SOURCE_DIR) + "/config/" + name + ".yaml", overrides);
  if (name == "cylinder_lattice_re003") config.time.t_end = 0.5;
  sph::Simulation sim(config);
  while (!sim.finished()) sim.advance();
  return sim.particles();
}

void expect_identical(const std::string& name, const std::vector<std::string>& extra = {}) {
  const sph::Particles one = run_with_threads(name, 1, extra), two = run_with_threads(name, 2, extra);
  for (auto field : {&sph::Particles::x, &sph::Particles::y, &sph::Particles::u, &sph::Particles::v,
                     &sph::Particles::rho, &sph::Particles::p})
    EXPECT_TRUE(((one.*field) == (two.*field)).all()) << name;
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
TEST(Threads, GradientCorrectionIsBitIdenticalOnOneAndTwoThreads) {
  expect_identical("poiseuille", {"sph.gradient_correction=bonet_lok"});
  expect_identical("cylinder_lattice_re003", {"sph.gradient_correction=bonet_lok"});
}

}  // namespace
