// The implicit viscous step against the explicit one on the runs of issue
// 13 (labelled `validation`: the explicit Poiseuille at 100 across takes a
// minute or two on one core). Steps to steady as bench/time_to_steady.hpp
// defines them; the figures are in docs/performance.md, "Time to steady
// state".
#include "bench/time_to_steady.hpp"
#include "sph/lattice_flow.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

namespace {

bench::SteadyRun run(const std::string& name, std::vector<std::string> overrides, int every, double tolerance) {
  return bench::run_to_steady(
      sph::Config::load(std::string(SPHLCM_SOURCE_DIR) + "/config/" + name + ".yaml", overrides), every, tolerance);
}

// Linf against the exact steady profile within 1 %: >= 10 times fewer steps,
// and the steady Linf no more than 0.05 percentage points above explicit's,
// with the shipped channel config (sph.wall: adami_quadratic, whose fit the
// implicit step takes inside its operator: docs/physics.md eqs. (85)-(88)).
TEST(ImplicitViscosityValidation, Poiseuille50And100AcrossSteadyInTenTimesFewerSteps) {
  for (const char* across : {"geometry.particles_across=50", "geometry.particles_across=100"}) {
    const auto ex = run("poiseuille", {across}, 20, 0.01);
    const auto im = run("poiseuille", {across, "time.viscous=implicit"}, 5, 0.01);
    ASSERT_GE(ex.steady_step, 0) << across;
    ASSERT_GE(im.steady_step, 0) << across;
    EXPECT_GE(ex.steady_step, 10 * im.steady_step) << across;
    EXPECT_LE(im.final_value, ex.final_value + 5e-4) << across;
    EXPECT_LE(im.cg.max_residual, 1e-8) << across;
  }
}

// The lattice flux within 0.5 % of its value at t_end (40 s, many viscous
// and sound-crossing times), the error of the steady flux against Sangani &
// Acrivos's Stokes value (docs/physics.md eq. (42)) no more than 0.05
// percentage points above explicit's. The shipped Re = 0.03 lattice's
// acoustic limit is only 2.2 times its viscous one, so there the step count
// falls by no more than that; with nu ten times larger (Re = 3.3e-4, the
// rest shipped) the limits are 22 times apart and the implicit step must
// reach the flux in >= 10 times fewer steps. Both rely on the transport
// velocity's step being capped at the explicit viscous limit
// (sph::Simulation::transport_step): with the implicit dt itself the
// steady flux moved by 0.5 %.
TEST(ImplicitViscosityValidation, LatticeFluxAsExplicitsAndInTenTimesFewerStepsAtVeryLowRe) {
  struct Case {
    std::vector<std::string> overrides;
    double nu;
    double fewer_steps;  // explicit steps to steady / implicit's, at least
  };
  for (const Case& c : {Case{{"time.t_end=40"}, 1e-4, 2.0}, Case{{"time.t_end=40", "fluid.nu=1e-3"}, 1e-3, 10.0}}) {
    std::vector<std::string> implicit = c.overrides;
    implicit.push_back("time.viscous=implicit");
    const auto ex = run("cylinder_lattice_re003", c.overrides, 20, 0.005);
    const auto im = run("cylinder_lattice_re003", implicit, 2, 0.005);
    const std::string what = "nu " + std::to_string(c.nu);
    ASSERT_GE(ex.steady_step, 0) << what;
    ASSERT_GE(im.steady_step, 0) << what;
    EXPECT_GE(ex.steady_step, c.fewer_steps * im.steady_step) << what;
    const double L = 0.1, a = 0.02, F = 5e-5;  // config/cylinder_lattice_re003.yaml
    const double u_sa = F * L * L / (c.nu * sph::sangani_acrivos_drag(M_PI * a * a / (L * L)));
    EXPECT_LE(std::abs(im.final_value / u_sa - 1.0), std::abs(ex.final_value / u_sa - 1.0) + 5e-4) << what;
    EXPECT_LE(im.cg.max_residual, 1e-8) << what;
  }
}

}  // namespace
