// What the two channel cases (Poiseuille, Couette) share: plates at y = 0
// and y = L, periodic in x, the fluid on a row lattice between them
// (docs/physics.md sec. 13), and a u(y) profile binned one bin per row.
#pragma once

#include "sph/case.hpp"

#include <functional>

namespace sph {

// Builds the channel; the upper plate moves at `upper_wall_speed` along x.
CaseSetup build_channel(const Config& config, double upper_wall_speed);
// Particles the channel makes, from above.
double channel_particles(const Config& config);
// Checks the keys both channels read.
void check_channel(const Config& config, const FailKey& fail);
// u(y) binned over [0, width], one bin per fluid row, against exact_u(y, t),
// and the mean u of the fluid (`mean_velocity`, the flux over the gap).
Measures measure_channel(const Config& config, const FieldView& field, double t,
                         const std::function<double(double y, double t)>& exact_u);

// The spread of the flux over the last third of the run.
void summarise_channel(const History& history, Scalars& out);

}  // namespace sph
