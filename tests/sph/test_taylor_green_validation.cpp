// The transport-velocity formulation on the Taylor-Green vortex at Re = 100,
// 50 x 50, t = 2 (labelled `validation`: about 15 s a run on one core),
// relative EOS, default p_b = rho0 c^2 (docs/results.md, "Taylor-Green
// vortex", has the table these bounds come from).
#include "taylor_green_run.hpp"

#include <gtest/gtest.h>

namespace {

TEST(TaylorGreenValidation, TransportVelocityDecaysAtTheViscousRateOnAPerturbedLattice) {
  // Measured 0.0076 here, 0.0066 in the solver's summary, which also samples
  // t = 0 (without regularisation 0.14).
  const TaylorGreenErrors e = run_taylor_green(
      {"initial.perturbation=0.1", "sph.eos=relative", "sph.regularisation=transport_velocity"});
  EXPECT_LT(e.decay, 0.015);
  EXPECT_LT(e.velocity, 0.04);
}

TEST(TaylorGreenValidation, TransportVelocityOnTheSquareLatticeBeatsNone) {
  // Measured 0.25 against 1.80 without regularisation: better, not yet 1 %.
  const TaylorGreenErrors tv = run_taylor_green({"sph.eos=relative", "sph.regularisation=transport_velocity"});
  const TaylorGreenErrors none = run_taylor_green({"sph.eos=relative"});
  EXPECT_LT(tv.decay, 0.35);
  EXPECT_GT(none.decay, 1.0);
}

}  // namespace
