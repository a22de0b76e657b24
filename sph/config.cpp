#include "sph/config.hpp"

#include "sph/case.hpp"

#include "schema/limits.hpp"
#include "schema/overrides.hpp"
#include "schema/strict_yaml.hpp"

#include <algorithm>
#include <cmath>

namespace schema {
using namespace sph;

#define SPH_ENUM_NAMES(E, ...)                                              \
  const std::vector<std::pair<const char*, E>>& EnumNames<E>::list() {     \
    static const std::vector<std::pair<const char*, E>> names{__VA_ARGS__}; \
    return names;                                                           \
  }

SPH_ENUM_NAMES(PressureGradientKind, {"symmetric", PressureGradientKind::Symmetric},
               {"asymmetric", PressureGradientKind::Asymmetric},
               {"difference", PressureGradientKind::Difference})
SPH_ENUM_NAMES(KernelKind, {"quintic", KernelKind::Quintic}, {"wendland_c2", KernelKind::WendlandC2})
SPH_ENUM_NAMES(DensityMethod, {"summation", DensityMethod::Summation},
               {"continuity", DensityMethod::Continuity})
SPH_ENUM_NAMES(WallKind, {"morris", WallKind::Morris}, {"adami", WallKind::Adami},
               {"adami_quadratic", WallKind::AdamiQuadratic})
SPH_ENUM_NAMES(LatticeKind, {"square", LatticeKind::Square}, {"hexagonal", LatticeKind::Hexagonal})
SPH_ENUM_NAMES(EosKind, {"absolute", EosKind::Absolute}, {"relative", EosKind::Relative})
SPH_ENUM_NAMES(IntegratorKind, {"midpoint", IntegratorKind::Midpoint},
               {"leapfrog", IntegratorKind::Leapfrog})
SPH_ENUM_NAMES(ViscousKind, {"explicit", ViscousKind::Explicit}, {"implicit", ViscousKind::Implicit})
SPH_ENUM_NAMES(RegularisationKind, {"none", RegularisationKind::None},
               {"shifting", RegularisationKind::Shifting},
               {"transport_velocity", RegularisationKind::TransportVelocity})
SPH_ENUM_NAMES(GradientCorrectionKind, {"none", GradientCorrectionKind::None},
               {"bonet_lok", GradientCorrectionKind::BonetLok})
SPH_ENUM_NAMES(SkinKind, {"fixed", SkinKind::Fixed}, {"adaptive", SkinKind::Adaptive})
#undef SPH_ENUM_NAMES
}  // namespace schema

namespace sph {

namespace {

// Cross-field checks that a single field's range cannot express.
void validate(const Config& c, const schema::YamlReader& r) {
  case_of(c).check(c, [&](const std::string& key, const std::string& what) { r.fail(key, what); });
  if (velocity_scale(c) <= 0.0 && !c.sph.sound_speed)
    r.fail("sph.sound_speed", "cannot apply Morris's rule with a zero velocity scale; set it");
  const double particles = estimated_particles(c), most = schema::max_particles();
  if (!(particles <= most))
    r.fail(c.geometry.spacing ? "geometry.spacing"
           : c.geometry.particles_along > c.geometry.particles_across ? "geometry.particles_along"
                                                                      : "geometry.particles_across",
           "makes about " + schema::round_figure(particles) + " particles; this host takes at most " +
               schema::round_figure(most) + " (" + schema::describe_particle_budget() + ")");
  if (c.time.dt && !(c.time.t_end / *c.time.dt <= kMaxSteps))
    r.fail("time.dt", "time.t_end / time.dt is " + schema::round_figure(c.time.t_end / *c.time.dt) +
                          " steps; at most " + schema::round_figure(kMaxSteps));
}

}  // namespace

Config Config::from_yaml(const YAML::Node& root, schema::Sources sources, const std::string& base_dir) {
  if (!root.IsMap()) throw ConfigError(sources.file + ": expected a YAML map of config keys at the top");
  Config config;
  config.sources = std::move(sources);
  YAML::Node fields = YAML::Clone(root);  // the custom section is not a visit() field
  fields.remove("custom");
  schema::YamlReader reader(fields, config.sources);
  if (!root["case"]) reader.fail("case", "missing; expected one of " + enum_choices<CaseKind>());
  config.visit(reader);
  reader.finish();
  config.custom.read(root["custom"], base_dir,
                     [&](const std::string& key, const std::string& what) { reader.fail(key, what); });
  validate(config, reader);
  if (config.geometry.spacing) {  // resolved: particles_across carries the spacing
    config.geometry.particles_across =
        static_cast<int>(std::lround(config.geometry.cell / *config.geometry.spacing));
    config.geometry.spacing.reset();
  }
  return config;
}

Config Config::load(const std::string& path, const std::vector<std::string>& overrides) {
  YAML::Node root = schema::load_strict_file(path, "config file");
  if (root.IsNull()) throw ConfigError(schema::clip(path) + ": the config file is empty");
  if (!root.IsMap()) throw ConfigError(schema::clip(path) + ": expected a YAML map of config keys at the top");
  schema::Sources sources{schema::clip(path), {}};
  for (const auto& o : overrides) sources.overrides.insert(schema::apply_override(root, o));
  const size_t slash = path.rfind('/');
  return from_yaml(root, std::move(sources), slash == std::string::npos ? "" : path.substr(0, slash));
}

Config Config::from_text(const std::string& yaml, const std::string& source) {
  return from_yaml(schema::parse_strict(yaml, source), schema::Sources{source, {}});
}

std::string Config::to_yaml() const {
  schema::YamlWriter writer;
  const_cast<Config*>(this)->visit(writer);
  if (case_kind == CaseKind::Custom) writer.node["custom"] = custom.write();
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << writer.node;
  return std::string(out.c_str()) + "\n";
}

double velocity_scale(const Config& c) { return case_of(c).velocity_scale(c); }
double length_scale(const Config& c) { return case_of(c).length_scale(c); }
double estimated_particles(const Config& c) { return case_of(c).estimated_particles(c); }

double morris_sound_speed(const Config& c) {
  const double v0 = velocity_scale(c), l0 = length_scale(c), delta = c.sph.density_variation;
  const double f = std::hypot(c.forcing.body_force, c.custom.body_force_y);
  const double c2 = std::max({v0 * v0 / delta, c.fluid.nu * v0 / (l0 * delta), f * l0 / delta});
  return std::sqrt(c2);
}

double Config::resolved_sound_speed() const {
  return sph.sound_speed ? *sph.sound_speed : sph.sound_speed_factor * morris_sound_speed(*this);
}

double Config::resolved_transport_pressure() const {
  const double c = resolved_sound_speed();
  return sph.transport_pressure ? *sph.transport_pressure : fluid.rho0 * c * c;
}

}  // namespace sph
