// Profile binning and the L2 / Linf relative error definitions.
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

TEST(Profile, ExactValuesComeFromTheConfig) {
  sph::Config c;
  c.case_kind = sph::CaseKind::Couette;
  c.forcing.wall_velocity = 2.0;
  c.geometry.width = 1.0;
  c.fluid.nu = 1.0;
  auto exact = sph::ChannelExact::for_config(c);
  ASSERT_TRUE(exact);
  sph::Profile p;
  p.y = {0.5};
  p.u = {0};
  p.u_exact = {0};
  p.count = {1};
  sph::apply_exact(p, *exact, 100.0);
  EXPECT_NEAR(p.u_exact[0], 1.0, 1e-12);
}

}  // namespace
