// The run configuration: every key a case file may hold, with defaults.
// The schema is documented in config/README.md; keep the two in step.
#pragma once

#include "schema/fields.hpp"
#include "sph/cases/custom_config.hpp"

#include <optional>
#include <string>
#include <vector>

namespace sph {

// The config layer's names, used unqualified in the field lists below.
using schema::at_least;
using schema::between;
using schema::ConfigError;
using schema::enum_choices;
using schema::non_negative;
using schema::positive;
using schema::to_string;

// Longest run a config may ask for, in steps: past this a typo (time.dt =
// 1e-300, time.t_end = 1e300) would run for ever instead of failing.
inline constexpr double kMaxSteps = 1e9;

// The flows a case file may name; each is one unit (sph/case.hpp), its name
// and accessor one row of sph/cases/registry.cpp.
enum class CaseKind { Poiseuille, Couette, CylinderLattice, TaylorGreen, Cavity, Custom };
inline constexpr size_t kCaseKinds = 6;
enum class PressureGradientKind { Symmetric, Asymmetric, Difference };
enum class KernelKind { Quintic, WendlandC2 };
enum class DensityMethod { Summation, Continuity };
enum class WallKind { Morris, Adami, AdamiQuadratic };
enum class LatticeKind { Square, Hexagonal };
enum class EosKind { Absolute, Relative };
enum class IntegratorKind { Midpoint, Leapfrog };
enum class ViscousKind { Explicit, Implicit };
enum class RegularisationKind { None, Shifting, TransportVelocity };
enum class GradientCorrectionKind { None, BonetLok };
enum class SkinKind { Fixed, Adaptive };

}  // namespace sph

namespace schema {
template <> struct EnumNames<sph::CaseKind> {
  static const std::vector<std::pair<const char*, sph::CaseKind>>& list();
};
template <> struct EnumNames<sph::PressureGradientKind> {
  static const std::vector<std::pair<const char*, sph::PressureGradientKind>>& list();
};
template <> struct EnumNames<sph::KernelKind> {
  static const std::vector<std::pair<const char*, sph::KernelKind>>& list();
};
template <> struct EnumNames<sph::DensityMethod> {
  static const std::vector<std::pair<const char*, sph::DensityMethod>>& list();
};
template <> struct EnumNames<sph::WallKind> {
  static const std::vector<std::pair<const char*, sph::WallKind>>& list();
};
template <> struct EnumNames<sph::LatticeKind> {
  static const std::vector<std::pair<const char*, sph::LatticeKind>>& list();
};
template <> struct EnumNames<sph::EosKind> {
  static const std::vector<std::pair<const char*, sph::EosKind>>& list();
};
template <> struct EnumNames<sph::IntegratorKind> {
  static const std::vector<std::pair<const char*, sph::IntegratorKind>>& list();
};
template <> struct EnumNames<sph::ViscousKind> {
  static const std::vector<std::pair<const char*, sph::ViscousKind>>& list();
};
template <> struct EnumNames<sph::RegularisationKind> {
  static const std::vector<std::pair<const char*, sph::RegularisationKind>>& list();
};
template <> struct EnumNames<sph::GradientCorrectionKind> {
  static const std::vector<std::pair<const char*, sph::GradientCorrectionKind>>& list();
};
template <> struct EnumNames<sph::SkinKind> {
  static const std::vector<std::pair<const char*, sph::SkinKind>>& list();
};

}  // namespace schema

namespace sph {


struct FluidConfig {
  double nu = 1e-6;    // kinematic viscosity [m^2/s]
  double rho0 = 1e3;   // reference density [kg/m^3]
  template <class V> void visit(V& v) {
    v.field("nu", nu, positive());
    v.field("rho0", rho0, positive());
  }
};

struct GeometryConfig {
  double width = 1e-3;           // channel gap L [m]
  int particles_across = 20;     // fluid rows across the channel [-]
  int particles_along = 0;       // particles along x per row; 0 = smallest legal [-]
  LatticeKind lattice = LatticeKind::Square;
  double cell = 0.1;             // lattice cell side L (cylinder_lattice) [m]
  double radius = 0.02;          // cylinder radius a (cylinder_lattice) [m]
  std::optional<double> spacing; // cylinder_lattice: initial spacing [m]; sets particles_across = L / spacing
  template <class V> void visit(V& v) {
    v.field("width", width, positive());
    v.field("particles_across", particles_across, at_least(4));
    v.field("particles_along", particles_along, non_negative());
    v.choice("lattice", lattice);
    v.field("cell", cell, positive());
    v.field("radius", radius, positive());
    v.field("spacing", spacing, positive());
  }
};

struct ForcingConfig {
  double body_force = 0.0;     // body force per unit mass along x, F [m/s^2]
  double wall_velocity = 0.0;  // upper wall velocity along x, V0 (couette) [m/s]
  template <class V> void visit(V& v) {
    v.field("body_force", body_force);
    v.field("wall_velocity", wall_velocity);
  }
};

// The initial state of cases that start in motion (taylor_green).
struct InitialConfig {
  double velocity = 1.0;      // velocity amplitude U [m/s]
  double perturbation = 0.0;  // random displacement of each particle, up to this fraction of dx [-]
  int seed = 1;               // seed of that displacement [-]
  template <class V> void visit(V& v) {
    v.field("velocity", velocity);
    v.field("perturbation", perturbation, between(0.0, 0.5));
    v.field("seed", seed, non_negative());
  }
};

struct SphConfig {
  PressureGradientKind pressure_gradient = PressureGradientKind::Asymmetric;
  std::optional<double> sound_speed;  // c [m/s]; absent: Morris's rule
  double sound_speed_factor = 1.0;    // multiplies the rule's c when sound_speed is absent [-]
  double density_variation = 0.01;    // delta in Morris's rule [-]
  double h_over_dx = 1.5;             // smoothing length / particle spacing [-]
  KernelKind kernel = KernelKind::Quintic;
  DensityMethod density = DensityMethod::Summation;
  WallKind wall = WallKind::Adami;
  double beta_max = 1.5;              // cap of Morris's wall factor beta [-]
  double viscosity_eta = 0.01;        // eta in the viscous term's |r|^2 + eta h^2 [-]
  EosKind eos = EosKind::Absolute;    // absolute: p = c^2 rho; relative: c^2 (rho - rho0) + p_b
  double background_pressure = 0.0;   // p_b of the relative EOS [Pa]
  // Sort fluid particles by cell every N steps, and sooner once a list
  // rebuild finds over 5 % of them out of cell order; 0 = never [-]
  int reorder_every = 1000;
  // none, shifting: particles move down the concentration gradient (sph/shifting.hpp), or
  // transport_velocity: particles move with v + (dt/2) a_b (sph/transport_velocity.hpp)
  RegularisationKind regularisation = RegularisationKind::None;
  double shifting_coefficient = 2.0;  // A in D = A h |v| dt [-]
  std::optional<double> transport_pressure;  // p_b of a_b [Pa]; absent: rho0 c^2
  // none, or bonet_lok: the pressure term's kernel gradient made first-order
  // consistent (sph/gradient_correction.hpp)
  GradientCorrectionKind gradient_correction = GradientCorrectionKind::None;
  // The neighbour lists' Verlet skin (sph/neighbor_grid.hpp): fixed at
  // skin_fraction of the support, or adaptive, chosen at each rebuild from
  // the displacement per step (starting at skin_fraction)
  SkinKind skin = SkinKind::Adaptive;
  double skin_fraction = 0.1;  // [supports]
  template <class V> void visit(V& v) {
    v.choice("pressure_gradient", pressure_gradient);
    v.field("sound_speed", sound_speed, positive());
    v.field("sound_speed_factor", sound_speed_factor, positive());
    v.field("density_variation", density_variation, positive());
    v.field("h_over_dx", h_over_dx, between(0.5, 4.0));
    v.choice("kernel", kernel);
    v.choice("density", density);
    v.choice("wall", wall);
    v.field("beta_max", beta_max, at_least(1.0));
    v.field("viscosity_eta", viscosity_eta, between(1e-8, 1.0));
    v.choice("eos", eos);
    v.field("background_pressure", background_pressure, non_negative());
    v.field("reorder_every", reorder_every, non_negative());
    v.choice("regularisation", regularisation);
    v.field("shifting_coefficient", shifting_coefficient, between(0.0, 100.0));
    v.field("transport_pressure", transport_pressure, non_negative());
    v.choice("gradient_correction", gradient_correction);
    v.choice("skin", skin);
    v.field("skin_fraction", skin_fraction, between(0.0, 1.0));
  }
};

struct TimeConfig {
  double t_end = 1.5;          // simulated end time [s]
  std::optional<double> dt;    // fixed time step [s]; absent: the stability limits
  // midpoint: modified Euler, two evaluations a step; leapfrog:
  // drift-kick-drift, one evaluation a step (sph/integrator.hpp)
  IntegratorKind integrator = IntegratorKind::Midpoint;
  // explicit: the viscous term in the force evaluation, under the limit
  // 0.125 h^2/nu; implicit: a backward-Euler viscous step after each step
  // (sph/implicit_viscosity.hpp), solved by conjugate gradients (BiCGSTAB
  // with sph.wall: adami_quadratic) to a relative residual of
  // viscous_tolerance in at most viscous_max_iterations
  ViscousKind viscous = ViscousKind::Explicit;
  double viscous_theta = 1.0;       // implicit share theta: 1 backward Euler, 0.5 Crank-Nicolson [-]
  double viscous_tolerance = 1e-8;   // [-]
  int viscous_max_iterations = 500;  // [-]
  template <class V> void visit(V& v) {
    v.field("t_end", t_end, positive());
    v.field("dt", dt, positive());
    v.choice("integrator", integrator);
    v.choice("viscous", viscous);
    v.field("viscous_theta", viscous_theta, between(0.5, 1.0));
    v.field("viscous_tolerance", viscous_tolerance, between(1e-15, 0.1));
    v.field("viscous_max_iterations", viscous_max_iterations, at_least(1));
  }
};

struct OutputConfig {
  int state_every = 200;          // publish a state snapshot every N steps [-]
  int diagnostics_every = 20;     // publish diagnostics every M steps; the residual is computed on those (Simulation::advance) [-]
  int chunk_particles = 1500;     // particles per state chunk (~74 KB) [-]
  double run_info_period = 2.0;   // repeat run info every this many seconds [s]
  double progress_period = 2.0;   // progress line on stderr every this many seconds [s]
  int checkpoint_every = 0;       // write a restart checkpoint every K steps; 0 = never [-]
  template <class V> void visit(V& v) {
    v.field("state_every", state_every, at_least(1));
    v.field("diagnostics_every", diagnostics_every, at_least(1));
    v.field("chunk_particles", chunk_particles, between(1, 4000));
    v.field("run_info_period", run_info_period, positive());
    v.field("progress_period", progress_period, positive());
    v.field("checkpoint_every", checkpoint_every, non_negative());
  }
};

struct LimitsConfig {
  double max_density_variation = 0.25;  // the run diverged past this |rho-rho0|/rho0 [-]
  template <class V> void visit(V& v) {
    v.field("max_density_variation", max_density_variation, positive());
  }
};

struct Config {
  CaseKind case_kind = CaseKind::Poiseuille;
  FluidConfig fluid;
  GeometryConfig geometry;
  ForcingConfig forcing;
  InitialConfig initial;
  SphConfig sph;
  TimeConfig time;
  OutputConfig output;
  LimitsConfig limits;
  // The described case's section: lists of maps, read and written outside
  // visit() (sph/cases/custom_config.hpp); written only for case: custom.
  CustomConfig custom;

  template <class V> void visit(V& v) {
    v.choice("case", case_kind);
    v.section("fluid", fluid);
    v.section("geometry", geometry);
    v.section("forcing", forcing);
    v.section("initial", initial);
    v.section("sph", sph);
    v.section("time", time);
    v.section("output", output);
    v.section("limits", limits);
  }

  // Where the keys came from (not a field: never written out).
  schema::Sources sources;

  // Parses and validates a YAML tree whose origin `sources` names; files it
  // names (custom.solids' CSV) are relative to `base_dir` ("" = the working directory).
  static Config from_yaml(const YAML::Node& root, schema::Sources sources, const std::string& base_dir = "");
  // Loads a file strictly (schema/strict_yaml.hpp), applies `key=value`
  // overrides, validates. Throws ConfigError naming the file or the --set option.
  static Config load(const std::string& path, const std::vector<std::string>& overrides = {});
  static Config from_text(const std::string& yaml, const std::string& source);
  // The fully resolved config as YAML text.
  std::string to_yaml() const;

  // Sound speed in use: sound_speed if set, else Morris's rule times factor.
  double resolved_sound_speed() const;
  // Background pressure of sph.regularisation transport_velocity:
  // transport_pressure if set, else rho0 c^2 with the c in use.
  double resolved_transport_pressure() const;
};

// The case's velocity scale V0 [m/s] and length scale L0 [m] (sph/case.hpp).
// Morris, Fox & Zhu (1997) rule: c^2 = max(V0^2/delta, nu V0/(L0 delta), F L0/delta),
// with V0 and L0 the case's velocity and length scales (docs/physics.md eqs. (20)-(21)).
double morris_sound_speed(const Config& config);
// Particles (fluid and boundary) the geometry makes, estimated from above
// without building it; validation bounds it by schema::max_particles().
double estimated_particles(const Config& config);
double velocity_scale(const Config& config);
double length_scale(const Config& config);

}  // namespace sph
