// The pair loop against analytic fields on a fully periodic lattice, and the
// momentum conservation of the symmetric formulation on a disordered set.
#include "sph/forces.hpp"
#include "sph/cases/lattice_rows.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

namespace {

constexpr int kN = 40;        // particles per side
constexpr double kDx = 0.025; // spacing; box side 1
constexpr double kRho0 = 1000;

struct Lattice {
  sph::Particles P;
  sph::Box box;
  Lattice() {
    P.resize(kN * kN, 0);
    for (int j = 0; j < kN; ++j)
      for (int i = 0; i < kN; ++i) {
        P.x[j * kN + i] = (i + 0.5) * kDx;
        P.y[j * kN + i] = (j + 0.5) * kDx;
      }
    P.m.setConstant(kRho0 * kDx * kDx);
    P.rho.setConstant(kRho0);
    box.x0 = box.y0 = 0;
    box.x1 = box.y1 = kN * kDx;
    box.periodic_x = box.periodic_y = true;
  }
};

sph::ForceParams params(double c, double nu) {
  sph::ForceParams p;
  p.h = 1.5 * kDx;
  p.nu = nu;
  p.rho0 = kRho0;
  p.eos = sph::Eos{sph::EosKind::Absolute, c * c, kRho0, 0};
  p.density = sph::DensityMethod::Continuity;  // keep the density field we set
  return p;
}

void evaluate(sph::Particles& P, const sph::Box& box, sph::PressureGradientKind pg,
              const sph::ForceParams& prm) {
  sph::SphConfig cfg;
  cfg.pressure_gradient = pg;
  auto f = sph::make_force_evaluator(cfg, prm, box, {});
  sph::NeighborGrid grid(box, f->support());
  f->evaluate(P, grid);
}

class PressureGradient : public testing::TestWithParam<sph::PressureGradientKind> {};

TEST_P(PressureGradient, MatchesAnalyticGradientOfASineDensity) {
  // rho = rho0 (1 + e sin(k x)), p = c^2 rho: -(1/rho) dp/dx = -c^2 rho0 e k cos(k x) / rho.
  // Masses follow the density (m = rho dx^2) so particle volumes stay uniform.
  Lattice L;
  const double e = 1e-3, k = 2 * M_PI, c = 1.0;
  for (int a = 0; a < L.P.size(); ++a) {
    L.P.rho[a] = kRho0 * (1 + e * std::sin(k * L.P.x[a]));
    L.P.m[a] = L.P.rho[a] * kDx * kDx;
  }
  evaluate(L.P, L.box, GetParam(), params(c, 1e-6));
  const double scale = c * c * e * k;
  double worst = 0;
  for (int a = 0; a < L.P.size(); ++a) {
    const double exact = -c * c * kRho0 * e * k * std::cos(k * L.P.x[a]) / L.P.rho[a];
    worst = std::max(worst, std::abs(L.P.ax[a] - exact));
    EXPECT_NEAR(L.P.ay[a], 0.0, 1e-9 * scale);
  }
  EXPECT_LT(worst, 0.02 * scale);  // kh = 0.24: a 1-2 % discretisation error
}

INSTANTIATE_TEST_SUITE_P(AllForms, PressureGradient,
                         testing::Values(sph::PressureGradientKind::Symmetric,
                                         sph::PressureGradientKind::Asymmetric,
                                         sph::PressureGradientKind::Difference));

TEST(Viscosity, MatchesLaplacianOfAShearWave) {
  // u = U sin(k y): nu u_yy = -nu U k^2 sin(k y). The 0.01 h^2 term of the
  // Morris form costs about a percent, so the tolerance is 2 %.
  Lattice L;
  const double U = 1e-3, k = 2 * M_PI, nu = 1e-2;
  for (int a = 0; a < L.P.size(); ++a) L.P.u[a] = U * std::sin(k * L.P.y[a]);
  evaluate(L.P, L.box, sph::PressureGradientKind::Difference, params(1.0, nu));
  for (int a = 0; a < L.P.size(); ++a) {
    const double exact = -nu * U * k * k * std::sin(k * L.P.y[a]);
    EXPECT_NEAR(L.P.ax[a], exact, 0.02 * nu * U * k * k);
  }
}

TEST(Residual, VanishesOnAPerfectLatticeAndNotOnADisorderedOne) {
  Lattice L;
  evaluate(L.P, L.box, sph::PressureGradientKind::Symmetric, params(1.0, 1e-6));
  EXPECT_LT(L.P.residual.maxCoeff(), 1e-12);
  std::mt19937 rng(1);
  std::normal_distribution<double> jitter(0, 0.05 * kDx);
  for (int a = 0; a < L.P.size(); ++a) { L.P.x[a] += jitter(rng); L.P.y[a] += jitter(rng); }
  evaluate(L.P, L.box, sph::PressureGradientKind::Symmetric, params(1.0, 1e-6));
  EXPECT_GT(L.P.residual.maxCoeff(), 1e-3);
}

TEST(Conservation, SymmetricFormConservesMomentumAsymmetricDoesNot) {
  Lattice L;
  std::mt19937 rng(7);
  std::normal_distribution<double> jitter(0, 0.1 * kDx), vel(0, 1e-3);
  for (int a = 0; a < L.P.size(); ++a) {
    L.P.x[a] += jitter(rng);
    L.P.y[a] += jitter(rng);
    L.P.u[a] = vel(rng);
    L.P.v[a] = vel(rng);
    L.P.rho[a] = kRho0 * (1 + 0.01 * jitter(rng) / kDx);
  }
  auto net = [&](sph::PressureGradientKind pg, double& fx, double& scale) {
    sph::Particles P = L.P;
    evaluate(P, L.box, pg, params(1.0, 1e-2));
    fx = (P.m * P.ax).sum();
    scale = (P.m * P.ax.abs()).sum();
  };
  double fx, scale;
  net(sph::PressureGradientKind::Symmetric, fx, scale);
  EXPECT_LT(std::abs(fx), 1e-12 * scale);
  net(sph::PressureGradientKind::Asymmetric, fx, scale);
  EXPECT_GT(std::abs(fx), 1e-6 * scale);
}

// A jittered lattice above a tilted plane through the origin, normal n into
// the fluid, the boundary particles below it to the kernel depth; velocities
// u = U (d), v = V (d) of the distance d = r . n from the plane. Returns the
// largest deviation of wall_u, wall_v from U, V continued to their
// (negative) distances over the boundary particles at most `depth` h deep
// (and near enough to the fluid to see it).
template <class U, class V>
double wall_velocity_error(sph::WallKind wall, double depth, U&& field_u, V&& field_v) {
  const double dx = 0.02, h = 1.5 * dx, nx = 0.28, ny = 0.96;  // |n| = 1
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.1 * dx, 0.1 * dx);
  std::vector<std::pair<double, double>> fluid, boundary;
  for (int j = -20; j < 20; ++j)
    for (int i = -20; i < 20; ++i) {
      const double x = (i + 0.5) * dx + jitter(rng), y = (j + 0.5) * dx + jitter(rng);
      const double d = x * nx + y * ny;
      if (d > 0) fluid.emplace_back(x, y);
      else if (d > -3 * h) boundary.emplace_back(x, y);
    }
  sph::Particles P;
  sph::place_particles(P, fluid, boundary, kRho0 * dx * dx, kRho0);
  for (int a = 0; a < P.fluid; ++a) {
    P.u[a] = field_u(P.x[a] * nx + P.y[a] * ny);
    P.v[a] = field_v(P.x[a] * nx + P.y[a] * ny);
  }
  sph::Box box;
  box.x0 = box.y0 = -0.5;
  box.x1 = box.y1 = 0.5;
  box.periodic_x = box.periodic_y = false;
  sph::Solid plane;
  plane.nx = nx;
  plane.ny = ny;
  plane.vx = field_u(0.0);
  plane.vy = field_v(0.0);
  sph::SphConfig cfg;
  cfg.wall = wall;
  sph::ForceParams prm = params(1.0, 1e-6);
  prm.h = h;
  auto f = sph::make_force_evaluator(cfg, prm, box, {plane});
  sph::NeighborGrid grid(box, f->support());
  f->evaluate(P, grid);
  double worst = 0;
  for (int b = 0; b < P.boundary(); ++b) {
    const int w = P.fluid + b;
    const double d = P.x[w] * nx + P.y[w] * ny;
    if (d < -depth * h || d < -3 * h + 0.5 * dx) continue;
    worst = std::max({worst, std::abs(P.wall_u[b] - field_u(d)), std::abs(P.wall_v[b] - field_v(d))});
  }
  return worst;
}

TEST(AdamiQuadraticWall, ContinuesLinearAndQuadraticFieldsExactlyToTheBoundaryParticles) {
  const double U0 = 2e-3, S = 0.3, K = 4.0;
  auto linear_u = [&](double d) { return U0 + S * d; };
  auto linear_v = [&](double d) { return -0.5 * S * d; };
  auto curved_u = [&](double d) { return U0 + S * d - K * d * d; };
  auto curved_v = [&](double d) { return 0.7 * S * d + K * d * d; };
  const double scale = S * 0.1;  // the velocities' size over the kernel depth
  EXPECT_LT(wall_velocity_error(sph::WallKind::AdamiQuadratic, 3.0, linear_u, linear_v), 1e-12 * scale);
  // The deepest particles see the fluid at nearly one distance and take the
  // straight line (74); the first h below the wall fits the curvature.
  EXPECT_LT(wall_velocity_error(sph::WallKind::AdamiQuadratic, 1.0, curved_u, curved_v), 1e-11 * scale);
  // Adami's mirror (24) is exact for neither: its error is a fraction of S h.
  EXPECT_GT(wall_velocity_error(sph::WallKind::Adami, 3.0, linear_u, linear_v), 0.05 * S * 0.03);
}

TEST(MorrisWall, DistancesToAFlatWallAndACircle) {
  sph::Box box;
  box.x0 = 0; box.x1 = 10; box.y0 = -5; box.y1 = 5;
  sph::Solid wall;  // y = 0, fluid above
  double da, db;
  // a at (1, 0.5), B at (1.3, -0.7): r_ab = (-0.3, 1.2)
  wall.morris_distances(box, 1.0, 0.5, -0.3, 1.2, da, db);
  EXPECT_DOUBLE_EQ(da, 0.5);
  EXPECT_DOUBLE_EQ(db, 0.7);
  sph::Solid cyl;
  cyl.shape = sph::Solid::Shape::Circle;
  cyl.px = 5; cyl.py = 0; cyl.radius = 2;
  // a at (8, 0): tangent plane x = 7; B at (6, 1): distance 1 inside.
  cyl.morris_distances(box, 8.0, 0.0, 2.0, -1.0, da, db);
  EXPECT_DOUBLE_EQ(da, 1.0);
  EXPECT_DOUBLE_EQ(db, 1.0);
}

// The pair geometry pass skips the minimum image for particles far from the
// periodic edges: summation density on a periodic lattice, shifted so that
// rows sit right at the edges, must be the same for every particle, the
// edge rows' (whose neighbours lie across an edge) and the interior's alike.
TEST(PairGeometry, SummationDensityEqualOnAPeriodicLatticeEdgesIncluded) {
  for (double shift : {0.0, 0.3, 0.999}) {
    Lattice L;
    for (int i = 0; i < L.P.size(); ++i) {
      L.P.x[i] = std::fmod(L.P.x[i] + shift * kDx, L.box.x1);
      L.P.y[i] = std::fmod(L.P.y[i] + 0.5 * shift * kDx, L.box.y1);
    }
    sph::ForceParams prm = params(1.0, 1e-6);
    prm.density = sph::DensityMethod::Summation;
    evaluate(L.P, L.box, sph::PressureGradientKind::Asymmetric, prm);
    const double lo = L.P.rho.minCoeff(), hi = L.P.rho.maxCoeff();
    EXPECT_LT((hi - lo) / lo, 1e-12) << "shift " << shift;
    EXPECT_NEAR(lo, kRho0, 1e-2 * kRho0) << "shift " << shift;  // a full support everywhere
  }
}

}  // namespace
