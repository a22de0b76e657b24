// The exact channel series: boundary and initial values, the steady limit,
// and the PDE u_t = nu u_yy + F checked by finite differences.
#include "sph/exact.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {
constexpr double L = 1e-3, nu = 1e-6, F = 1e-4, V0 = 1.25e-5;

TEST(Exact, PoiseuilleStartsAtRestAndReachesTheParabola) {
  for (double y : {0.1 * L, 0.5 * L, 0.9 * L}) {
    EXPECT_EQ(sph::poiseuille_velocity(y, 0.0, F, nu, L), 0.0);
    // Just after the start the series itself: the fluid has moved F t.
    EXPECT_NEAR(sph::poiseuille_velocity(y, 1e-4, F, nu, L), F * 1e-4, 1e-6 * F * 1e-4);
    EXPECT_NEAR(sph::poiseuille_velocity(y, 50.0, F, nu, L), F / (2 * nu) * y * (L - y), 1e-12 * V0);
  }
  EXPECT_NEAR(sph::poiseuille_velocity(0.5 * L, 100.0, F, nu, L), F * L * L / (8 * nu), 1e-12 * V0);
  EXPECT_NEAR(sph::poiseuille_velocity(0.0, 0.3, F, nu, L), 0.0, 1e-15);
  EXPECT_NEAR(sph::poiseuille_velocity(L, 0.3, F, nu, L), 0.0, 1e-15);
}

TEST(Exact, CouetteStartsAtRestAndReachesTheLine) {
  for (double y : {0.1 * L, 0.5 * L, 0.9 * L}) {
    EXPECT_EQ(sph::couette_velocity(y, 0.0, V0, nu, L), 0.0);
    EXPECT_NEAR(sph::couette_velocity(y, 50.0, V0, nu, L), V0 * y / L, 1e-12 * V0);
  }
  EXPECT_EQ(sph::couette_velocity(L, 0.0, V0, nu, L), V0);
  EXPECT_NEAR(sph::couette_velocity(0.0, 0.2, V0, nu, L), 0.0, 1e-15);
  EXPECT_NEAR(sph::couette_velocity(L, 0.2, V0, nu, L), V0, 1e-12 * V0);
}

template <class U>
void check_pde(U u, double force) {
  for (double t : {0.01, 0.05, 0.3})
    for (double y : {0.13 * L, 0.5 * L, 0.77 * L}) {
      const double et = 1e-4 * t, ey = 1e-3 * L;
      const double ut = (u(y, t + et) - u(y, t - et)) / (2 * et);
      const double uyy = (u(y + ey, t) - 2 * u(y, t) + u(y - ey, t)) / (ey * ey);
      EXPECT_NEAR(ut, nu * uyy + force, 1e-4 * F) << "t=" << t << " y=" << y;
    }
}

TEST(Exact, PoiseuilleSatisfiesTheDiffusionEquation) {
  check_pde([](double y, double t) { return sph::poiseuille_velocity(y, t, F, nu, L); }, F);
}

TEST(Exact, CouetteSatisfiesTheDiffusionEquation) {
  check_pde([](double y, double t) { return sph::couette_velocity(y, t, V0, nu, L); }, 0.0);
}

}  // namespace
