// Taylor-Green test runs: run_taylor_green runs config/taylor_green.yaml
// with overrides to t_end, sampling as the solver's diagnostics do (every
// output.diagnostics_every steps and the last one), and returns
// decay_rate_error, l1_velocity and l1_pressure (docs/physics.md eqs.
// (46)-(48)); momentum_drift runs a simulation to its end and returns how
// far its total momentum moved, against sum m |v| at the start.
#pragma once

#include "sph/simulation.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

struct TaylorGreenErrors {
  double decay = NAN, velocity = NAN, pressure = NAN;
};

inline double taylor_green_scalar(const sph::Scalars& s, const std::string& name) {
  for (const auto& [key, value] : s)
    if (key == name) return value;
  return NAN;
}

inline double momentum_drift(sph::Simulation& sim) {
  auto momentum = [&](double& px, double& py) {
    const sph::Particles& P = sim.particles();
    px = (P.m * P.u).sum();
    py = (P.m * P.v).sum();
    return (P.m * (P.u.square() + P.v.square()).sqrt()).sum();
  };
  double px0, py0, px1, py1;
  const double scale = momentum(px0, py0);
  while (!sim.finished()) sim.advance();
  (void)momentum(px1, py1);
  return std::hypot(px1 - px0, py1 - py0) / scale;
}

inline TaylorGreenErrors run_taylor_green(const std::vector<std::string>& overrides) {
  sph::Simulation sim(sph::Config::load(std::string(SPHLCM_SOURCE_DIR) + "/config/taylor_green.yaml", overrides));
  const long every = sim.config().output.diagnostics_every;
  sph::History history;
  while (!sim.finished()) {
    sim.advance();
    if (sim.step() % every == 0 || sim.finished()) history.add(sim.time(), sim.measure().scalars);
  }
  sph::Scalars run;
  sim.case_unit().summarise(sim.config(), history, run);
  const sph::Scalars now = sim.measure().scalars;
  const TaylorGreenErrors e{taylor_green_scalar(run, "decay_rate_error"), taylor_green_scalar(now, "l1_velocity"),
                            taylor_green_scalar(now, "l1_pressure")};
  std::printf("decay_rate_error %.4f l1_velocity %.4f l1_pressure %.4f\n", e.decay, e.velocity, e.pressure);
  return e;
}
