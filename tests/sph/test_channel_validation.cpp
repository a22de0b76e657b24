// Validation at Morris's 50 particles across (labelled `validation`: about a
// minute each). Tolerance 1 % Linf relative; Morris reports 0.7 % (Poiseuille)
// and 0.5 % (Couette).
#include "channel_run.hpp"

#include <gtest/gtest.h>

namespace {

TEST(Validation, Poiseuille50AcrossSteady) {
  EXPECT_LT(run_channel("poiseuille", {}).linf_rel, 0.01);
}
TEST(Validation, Poiseuille50AcrossEarly) {
  EXPECT_LT(run_channel("poiseuille", {"time.t_end=0.05"}).linf_rel, 0.01);
}
TEST(Validation, Couette50AcrossSteady) {
  EXPECT_LT(run_channel("couette", {}).linf_rel, 0.01);
}
TEST(Validation, Couette50AcrossEarly) {
  EXPECT_LT(run_channel("couette", {"time.t_end=0.05"}).linf_rel, 0.01);
}

}  // namespace
