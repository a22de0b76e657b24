// Validation at Morris's 50 particles across with the shipped defaults
// (labelled `validation`: about a minute each on a free core), and the
// order of convergence with resolution. Issue 11's targets: Linf <= 0.1 %
// (Poiseuille) and <= 0.02 % (Couette) at 50 across, <= 0.03 % (Poiseuille)
// at 100; docs/validation.md, "Channel convergence", has the measured values.
#include "channel_run.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

TEST(Validation, Poiseuille50AcrossSteady) {
  EXPECT_LT(run_channel("poiseuille", {}).linf_rel, 0.001);
}
// Issue 11's target at 100 across, Linf <= 0.03 % (about 4 min of a core).
TEST(Validation, Poiseuille100AcrossSteady) {
  EXPECT_LT(run_channel("poiseuille", {"geometry.particles_across=100"}).linf_rel, 0.0003);
}
TEST(Validation, Poiseuille50AcrossEarly) {
  EXPECT_LT(run_channel("poiseuille", {"time.t_end=0.05"}).linf_rel, 0.0015);
}
TEST(Validation, Couette50AcrossSteady) {
  EXPECT_LT(run_channel("couette", {}).linf_rel, 0.0002);
}
TEST(Validation, Couette50AcrossEarly) {
  EXPECT_LT(run_channel("couette", {"time.t_end=0.05"}).linf_rel, 0.001);
}

// At t = 0.05 s the transient's error is the discretisation's, and halving
// the spacing divides it by about four (measured order 1.93 from 25 to 50
// across, 1.97 from 50 to 100). At steady state the order is 2.05 from 25 to
// 50 and the error then meets a floor of about 3e-7 of the peak
// (docs/validation.md), so the order is asserted early.
TEST(Validation, PoiseuilleConvergesAtSecondOrder) {
  const double e25 = run_channel("poiseuille", {"geometry.particles_across=25", "time.t_end=0.05"}).linf_rel;
  const double e50 = run_channel("poiseuille", {"geometry.particles_across=50", "time.t_end=0.05"}).linf_rel;
  EXPECT_GT(std::log2(e25 / e50), 1.7) << "Linf " << e25 << " at 25 across, " << e50 << " at 50";
}

}  // namespace
