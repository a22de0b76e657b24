// Modified Euler (explicit midpoint) predictor-corrector:
//   predictor: q* = q^n + dt/2 f(q^n)
//   corrector: q^{n+1} = q^n + dt f(q*)
// with q = (r, v, rho); rho is integrated only for continuity density.
// Boundary particles move with their solid's velocity. Two evaluations a
// step; the scratch arrays are sized once.
#pragma once

#include "sph/domain.hpp"
#include "sph/particles.hpp"

#include <Eigen/Core>

#include <functional>

namespace sph {

class ModifiedEuler {
 public:
  // `evaluate` refreshes the derived fields (ax, ay, drho, ...) from the state.
  using Evaluate = std::function<void(Particles&)>;

  ModifiedEuler(const Box& box, bool integrate_density) : box_(box), density_(integrate_density) {}

  // Advances by dt. On entry the derived fields must belong to the current
  // state; on exit they belong to the new one (evaluate is called last).
  void step(Particles& particles, double dt, const Evaluate& evaluate);

 private:
  void save(const Particles& P);
  void wrap(Particles& P) const;

  Box box_;
  bool density_;
  Eigen::ArrayXd x0_, y0_, u0_, v0_, rho0_;
};

}  // namespace sph
