// The implicit viscous step against the explicit one on the runs of issue
// 13 (labelled `validation`: the explicit Poiseuille at 100 across takes a
// minute or two on one core). Steps to steady as bench/time_to_steady.hpp
// defines them; the figures are in docs/performance.md, "Time to steady
// state".
#include "bench/time_to_steady.hpp"

#include <gtest/gtest.h>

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

}  // namespace
