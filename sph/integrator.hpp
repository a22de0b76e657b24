// Time integrators of q = (r, v, rho); rho is integrated only for continuity
// density. Boundary particles move with their solid's velocity (their
// acceleration is zero, so the same expressions move them). Scratch arrays
// are sized once.
//
// ModifiedEuler (`midpoint`), explicit midpoint predictor-corrector, two
// evaluations a step (docs/physics.md eqs. (28)-(29)):
//   q* = q^n + dt/2 f(q^n),   q^{n+1} = q^n + dt f(q*)
// On entry the derived fields (accelerations, ...) must belong to q^n; on exit
// they belong to q^{n+1}.
//
// Leapfrog (`leapfrog`), drift-kick-drift, one evaluation a step
// (docs/physics.md eq. (30)):
//   r* = r^n + dt/2 v^n
//   v^{n+1} = v^n + dt a(r*, v^n, rho^n),  rho^{n+1} = rho^n + dt drho(...)
//   r^{n+1} = r* + dt/2 v^{n+1}
// Second order in the position-dependent forces (pressure, body force), first
// order in the velocity-dependent viscous term. It reads nothing derived at
// entry, and on exit the derived fields belong to the half step (r*, v^n).
//
// With the transport velocity (sph/transport_velocity.hpp; docs/physics.md
// eqs. (53), (56)) each evaluation leaves v~ - v = (dt/2) a_b in (P.tu, P.tv), and
// positions move with v + (v~ - v) of the evaluation whose rates they take:
//   midpoint:  r* = r^n + (dt/2) v~^n,   r^{n+1} = r^n + dt v~*
//   leapfrog:  r^{n+1} = r* + (dt/2) v^{n+1} + dt (v~ - v)(r*)
// both adding dt^2/2 a_b to a step's displacement, as the kick-drift-kick
// scheme of Adami, Hu & Adams (2013) does. Boundary particles have v~ = v.
//
// The updates run on each thread's blocks of the fluid and the boundary
// particles (sph::for_particle_blocks()), the particles its pair loops read
// next; each particle's update is the same arithmetic on any thread count.
#pragma once

#include "sph/config.hpp"
#include "sph/domain.hpp"
#include "sph/particles.hpp"
#include "sph/shifting.hpp"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <type_traits>

namespace sph {

// A non-owning reference to a callable taking Particles&: what std::function
// would be, without the heap allocation a capturing lambda costs it every
// step. The callable must outlive the call it is passed to.
class EvaluateRef {
 public:
  template <class F, class = std::enable_if_t<!std::is_same_v<std::decay_t<F>, EvaluateRef>>>
  EvaluateRef(F&& f)  // NOLINT(google-explicit-constructor): passed as a lambda
      : object_(const_cast<void*>(static_cast<const void*>(&f))),
        call_([](void* o, Particles& p) { (*static_cast<std::remove_reference_t<F>*>(o))(p); }) {}
  void operator()(Particles& p) const { call_(object_, p); }

 private:
  void* object_;
  void (*call_)(void*, Particles&);
};

class Integrator {
 public:
  // `evaluate` refreshes the derived fields (ax, ay, drho, ...) from the state.
  using Evaluate = EvaluateRef;
  virtual ~Integrator() = default;
  // Advances by dt.
  virtual void step(Particles& particles, double dt, const Evaluate& evaluate) = 0;
  // Force evaluations a step.
  virtual int evaluations_per_step() const = 0;
  // True if the last evaluation of a step is at the step's final state.
  virtual bool ends_evaluated() const = 0;
};

// Both integrators shift the particles (sph/shifting.hpp) after their last
// position update when given a ParticleShifting: before the final
// evaluation in ModifiedEuler, so the derived fields belong to the shifted
// state, and at the end of Leapfrog, which evaluates at the next half step.
class ModifiedEuler final : public Integrator {
 public:
  ModifiedEuler(const Box& box, bool integrate_density, std::optional<ParticleShifting> shifting,
                bool transport_velocity = false)
      : box_(box), density_(integrate_density), shifting_(shifting), transport_(transport_velocity) {}
  void step(Particles& particles, double dt, const Evaluate& evaluate) override;
  int evaluations_per_step() const override { return 2; }
  bool ends_evaluated() const override { return true; }

 private:

  Box box_;
  bool density_;
  std::optional<ParticleShifting> shifting_;
  bool transport_;
  Eigen::ArrayXd x0_, y0_, u0_, v0_, rho0_;
};

class Leapfrog final : public Integrator {
 public:
  Leapfrog(const Box& box, bool integrate_density, std::optional<ParticleShifting> shifting,
           bool transport_velocity = false)
      : box_(box), density_(integrate_density), shifting_(shifting), transport_(transport_velocity) {}
  void step(Particles& particles, double dt, const Evaluate& evaluate) override;
  int evaluations_per_step() const override { return 1; }
  bool ends_evaluated() const override { return false; }

 private:
  Box box_;
  bool density_;
  std::optional<ParticleShifting> shifting_;
  bool transport_;
};

std::unique_ptr<Integrator> make_integrator(IntegratorKind kind, const Box& box, bool integrate_density,
                                            std::optional<ParticleShifting> shifting = std::nullopt,
                                            bool transport_velocity = false);

}  // namespace sph
