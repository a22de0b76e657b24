// Our finite-difference Stokes cavity (docs/physics.md sec. 25): it solves the
// discrete problem, converges at second order, keeps the flow's mirror
// symmetry about x = 1/2, and reproduces the shipped table.
#include "sph/cases/stokes_cavity_table.hpp"
#include "sph/reference/stokes_cavity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <iterator>

namespace {

using sph::reference::StokesCavity;

TEST(StokesCavityReference, OneClockwiseEddyWithCounterRotatingCornerEddies) {
  const StokesCavity s(32);
  for (int k = 0; k <= 32; ++k) {
    EXPECT_EQ(s.psi(k, 0), 0.0);
    EXPECT_EQ(s.psi(k, 32), 0.0);
    EXPECT_EQ(s.psi(0, k), 0.0);
    EXPECT_EQ(s.psi(32, k), 0.0);
  }
  // The primary eddy turns clockwise (psi < 0) everywhere but in the two
  // bottom corners, where creeping flow has Moffatt's counter-rotating eddies.
  for (int j = 1; j < 32; ++j)
    for (int i = 1; i < 32; ++i)
      if (j >= 8 || (i >= 8 && i <= 24)) {
        EXPECT_LT(s.psi(i, j), 0.0) << i << "," << j;
      }
  EXPECT_GT(s.psi(1, 1), 0.0);
  EXPECT_GT(s.psi(31, 1), 0.0);
}

TEST(StokesCavityReference, CreepingFlowIsMirrorSymmetricAboutTheVerticalCentreline) {
  // Stokes flow is reversible: psi(x, y) = psi(1 - x, y), so v(1/2, 1/2) = 0.
  const StokesCavity s(32);
  for (int j = 0; j <= 32; ++j)
    for (int i = 0; i <= 32; ++i) EXPECT_NEAR(s.psi(i, j), s.psi(32 - i, j), 1e-13);
  EXPECT_NEAR(s.v_centre(16), 0.0, 1e-13);
}

TEST(StokesCavityReference, MassFluxAcrossTheCentrelineBalances) {
  // The discrete u integrates to psi differences; the trapezoid sum of the
  // centre-differenced u over the column is zero to the grid's order.
  const StokesCavity s(64);
  double flux = 0;
  for (int j = 0; j < 64; ++j) flux += 0.5 * (s.u_centre(j) + s.u_centre(j + 1)) / 64;
  EXPECT_NEAR(flux, 0.0, 5e-3);  // the lid row's u = 1 is the O(1/n) part
}

TEST(StokesCavityReference, CentrelineVelocitiesConvergeAtSecondOrder) {
  // Successive differences on grids 32, 64, 128 shrink by 2^2 at the
  // centre and at y = 3/4, x = 1/4.
  const StokesCavity a(32), b(64), c(128);
  auto order = [](double fa, double fb, double fc) { return std::log2(std::abs(fb - fa) / std::abs(fc - fb)); };
  EXPECT_NEAR(order(a.u_centre(16), b.u_centre(32), c.u_centre(64)), 2.0, 0.15);
  EXPECT_NEAR(order(a.u_centre(24), b.u_centre(48), c.u_centre(96)), 2.0, 0.15);
  EXPECT_NEAR(order(a.v_centre(8), b.v_centre(16), c.v_centre(32)), 2.0, 0.15);
}

TEST(StokesCavityReference, ShippedTableIsTheConvergedSolution) {
  // Richardson on grids 64 and 128 against the shipped table (grids 128 and
  // 256): both are the limit to within the change the extrapolation makes.
  const StokesCavity b(64), c(128);
  namespace table = sph::stokes_cavity;
  ASSERT_EQ(std::size(table::kU), 65u);
  ASSERT_EQ(std::size(table::kV), 65u);
  for (int k = 0; k <= 64; ++k) {
    const auto& u = table::kU[64 - k];
    const auto& v = table::kV[64 - k];
    EXPECT_DOUBLE_EQ(u.position, k / 64.0);
    EXPECT_NEAR(u.velocity, (4 * c.u_centre(2 * k) - b.u_centre(k)) / 3, 4 * table::kExtrapolationChange) << k;
    EXPECT_NEAR(v.velocity, (4 * c.v_centre(2 * k) - b.v_centre(k)) / 3, 4 * table::kExtrapolationChange) << k;
  }
  // Between the nodes the cubic interpolation agrees with the linear table.
  EXPECT_NEAR(c.u_centre_at(0.5), table::kU[32].velocity, 2e-4);
  EXPECT_NEAR(c.u_centre_at(0.3), sph::centreline::interpolate(table::kU, 0.3), 2e-3);
}

TEST(StokesCavityReference, RefusesAnOddGrid) {
  EXPECT_THROW(StokesCavity(7), std::invalid_argument);
  EXPECT_THROW(StokesCavity(2), std::invalid_argument);
}

}  // namespace
