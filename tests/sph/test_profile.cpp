// Profile binning and the L2 / Linf relative error definitions.
#include "sph/case.hpp"
#include "sph/profile.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

TEST(Profile, BinsByYAndSkipsBoundaryParticles) {
  const double y[] = {0.1, 0.15, 0.6, 0.9, -0.1};
  const double u[] = {1.0, 3.0, 5.0, 7.0, 100.0};
  const int8_t kind[] = {0, 0, 0, 0, 1};
  const sph::Profile p = sph::bin_profile(5, y, u, kind, 0.0, 1.0, 2);
  ASSERT_EQ(p.count, (std::vector<int>{2, 2}));
  EXPECT_DOUBLE_EQ(p.u[0], 2.0);
  EXPECT_DOUBLE_EQ(p.y[0], 0.125);
  EXPECT_DOUBLE_EQ(p.u[1], 6.0);
}

TEST(Profile, RelativeErrorsFollowTheirDefinitions) {
  sph::Profile p;
  p.y = {0.25, 0.5, 0.75};
  p.u = {1.1, 2.0, 0.9};
  p.u_exact = {1.0, 2.0, 1.0};
  p.count = {1, 1, 1};
  const auto e = sph::profile_errors(p);
  EXPECT_NEAR(e.l2_rel, std::sqrt(0.02 / 6.0), 1e-15);
  EXPECT_NEAR(e.linf_rel, 0.1 / 2.0, 1e-15);
  EXPECT_EQ(e.bins, 3);
}

TEST(Profile, TheCaseMeasuresAgainstItsOwnExactSolution) {
  sph::Config c;
  c.case_kind = sph::CaseKind::Couette;
  c.forcing.wall_velocity = 2.0;
  c.geometry.width = 1.0;
  c.geometry.particles_across = 4;
  c.fluid.nu = 1.0;
  // One fluid particle at mid-gap, long after the start: Couette's V0 y / L.
  const double x = 0.3, y = 0.5, u = 0.9, v = 0, rho = 1, p = 0;
  const int8_t kind = 0;
  sph::FieldView f;
  f.n = 1;
  f.x = &x; f.y = &y; f.u = &u; f.v = &v; f.rho = &rho; f.p = &p; f.kind = &kind;
  const sph::Measures m = sph::case_of(c).measure(c, f, 100.0);
  ASSERT_TRUE(m.profile && m.has_exact);
  ASSERT_EQ(m.profile->u_exact.size(), 4u);
  EXPECT_NEAR(m.profile->u_exact[2], 1.0, 1e-12);  // the bin holding y = 0.5
  EXPECT_DOUBLE_EQ(m.profile->u[2], 0.9);
}

}  // namespace
