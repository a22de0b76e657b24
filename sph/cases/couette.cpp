// Couette flow (Morris, Fox & Zhu 1997 sec. 3.1; docs/physics.md eq. (34)):
// plates at y = 0 (at rest) and y = L (moving at V0 along x), periodic in x,
// the fluid started from rest by the moving plate.
#include "sph/cases/channel.hpp"
#include "sph/exact.hpp"

#include <cmath>

namespace sph {

namespace {

class Couette final : public Case {
 public:
  void check(const Config& c, const FailKey& fail) const override {
    check_channel(c, fail);
    if (c.forcing.wall_velocity == 0.0) fail("forcing.wall_velocity", "couette needs a non-zero wall velocity");
  }
  double velocity_scale(const Config& c) const override { return std::abs(c.forcing.wall_velocity); }
  double length_scale(const Config& c) const override { return c.geometry.width; }
  double estimated_particles(const Config& c) const override { return channel_particles(c); }
  CaseSetup build(const Config& c) const override { return build_channel(c, c.forcing.wall_velocity); }
  Measures measure(const Config& c, const FieldView& f, double t) const override {
    const double V0 = c.forcing.wall_velocity, nu = c.fluid.nu, L = c.geometry.width;
    return measure_channel(c, f, t, [&](double y, double time) { return couette_velocity(y, time, V0, nu, L); });
  }
  void summarise(const Config&, const History& history, Scalars& out) const override {
    summarise_channel(history, out);
  }
};

}  // namespace

const Case& couette_case() {
  static const Couette instance;
  return instance;
}

}  // namespace sph
