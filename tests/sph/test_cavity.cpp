// The lid-driven cavity (docs/physics.md sec. 18): its particle set, the
// Ghia table and the measures against it, a short run, and its checks.
#include "scalars.hpp"
#include "sph/cases/ghia_1982.hpp"
#include "sph/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

sph::Config cavity(std::vector<std::string> overrides) {
  return sph::Config::load(std::string(SPHLCM_SOURCE_DIR) + "/config/cavity.yaml", overrides);
}

TEST(Cavity, FluidSquareInsideAFrameOfWallsWhoseTopIsTheLid) {
  const sph::Config c = cavity({"geometry.particles_across=20"});
  const sph::CaseSetup s = sph::build_case(c);
  const sph::Particles& P = s.particles;
  const int wall = static_cast<int>(std::ceil(3.0 * s.h / s.dx));  // quintic support 3h
  EXPECT_EQ(P.fluid, 400);
  EXPECT_EQ(P.size(), (20 + 2 * wall) * (20 + 2 * wall));
  for (int a = 0; a < P.fluid; ++a) {
    EXPECT_GT(P.x[a], 0.0);
    EXPECT_LT(P.x[a], 1.0);
    EXPECT_GT(P.y[a], 0.0);
    EXPECT_LT(P.y[a], 1.0);
  }
  for (int b = P.fluid; b < P.size(); ++b) {
    const int solid = P.solid[b - P.fluid];
    EXPECT_EQ(P.u[b], 0.0);  // wall particles never move, the lid included
    if (P.y[b] > 1.0) {
      EXPECT_EQ(solid, 0);
    }
    EXPECT_EQ(s.solids[solid].vx, solid == 0 ? 1.0 : 0.0);
  }
  EXPECT_FALSE(s.box.periodic_x || s.box.periodic_y);
}

TEST(Cavity, GhiaTableInterpolatesBetweenItsRows) {
  using namespace sph::ghia_1982;
  EXPECT_DOUBLE_EQ(interpolate(kU, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(interpolate(kU, 0.5), -0.20581);
  EXPECT_NEAR(interpolate(kU, 0.5 * (0.5 + 0.4531)), 0.5 * (-0.20581 - 0.21090), 1e-15);
  EXPECT_DOUBLE_EQ(interpolate(kV, 0.0), 0.0);
}

TEST(Cavity, MeasuresGhiasOwnFieldAsNearlyExact) {
  const sph::Config c = cavity({});
  sph::CaseSetup s = sph::build_case(c);
  sph::Particles& P = s.particles;
  // u from the u table as a function of y, v from the v table of x: on the
  // centrelines the field is Ghia's, smoothed only by the interpolation (49).
  for (int a = 0; a < P.fluid; ++a) {
    P.u[a] = sph::ghia_1982::interpolate(sph::ghia_1982::kU, P.y[a]);
    P.v[a] = sph::ghia_1982::interpolate(sph::ghia_1982::kV, P.x[a]);
  }
  const sph::Measures m = sph::case_of(c).measure(c, sph::FieldView::of(P), 0.0);
  EXPECT_LT(scalar(m.scalars, "ghia_u_max_error"), 0.01);
  EXPECT_LT(scalar(m.scalars, "ghia_v_max_error"), 0.01);
  ASSERT_TRUE(m.profile && m.has_exact);
  EXPECT_LT(sph::profile_errors(*m.profile).linf_rel, 0.01);
  // Another Reynolds number has no reference.
  const sph::Config other = cavity({"fluid.nu=0.1"});
  const sph::Measures none = sph::case_of(other).measure(other, sph::FieldView::of(P), 0.0);
  EXPECT_FALSE(none.has_exact);
  for (const auto& [key, value] : none.scalars) EXPECT_EQ(key.find("ghia"), std::string::npos);
}

TEST(Cavity, TheLidDragsTheFluidAndNoParticleLeaves) {
  sph::Simulation sim(cavity({"geometry.particles_across=20", "time.t_end=0.5"}));
  while (!sim.finished()) sim.advance();
  const sph::Particles& P = sim.particles();
  double top = 0, rest = 0;
  int n_top = 0, n_rest = 0;
  for (int a = 0; a < P.fluid; ++a) {
    EXPECT_TRUE(P.x[a] > 0 && P.x[a] < 1 && P.y[a] > 0 && P.y[a] < 1) << a;
    if (P.y[a] > 0.9) top += P.u[a], ++n_top;
    else rest += P.u[a], ++n_rest;
  }
  EXPECT_GT(top / n_top, 0.2);           // the rows under the lid follow it
  EXPECT_LT(rest / n_rest, top / n_top);  // and drive a return flow below
  EXPECT_LT(sim.diagnostics().max_density_variation, 0.05);
}

TEST(Cavity, NeedsALidVelocity) {
  try {
    (void)cavity({"forcing.wall_velocity=0"});
    ADD_FAILURE() << "accepted a cavity with a lid at rest";
  } catch (const sph::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("forcing.wall_velocity"), std::string::npos);
  }
}

}  // namespace
