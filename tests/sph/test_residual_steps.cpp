// The residual (h |sum_b (m_b/rho_b) grad_a W_ab|) and grad_cx, grad_cy are
// filled on the steps that read them (Simulation::advance): the diagnostics
// steps and the last, or every step with shifting. On those steps they must
// equal, bit for bit, a run that fills them every step, and the flow itself
// must not change at all.
#include "sph/simulation.hpp"

#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

namespace {

sph::Config load(const std::string& file, std::vector<std::string> overrides) {
  return sph::Config::load(std::string(SPHLCM_SOURCE_DIR) + "/config/" + file, overrides);
}

std::string exact(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

bool same(const Eigen::ArrayXd& a, const Eigen::ArrayXd& b) {
  return a.size() == b.size() && (a == b).all();
}

// Steps a run filling the residual every step (diagnostics_every = 1) and
// one filling it every `every` steps side by side to the end.
void compare(const std::string& file, std::vector<std::string> overrides, int every, bool every_step) {
  // A fixed dt and a t_end between steps: the last step is a shortened one
  // that is not a diagnostics step.
  sph::Simulation probe(load(file, overrides));
  const double dt = probe.next_dt();
  overrides.push_back("time.dt=" + exact(dt));
  overrides.push_back("time.t_end=" + exact(12.5 * dt));
  overrides.push_back("output.diagnostics_every=1");
  sph::Simulation all(load(file, overrides));
  overrides.back() = "output.diagnostics_every=" + std::to_string(every);
  sph::Simulation some(load(file, overrides));
  ASSERT_GT(all.particles().residual.maxCoeff(), 0.0);  // filled at the start, and not trivially zero
  Eigen::ArrayXd kept = some.particles().residual;
  int steps = 0;
  while (!all.finished()) {
    all.advance();
    some.advance();
    ++steps;
    const sph::Particles &A = all.particles(), &S = some.particles();
    ASSERT_TRUE(same(A.x, S.x) && same(A.y, S.y) && same(A.u, S.u) && same(A.v, S.v) && same(A.rho, S.rho))
        << "step " << steps;
    const bool filled = every_step || steps % every == 0 || all.finished();
    if (filled) {
      EXPECT_TRUE(same(A.residual, S.residual) && same(A.grad_cx, S.grad_cx) && same(A.grad_cy, S.grad_cy))
          << "step " << steps;
      kept = S.residual;
    } else {
      EXPECT_TRUE(same(S.residual, kept)) << "step " << steps << ": filled off a diagnostics step";
      EXPECT_FALSE(same(A.residual, S.residual)) << "step " << steps;  // the flow moved since
    }
  }
  EXPECT_TRUE(some.finished());
  EXPECT_EQ(steps, 13);
  EXPECT_EQ(all.diagnostics().residual_max, some.diagnostics().residual_max);
}

TEST(ResidualSteps, FilledOnDiagnosticsStepsAndTheLastAsIfEveryStep) {
  compare("poiseuille.yaml", {"geometry.particles_across=20"}, 5, false);
}

TEST(ResidualSteps, FilledEveryStepWithShifting) {
  compare("cavity.yaml", {"geometry.particles_across=20"}, 5, true);
}

}  // namespace
