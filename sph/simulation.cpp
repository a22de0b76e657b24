#include "sph/simulation.hpp"

#include "sph/parallel.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace sph {

namespace {
ForceParams force_params(const Config& c, double h, double sound_speed) {
  ForceParams p;
  p.h = h;
  p.nu = c.fluid.nu;
  p.rho0 = c.fluid.rho0;
  p.gx = c.forcing.body_force;
  p.gy = c.custom.body_force_y;  // 0 but in the described case
  p.beta_max = c.sph.beta_max;
  p.viscosity_eta = c.sph.viscosity_eta;
  p.eos = Eos{c.sph.eos, sound_speed * sound_speed, c.fluid.rho0, c.sph.background_pressure};
  p.density = c.sph.density;
  p.transport_velocity = c.sph.regularisation == RegularisationKind::TransportVelocity;
  p.transport_pressure = c.resolved_transport_pressure();
  p.explicit_viscosity = c.time.viscous == ViscousKind::Explicit;
  p.gradient_correction = c.sph.gradient_correction == GradientCorrectionKind::BonetLok;
  return p;
}
// The primary fields a restart carries: RestartState's member and Particles'.
struct PrimaryField {
  Eigen::ArrayXd RestartState::*saved;
  Eigen::ArrayXd Particles::*particles;
};
constexpr PrimaryField kPrimaryFields[] = {{&RestartState::x, &Particles::x},   {&RestartState::y, &Particles::y},
                                           {&RestartState::u, &Particles::u},   {&RestartState::v, &Particles::v},
                                           {&RestartState::rho, &Particles::rho}, {&RestartState::m, &Particles::m}};
std::optional<ParticleShifting> shifting(const Config& c, double h) {
  if (c.sph.regularisation != RegularisationKind::Shifting) return std::nullopt;
  return ParticleShifting{c.sph.shifting_coefficient, h};
}
}  // namespace

Simulation::Simulation(const Config& config)
    : config_(config),
      case_(case_of(config)),
      setup_(case_.build(config)),
      c_(config.resolved_sound_speed()),
      integrator_(make_integrator(config.time.integrator, setup_.box,
                                  config.sph.density == DensityMethod::Continuity, shifting(config, setup_.h),
                                  config.sph.regularisation == RegularisationKind::TransportVelocity)) {
  config_.sph.sound_speed = c_;  // the resolved config names the c in use
  if (config_.sph.regularisation == RegularisationKind::TransportVelocity)
    config_.sph.transport_pressure = config_.resolved_transport_pressure();  // and the p_b
  forces_ = make_force_evaluator(config_.sph, force_params(config_, setup_.h, c_), setup_.box,
                                 setup_.solids);
  grid_ = std::make_unique<NeighborGrid>(setup_.box, forces_->support(), neighbor_skin_policy());
  if (config_.sph.reorder_every > 0) reorder_by_cell();
  evaluate(setup_.particles);
  if (config_.time.dt) {
    const bool implicit = config_.time.viscous == ViscousKind::Implicit;
    const auto limits = time_step_limits(setup_.h, c_, config_.fluid.nu, max_accel_, implicit);
    if (*config_.time.dt > limits.smallest())
      throw schema::KeyError("time.dt", std::to_string(*config_.time.dt) +
                        " s exceeds the stability limit " + std::to_string(limits.smallest()) +
                        (implicit ? " s (min of 0.25 h/c, 0.25 sqrt(h/|f|); time.viscous: implicit)"
                                  : " s (min of 0.25 h/c, 0.25 sqrt(h/|f|), 0.125 h^2/nu)"));
  }
}

NeighborGrid::Skin Simulation::neighbor_skin_policy() const {
  NeighborGrid::Skin skin;
  skin.fraction = config_.sph.skin_fraction;
  skin.adaptive = config_.sph.skin == SkinKind::Adaptive;
  return skin;
}

void Simulation::evaluate(Particles& P) {
  forces_->evaluate(P, *grid_);
  const double *ax = P.ax.data(), *ay = P.ay.data();
  max_accel_ = std::sqrt(max_over_particle_blocks(P.fluid, P.fluid, [&](int lo, int hi) {
    double most = 0.0;
    for (int a = lo; a < hi; ++a) most = std::max(most, ax[a] * ax[a] + ay[a] * ay[a]);
    return most;
  }));
}

double Simulation::transport_step(double dt) const {
  return std::min(dt, time_step_limits(setup_.h, c_, config_.fluid.nu, 0.0).viscous);
}

double Simulation::next_dt() const {
  const bool implicit = config_.time.viscous == ViscousKind::Implicit;
  double dt = config_.time.dt
                  ? *config_.time.dt
                  : time_step_limits(setup_.h, c_, config_.fluid.nu, max_accel_, implicit).smallest();
  const double remaining = config_.time.t_end - t_;
  // Land exactly on t_end, never leaving a sliver of a step.
  if (dt >= remaining * (1.0 - 1e-9)) dt = remaining;
  return dt;
}

void Simulation::reorder_by_cell() {
  Particles& P = setup_.particles;
  reorder_.apply(P, *grid_);
  grid_->build(P.x, P.y, P.fluid);
  ++reorders_;
}

bool Simulation::fills_residual(bool last) const {
  return config_.sph.regularisation == RegularisationKind::Shifting || last ||
         (step_ + 1) % config_.output.diagnostics_every == 0;
}

void Simulation::advance() {
  // Between steps, so no integrator holds per-particle state: a function of
  // the step count and the positions, which a resumed run repeats.
  // Every sph.reorder_every steps, and sooner once the last rebuild found
  // more than kReorderOutOfOrder of the fluid particles out of cell order:
  // a fast flow mixes them within a few hundred steps, and then the rebuild
  // builds most rows one at a time instead of two (docs/performance.md).
  const int r = config_.sph.reorder_every;
  if (r > 0 && step_ > 0 && (step_ % r == 0 || grid_->out_of_order() > kReorderOutOfOrder)) reorder_by_cell();
  const double dt = next_dt();
  // A checkpoint step ends with neighbour lists built at its final
  // positions, the lists a run resumed from its checkpoint starts with: sums
  // then run in the same order in both, and the resumed run stays
  // bit-identical. An integrator that evaluates the final state gets them
  // before that evaluation, as the resumed run's first evaluation does.
  const long k = config_.output.checkpoint_every;
  const bool rebuild = k > 0 && (step_ + 1) % k == 0;
  const bool ends_evaluated = integrator_->ends_evaluated();
  const int last_call = integrator_->evaluations_per_step();
  int calls = 0;
  Particles& P = setup_.particles;
  forces_->set_transport_step(transport_step(dt));
  const bool last = config_.time.t_end - t_ == dt;  // next_dt() lands it exactly on t_end
  forces_->set_residual(fills_residual(last));
  const bool implicit = config_.time.viscous == ViscousKind::Implicit;
  if (implicit) forces_->lag_walls(P, *grid_);  // v_w of the step's start (sph/implicit_viscosity.hpp)
  integrator_->step(P, dt, [&](Particles& Q) {
    if (rebuild && ends_evaluated && ++calls == last_call) grid_->build(Q.x, Q.y, Q.fluid);
    evaluate(Q);
  });
  forces_->set_residual(true);  // restore() and the callers' own evaluations fill it
  if (implicit) viscous_step(P, dt);  // may throw: after the reset
  if (rebuild && !ends_evaluated) grid_->build(P.x, P.y, P.fluid);
  last_dt_ = dt;
  ++step_;
  t_ = last ? config_.time.t_end : t_ + dt;
}

void Simulation::viscous_step(Particles& P, double dt) {
  const TimeConfig& c = config_.time;
  const ViscousSolve s = forces_->viscous_step(P, *grid_, dt, c.viscous_theta, c.viscous_tolerance,
                                                 c.viscous_max_iterations);
  ++viscous_.solves;
  viscous_.iterations += s.iterations;
  viscous_.max_iterations = std::max(viscous_.max_iterations, s.iterations);
  viscous_.max_residual = std::max(viscous_.max_residual, s.residual);
  if (!s.converged) {
    char text[256];
    std::snprintf(text, sizeof text,
                  "implicit viscous step %ld: the linear solver left a relative residual of %.3g after %d "
                  "iterations (time.viscous_tolerance %g, time.viscous_max_iterations %d)",
                  step_ + 1, s.residual, s.iterations, c.viscous_tolerance, c.viscous_max_iterations);
    throw ViscousSolveError(text);
  }
}

bool Simulation::at_checkpoint_step() const {
  const long k = config_.output.checkpoint_every;
  return k > 0 && step_ > 0 && step_ % k == 0;
}

void Simulation::restore(const RestartState& s) {
  Particles& P = setup_.particles;
  const Eigen::Index n = P.size();
  for (const auto& f : kPrimaryFields)
    if ((s.*f.saved).size() != n)
      throw std::invalid_argument("checkpoint holds " + std::to_string((s.*f.saved).size()) +
                                  " particles, the case builds " + std::to_string(n));
  if (s.visc_ax.size() != s.visc_ay.size() || (s.visc_ax.size() != 0 && s.visc_ax.size() != n))
    throw std::invalid_argument("checkpoint holds " + std::to_string(s.visc_ax.size()) + " and " +
                                std::to_string(s.visc_ay.size()) + " viscous accelerations, the case builds " +
                                std::to_string(n) + " particles");
  if (s.step < 0 || !(s.t >= 0) || s.t > config_.time.t_end)
    throw std::invalid_argument("checkpoint step/time out of range (step " + std::to_string(s.step) +
                                ", t " + std::to_string(s.t) + " s)");
  if (!(s.skin >= 0)) throw std::invalid_argument("checkpoint skin " + std::to_string(s.skin) + " m is negative");
  for (const auto& f : kPrimaryFields) P.*f.particles = s.*f.saved;
  step_ = s.step;
  t_ = s.t;
  last_dt_ = s.last_dt;
  if (s.skin > 0) grid_->set_skin(s.skin);
  grid_->build(P.x, P.y, P.fluid);
  forces_->set_transport_step(transport_step(s.last_dt));  // as the evaluation that ended the saved step
  evaluate(P);
  // An integrator that does not evaluate its final state (the leapfrog)
  // built the lists after its last evaluation at the checkpoint step: build
  // them again, so the grid's count of calls since the build (the adaptive
  // skin's displacement per call) starts at zero as there.
  if (!integrator_->ends_evaluated()) grid_->build(P.x, P.y, P.fluid);
  max_accel_ = s.max_acceleration;  // the leapfrog's last evaluation was at its half step
  if (s.visc_ax.size() == n) {  // the lagged viscous acceleration, as the saved step left it in P.ax
    P.visc_ax = s.visc_ax;
    P.visc_ay = s.visc_ay;
    P.ax += P.visc_ax;
    P.ay += P.visc_ay;
  }
}

RestartState Simulation::restart_state() const {
  const Particles& P = setup_.particles;
  RestartState s;
  s.step = step_;
  s.t = t_;
  s.last_dt = last_dt_;
  s.max_acceleration = max_accel_;
  s.skin = grid_->skin();
  for (const auto& f : kPrimaryFields) s.*f.saved = P.*f.particles;
  if (config_.time.viscous == ViscousKind::Implicit) {
    s.visc_ax = P.visc_ax;
    s.visc_ay = P.visc_ay;
  }
  return s;
}

Diagnostics Simulation::diagnostics() const {
  return compute_diagnostics(setup_.particles, config_.fluid.rho0);
}

Measures Simulation::measure() const {
  return case_.measure(config_, FieldView::of(setup_.particles), t_);
}

}  // namespace sph
