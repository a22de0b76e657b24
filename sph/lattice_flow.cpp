#include "sph/lattice_flow.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sph {

LatticeFlow lattice_flow(const FieldView& P, const Config& c) {
  LatticeFlow f;
  const double L = c.geometry.cell, F = c.forcing.body_force, mu = c.fluid.rho0 * c.fluid.nu;
  double flux = 0, usum = 0, mass = 0, drag = 0;
  int fluid = 0;
  for (int a = 0; a < P.n; ++a) {
    if (!P.is_fluid(a)) continue;
    flux += P.u[a] * P.m[a] / P.rho[a];
    usum += P.u[a];
    mass += P.m[a];
    drag -= P.m[a] * P.wall_ax[a];
    ++fluid;
  }
  f.superficial_velocity = flux / (L * L);
  f.mean_fluid_velocity = fluid > 0 ? usum / fluid : 0.0;
  f.drag_per_length = drag;
  f.body_force_per_length = F * mass;
  f.permeability = F != 0 ? c.fluid.nu * f.superficial_velocity / F : 0.0;
  const double mu_us = mu * f.superficial_velocity;
  f.drag_coefficient = mu_us != 0 ? c.fluid.rho0 * F * L * L / mu_us : 0.0;
  f.drag_coefficient_pair_force = mu_us != 0 ? drag / mu_us : 0.0;
  return f;
}

double sangani_acrivos_drag(double c) {
  return 4.0 * M_PI / (-0.5 * std::log(c) - 0.738 + c - 0.887 * c * c + 2.038 * c * c * c);
}

LineProfile line_profile(const Particles& P, const Config& c, double x_line, double dx) {
  const double L = c.geometry.cell;
  const int bins = c.geometry.particles_across;
  LineProfile out;
  out.y.resize(bins);
  out.u.assign(bins, 0.0);
  std::vector<int> count(bins, 0);
  for (int b = 0; b < bins; ++b) out.y[b] = (b + 0.5) * L / bins;
  for (int a = 0; a < P.fluid; ++a) {
    double d = P.x[a] - x_line;
    d -= L * std::nearbyint(d / L);
    if (std::abs(d) >= 0.5 * dx) continue;
    double y = P.y[a] - L * std::floor(P.y[a] / L);
    const int b = std::clamp(static_cast<int>(y / L * bins), 0, bins - 1);
    out.u[b] += P.u[a];
    ++count[b];
  }
  for (int b = 0; b < bins; ++b)
    out.u[b] = count[b] ? out.u[b] / count[b] : std::numeric_limits<double>::quiet_NaN();
  return out;
}

void SteadyStateIndicator::add(double t, double value) {
  t_.push_back(t);
  v_.push_back(value);
}

double SteadyStateIndicator::relative_change() const {
  if (t_.size() < 2) return std::numeric_limits<double>::infinity();
  const double t = t_.back(), now = v_.back();
  const auto it = std::upper_bound(t_.begin(), t_.end(), 0.9 * t);
  if (it == t_.begin()) return std::numeric_limits<double>::infinity();
  const double before = v_[static_cast<size_t>(it - t_.begin()) - 1];
  return now != 0 ? std::abs(now - before) / std::abs(now) : std::numeric_limits<double>::infinity();
}

double SteadyStateIndicator::of(const std::vector<double>& t, const std::vector<double>& values) {
  SteadyStateIndicator steady;
  for (size_t i = 0; i < values.size(); ++i) steady.add(t[i], values[i]);
  return steady.relative_change();
}

}  // namespace sph
