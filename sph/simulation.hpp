// A run of one case: its particles, the force evaluation chosen from the
// config, the integrator and the clock. No I/O; the solver node drives it.
#pragma once

#include "sph/cases.hpp"
#include "sph/config.hpp"
#include "sph/diagnostics.hpp"
#include "sph/exact.hpp"
#include "sph/forces.hpp"
#include "sph/integrator.hpp"
#include "sph/profile.hpp"
#include "sph/time_step.hpp"

#include <memory>
#include <optional>

namespace sph {

class Simulation {
 public:
  explicit Simulation(const Config& config);

  // One time step; the last one is shortened to land on t_end.
  void advance();
  bool finished() const { return t_ >= config_.time.t_end; }

  double time() const { return t_; }
  long step() const { return step_; }
  double last_dt() const { return last_dt_; }
  // The step the next advance() will take [s].
  double next_dt() const;

  const Config& config() const { return config_; }
  const CaseSetup& setup() const { return setup_; }
  const Particles& particles() const { return setup_.particles; }
  double sound_speed() const { return c_; }

  Diagnostics diagnostics() const;
  // Channel cases: binned profile with the exact values at the current time.
  std::optional<Profile> profile() const;

 private:
  void evaluate(Particles& particles);

  Config config_;
  CaseSetup setup_;
  double c_;
  std::unique_ptr<ForceEvaluator> forces_;
  std::unique_ptr<NeighborGrid> grid_;
  ModifiedEuler integrator_;
  std::optional<ChannelExact> exact_;
  double t_ = 0, last_dt_ = 0, max_accel_ = 0;
  long step_ = 0;
};

}  // namespace sph
