// A run of one case: its particles, the force evaluation chosen from the
// config, the integrator and the clock. No I/O; the solver node drives it.
#pragma once

#include "sph/case.hpp"
#include "sph/cell_reorder.hpp"
#include "sph/config.hpp"
#include "sph/diagnostics.hpp"
#include "sph/forces.hpp"
#include "sph/integrator.hpp"
#include "sph/time_step.hpp"

#include <memory>
#include <optional>
#include <stdexcept>

namespace sph {

// The implicit viscous step's linear solve (conjugate gradients; BiCGSTAB
// with sph.wall: adami_quadratic) did not converge
// (time.viscous_tolerance within time.viscous_max_iterations).
class ViscousSolveError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Conjugate-gradient iterations of the implicit viscous steps so far.
struct ViscousStats {
  long solves = 0;
  long iterations = 0;
  int max_iterations = 0;       // most in one step
  double max_residual = 0.0;    // largest final relative residual [-]
  double mean_iterations() const { return solves > 0 ? double(iterations) / double(solves) : 0.0; }
};

// What a run resumed at a step needs besides its config: the clock, the
// primary fields of every particle in the run's order at that step
// (sph.reorder_every permutes the fluid particles), the largest acceleration
// of the last evaluation (it sets the next step; the leapfrog evaluates at
// half steps), the neighbour lists' skin (adaptive with sph.skin: adaptive)
// and the implicit viscous step's acceleration, which is lagged a step
// (sph/implicit_viscosity.hpp).
struct RestartState {
  long step = 0;
  double t = 0, last_dt = 0, max_acceleration = 0;
  double skin = 0;  // [m]; 0: the config's initial skin
  Eigen::ArrayXd x, y, u, v, rho, m;
  Eigen::ArrayXd visc_ax, visc_ay;  // empty: zero
};

class Simulation {
 public:
  explicit Simulation(const Config& config);

  // One time step; the last one is shortened to land on t_end. The
  // particles' residual and grad_cx, grad_cy (the sum of (m_b/rho_b) grad_a
  // W_ab) are filled on the steps that read them: every step with
  // sph.regularisation: shifting, else the diagnostics steps (a multiple of
  // output.diagnostics_every) and the last; between those they keep the
  // values of the latest such step. With time.viscous: implicit, throws
  // ViscousSolveError if the viscous solve does not converge (the state is
  // then the step's, unfinished).
  void advance();
  bool finished() const { return t_ >= config_.time.t_end; }

  double time() const { return t_; }
  long step() const { return step_; }
  double last_dt() const { return last_dt_; }
  // Largest fluid acceleration of the last evaluation [m/s^2] (checkpoints).
  double max_acceleration() const { return max_accel_; }
  // The step the next advance() will take [s].
  double next_dt() const;

  const Config& config() const { return config_; }
  const CaseSetup& setup() const { return setup_; }
  const Particles& particles() const { return setup_.particles; }
  double sound_speed() const { return c_; }
  // Kernel support radius [m].
  double support() const { return forces_->support(); }

  // Restart from a saved state (a checkpoint, restart_state()): rebuilds the
  // neighbour lists with the saved skin, as the step that saved it did (see
  // advance()), evaluates once to refresh the derived fields and restores the
  // implicit viscous step's acceleration, so the run continues bit for bit.
  // Throws std::invalid_argument if the sizes do not match the case.
  void restore(const RestartState& s);
  // The state at this step that restore() needs.
  RestartState restart_state() const;
  // True when the step just taken is a checkpoint step (output.checkpoint_every).
  bool at_checkpoint_step() const;

  // Neighbour-list builds so far, reorders by cell (each builds) so far (tests).
  long neighbor_list_builds() const { return grid_->builds(); }
  // The neighbour lists' skin policy (sph.skin, sph.skin_fraction) and
  // their current skin [m] (benchmarks time rebuilds of the run's own lists).
  NeighborGrid::Skin neighbor_skin_policy() const;
  double neighbor_skin() const { return grid_->skin(); }
  // The share of fluid particles out of cell order at the last list rebuild
  // (NeighborGrid::out_of_order()), and the share past which the next step
  // reorders them before sph.reorder_every.
  double out_of_order() const { return grid_->out_of_order(); }
  static constexpr double kReorderOutOfOrder = 0.05;
  long reorders() const { return reorders_; }
  // The implicit viscous steps so far (time.viscous: implicit; zero otherwise).
  const ViscousStats& viscous_stats() const { return viscous_; }

  Diagnostics diagnostics() const;
  // What the case measures now (sph/case.hpp): its profile and scalars.
  Measures measure() const;
  const Case& case_unit() const { return case_; }

 private:
  void evaluate(Particles& particles);
  // Whether the next step, the run's last or not, fills the residual (see advance()).
  bool fills_residual(bool last) const;
  // The transport velocity's step (sph/transport_velocity.hpp, v~ - v =
  // (tau/2) a_b): dt, but at most the explicit viscous limit 0.125 h^2 / nu,
  // so the implicit viscous step, whose dt exceeds it, regularises the
  // particles as the explicit scheme does and shares its steady state
  // (docs/physics.md sec. 22). The identity for explicit runs.
  double transport_step(double dt) const;
  // The implicit viscous step at the end of a step (docs/physics.md sec. 22).
  void viscous_step(Particles& particles, double dt);
  // Sorts the fluid particles by cell (sph.reorder_every) and rebuilds the lists.
  void reorder_by_cell();

  Config config_;
  const Case& case_;
  CaseSetup setup_;
  double c_;
  std::unique_ptr<ForceEvaluator> forces_;
  std::unique_ptr<NeighborGrid> grid_;
  std::unique_ptr<Integrator> integrator_;
  CellReorder reorder_;
  double t_ = 0, last_dt_ = 0, max_accel_ = 0;
  long step_ = 0;
  long reorders_ = 0;
  ViscousStats viscous_;
};

}  // namespace sph
