// Plane Poiseuille flow (Morris, Fox & Zhu 1997 sec. 3.2; docs/physics.md
// eq. (33)): plates at y = 0 and y = L at rest, periodic in x, the fluid
// started from rest by the body force F along x.
#include "sph/cases/channel.hpp"
#include "sph/exact.hpp"

#include <cmath>

namespace sph {

namespace {

class Poiseuille final : public Case {
 public:
  void check(const Config& c, const FailKey& fail) const override {
    check_channel(c, fail);
    if (c.forcing.body_force == 0.0) fail("forcing.body_force", "poiseuille needs a non-zero body force");
  }
  // Peak of the steady profile, F L^2 / (8 nu).
  double velocity_scale(const Config& c) const override {
    return std::abs(c.forcing.body_force) * c.geometry.width * c.geometry.width / (8.0 * c.fluid.nu);
  }
  double length_scale(const Config& c) const override { return c.geometry.width; }
  double estimated_particles(const Config& c) const override { return channel_particles(c); }
  CaseSetup build(const Config& c) const override { return build_channel(c, 0.0); }
  Measures measure(const Config& c, const FieldView& f, double t) const override {
    const double F = c.forcing.body_force, nu = c.fluid.nu, L = c.geometry.width;
    return measure_channel(c, f, t, [&](double y, double time) { return poiseuille_velocity(y, time, F, nu, L); });
  }
  void summarise(const Config&, const History& history, Scalars& out) const override {
    summarise_channel(history, out);
  }
};

}  // namespace

const Case& poiseuille_case() {
  static const Poiseuille instance;
  return instance;
}

}  // namespace sph
