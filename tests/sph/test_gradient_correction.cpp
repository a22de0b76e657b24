// sph.gradient_correction: bonet_lok (sph/gradient_correction.hpp,
// docs/physics.md sec. 26) against exact fields on disordered particle sets:
// a uniform pressure gives no force and a linear pressure its exact gradient
// in every pressure-gradient form, in the open and next to a wall, where the
// plain kernel gradient does neither.
#include "sph/cases/lattice_rows.hpp"
#include "sph/forces.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

namespace {

constexpr double kRho0 = 1000;
constexpr double kDx = 0.025;
constexpr double kC = 1.0;  // m/s: p = c^2 rho = 1000 Pa, a large background

sph::ForceParams params(bool corrected) {
  sph::ForceParams p;
  p.h = 1.5 * kDx;
  p.nu = 1e-6;
  p.rho0 = kRho0;
  p.eos = sph::Eos{sph::EosKind::Absolute, kC * kC, kRho0, 0};
  p.density = sph::DensityMethod::Continuity;  // keep the density field we set
  p.gradient_correction = corrected;
  return p;
}

// A 40 x 40 lattice on [0, 1]^2 jittered by up to 0.2 dx, with the boundary
// particles of `plane` (none when absent) below its line through the centre.
struct Patch {
  sph::Particles P;
  sph::Box box;
  std::vector<sph::Solid> solids;
  explicit Patch(bool wall) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> jitter(-0.2 * kDx, 0.2 * kDx);
    const double nx = 0.28, ny = 0.96;  // the wall's normal into the fluid
    std::vector<std::pair<double, double>> fluid, boundary;
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 40; ++i) {
        const double x = (i + 0.5) * kDx + jitter(rng), y = (j + 0.5) * kDx + jitter(rng);
        const double d = (x - 0.5) * nx + (y - 0.5) * ny;
        if (!wall || d > 0) fluid.emplace_back(x, y);
        else boundary.emplace_back(x, y);
      }
    sph::place_particles(P, fluid, boundary, kRho0 * kDx * kDx, kRho0);
    box.x0 = box.y0 = -0.5;
    box.x1 = box.y1 = 1.5;
    box.periodic_x = box.periodic_y = false;
    if (wall) {
      sph::Solid plane;
      plane.nx = nx;
      plane.ny = ny;
      plane.px = plane.py = 0.5;
      solids.push_back(plane);
    }
  }
  // Fluid particles whose kernel support lies inside the patch.
  bool interior(int a) const {
    const double margin = 3 * 1.5 * kDx + kDx;
    return P.x[a] > margin && P.x[a] < 1 - margin && P.y[a] > margin && P.y[a] < 1 - margin;
  }
  void evaluate(sph::PressureGradientKind pg, bool corrected) {
    sph::SphConfig cfg;
    cfg.pressure_gradient = pg;
    cfg.wall = sph::WallKind::Adami;
    auto f = sph::make_force_evaluator(cfg, params(corrected), box, solids);
    sph::NeighborGrid grid(box, f->support());
    f->evaluate(P, grid);
  }
};

// The largest |a - exact| over the interior fluid particles.
template <class Exact>
double worst_error(const Patch& patch, Exact&& exact) {
  double worst = 0;
  for (int a = 0; a < patch.P.fluid; ++a) {
    if (!patch.interior(a)) continue;
    const auto [ex, ey] = exact(a);
    worst = std::max({worst, std::abs(patch.P.ax[a] - ex), std::abs(patch.P.ay[a] - ey)});
  }
  return worst;
}

class GradientCorrection : public testing::TestWithParam<sph::PressureGradientKind> {};

TEST_P(GradientCorrection, UniformPressureGivesNoForceInTheOpenAndNextToAWall) {
  const double scale = kC * kC / (1.5 * kDx);  // p / (rho h): one h's worth of the background
  for (bool wall : {false, true}) {
    Patch patch(wall);  // uniform rho0, so p = c^2 rho0 everywhere (the wall copies it)
    patch.evaluate(GetParam(), true);
    EXPECT_LT(worst_error(patch, [](int) { return std::pair{0.0, 0.0}; }), 1e-11 * scale) << "wall " << wall;
    if (GetParam() != sph::PressureGradientKind::Difference) {
      patch.evaluate(GetParam(), false);  // the plain gradient: the B term of (15) is a force
      EXPECT_GT(worst_error(patch, [](int) { return std::pair{0.0, 0.0}; }), 1e-3 * scale) << "wall " << wall;
    }
  }
}

TEST_P(GradientCorrection, LinearPressureGetsItsExactGradient) {
  // rho = rho0 (1 + e (x + y/2)), m = rho dx^2: p = c^2 rho is linear and
  // -(1/rho) grad p = -c^2 rho0 e (1, 1/2) / rho_a, exact for all three forms
  // with the correction (docs/physics.md eq. (84)).
  const double e = 1e-2;
  Patch patch(false);
  for (int a = 0; a < patch.P.size(); ++a) {
    patch.P.rho[a] = kRho0 * (1 + e * (patch.P.x[a] + 0.5 * patch.P.y[a]));
    patch.P.m[a] = patch.P.rho[a] * kDx * kDx;
  }
  auto exact = [&](int a) {
    const double g = -kC * kC * kRho0 * e / patch.P.rho[a];
    return std::pair{g, 0.5 * g};
  };
  const double scale = kC * kC * e;
  patch.evaluate(GetParam(), true);
  EXPECT_LT(worst_error(patch, exact), 1e-9 * scale);
  patch.evaluate(GetParam(), false);
  EXPECT_GT(worst_error(patch, exact), 1e-2 * scale);
}

INSTANTIATE_TEST_SUITE_P(AllForms, GradientCorrection,
                         testing::Values(sph::PressureGradientKind::Symmetric,
                                         sph::PressureGradientKind::Asymmetric,
                                         sph::PressureGradientKind::Difference));

TEST(GradientCorrectionLattice, KeepsTheSineGradientOfAPerfectLatticeWithinItsDiscretisationError) {
  // On a perfect periodic lattice the plain gradient is consistent but for
  // the lattice sum of its second moment; the correction makes that exact,
  // so the sine-density gradient stays within its discretisation error and
  // comes closer to the exact one.
  sph::Particles P;
  const int n = 40;
  P.resize(n * n, 0);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      P.x[j * n + i] = (i + 0.5) * kDx;
      P.y[j * n + i] = (j + 0.5) * kDx;
    }
  P.m.setConstant(kRho0 * kDx * kDx);
  sph::Box box;
  box.x0 = box.y0 = 0;
  box.x1 = box.y1 = n * kDx;
  box.periodic_x = box.periodic_y = true;
  const double e = 1e-3, k = 2 * M_PI;
  for (int a = 0; a < P.size(); ++a) P.rho[a] = kRho0 * (1 + e * std::sin(k * P.x[a]));
  auto run = [&](bool corrected) {
    sph::Particles Q = P;
    sph::SphConfig cfg;
    cfg.pressure_gradient = sph::PressureGradientKind::Asymmetric;
    auto f = sph::make_force_evaluator(cfg, params(corrected), box, {});
    sph::NeighborGrid grid(box, f->support());
    f->evaluate(Q, grid);
    return Q;
  };
  const sph::Particles plain = run(false), corrected = run(true);
  const double scale = kC * kC * e * k;
  double plain_err = 0, corrected_err = 0;
  for (int a = 0; a < P.size(); ++a) {
    const double exact = -kC * kC * kRho0 * e * k * std::cos(k * P.x[a]) / P.rho[a];
    plain_err = std::max(plain_err, std::abs(plain.ax[a] - exact));
    corrected_err = std::max(corrected_err, std::abs(corrected.ax[a] - exact));
    EXPECT_NEAR(corrected.ay[a], 0.0, 1e-9 * scale);
  }
  EXPECT_LT(corrected_err, 0.02 * scale);  // kh = 0.24, as without it
  EXPECT_LT(corrected_err, plain_err);     // the correction renormalises the kernel's second moment
}

}  // namespace
