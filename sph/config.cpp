#include "sph/config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace sph {

#define SPH_ENUM_NAMES(E, ...)                                              \
  const std::vector<std::pair<const char*, E>>& EnumNames<E>::list() {     \
    static const std::vector<std::pair<const char*, E>> names{__VA_ARGS__}; \
    return names;                                                           \
  }

SPH_ENUM_NAMES(CaseKind, {"poiseuille", CaseKind::Poiseuille}, {"couette", CaseKind::Couette},
               {"cylinder_lattice", CaseKind::CylinderLattice})
SPH_ENUM_NAMES(PressureGradientKind, {"symmetric", PressureGradientKind::Symmetric},
               {"asymmetric", PressureGradientKind::Asymmetric},
               {"difference", PressureGradientKind::Difference})
SPH_ENUM_NAMES(KernelKind, {"quintic", KernelKind::Quintic}, {"wendland_c2", KernelKind::WendlandC2})
SPH_ENUM_NAMES(DensityMethod, {"summation", DensityMethod::Summation},
               {"continuity", DensityMethod::Continuity})
SPH_ENUM_NAMES(WallKind, {"morris", WallKind::Morris}, {"adami", WallKind::Adami})
SPH_ENUM_NAMES(LatticeKind, {"square", LatticeKind::Square}, {"hexagonal", LatticeKind::Hexagonal})
SPH_ENUM_NAMES(EosKind, {"absolute", EosKind::Absolute}, {"relative", EosKind::Relative})
SPH_ENUM_NAMES(IntegratorKind, {"midpoint", IntegratorKind::Midpoint},
               {"leapfrog", IntegratorKind::Leapfrog})
#undef SPH_ENUM_NAMES

namespace {

// Cross-field checks that a single field's range cannot express.
void validate(const Config& c, const YamlReader& r) {
  if (c.case_kind == CaseKind::CylinderLattice && 2.0 * c.geometry.radius >= c.geometry.cell)
    r.fail("geometry.radius", "the cylinder (diameter " + std::to_string(2 * c.geometry.radius) +
                                  " m) does not fit its cell of side " +
                                  std::to_string(c.geometry.cell) + " m");
  if (c.geometry.spacing) {
    const double n = c.geometry.cell / *c.geometry.spacing;
    if (c.case_kind != CaseKind::CylinderLattice)
      r.fail("geometry.spacing", "only cylinder_lattice takes a spacing; channels use particles_across");
    if (std::abs(n - std::round(n)) > 1e-6 * n || std::round(n) < 4)
      r.fail("geometry.spacing", "expected a whole fraction (>= 4 per side) of geometry.cell = " +
                                     std::to_string(c.geometry.cell) + " m");
  }
  if (c.case_kind == CaseKind::Couette && c.forcing.wall_velocity == 0.0)
    r.fail("forcing.wall_velocity", "couette needs a non-zero wall velocity");
  if (c.case_kind != CaseKind::Couette && c.forcing.body_force == 0.0)
    r.fail("forcing.body_force", std::string(to_string(c.case_kind)) + " needs a non-zero body force");
  if (velocity_scale(c) <= 0.0 && !c.sph.sound_speed)
    r.fail("sph.sound_speed", "cannot apply Morris's rule with a zero velocity scale; set it");
}

}  // namespace

Config Config::from_yaml(const YAML::Node& root, const std::string& source,
                         const std::set<std::string>* overrides) {
  if (!root.IsMap()) throw ConfigError(source + ": expected a YAML map of config keys at the top");
  Config config;
  YamlReader reader(root, source, "", overrides);
  if (!root["case"]) reader.fail("case", "missing; expected one of " + enum_choices<CaseKind>());
  config.visit(reader);
  reader.finish();
  validate(config, reader);
  if (config.geometry.spacing) {  // resolved: particles_across carries the spacing
    config.geometry.particles_across =
        static_cast<int>(std::lround(config.geometry.cell / *config.geometry.spacing));
    config.geometry.spacing.reset();
  }
  return config;
}

std::string apply_override(YAML::Node& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError("--set " + assignment + ": expected key=value, e.g. sph.sound_speed=0.01");
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  YAML::Node value;
  try {
    value = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError("--set " + key + ": cannot parse value '" + text + "': " + e.msg);
  }
  std::vector<std::string> parts;
  std::stringstream in(key);
  for (std::string part; std::getline(in, part, '.');) {
    if (part.empty()) throw ConfigError("--set " + key + ": empty component in the key");
    parts.push_back(part);
  }
  // Walk down, creating maps as needed; the schema rejects unknown keys later.
  std::vector<YAML::Node> chain{root};
  for (size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = chain.back()[parts[i]];
    if (next.IsDefined() && !next.IsMap() && !next.IsNull())
      throw ConfigError("--set " + key + ": '" + parts[i] + "' is not a section");
    if (!next.IsDefined() || next.IsNull()) {
      chain.back()[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next = chain.back()[parts[i]];
    }
    chain.push_back(next);
  }
  chain.back()[parts.back()] = value;
  return key;
}

Config Config::load(const std::string& path, const std::vector<std::string>& overrides) {
  YAML::Node root;
  {
    std::error_code ec;
    if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
      throw ConfigError(path + ": cannot open config file: not a regular file");
    std::ifstream file(path);
    if (!file) throw ConfigError(path + ": cannot open config file");
    try {
      root = YAML::Load(file);
    } catch (const YAML::Exception& e) {
      throw ConfigError(path + ": malformed YAML at line " + std::to_string(e.mark.line + 1) +
                        ": " + e.msg);
    }
  }
  if (root.IsNull()) throw ConfigError(path + ": the config file is empty");
  if (!root.IsMap()) throw ConfigError(path + ": expected a YAML map of config keys at the top");
  std::set<std::string> keys;
  for (const auto& o : overrides) keys.insert(apply_override(root, o));
  return from_yaml(root, path, &keys);
}

Config Config::from_text(const std::string& yaml, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source + ": malformed YAML: " + e.msg);
  }
  return from_yaml(root, source);
}

std::string Config::to_yaml() const {
  YamlWriter writer;
  const_cast<Config*>(this)->visit(writer);
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << writer.node;
  return std::string(out.c_str()) + "\n";
}

double velocity_scale(const Config& c) {
  switch (c.case_kind) {
    case CaseKind::Poiseuille:
      return std::abs(c.forcing.body_force) * c.geometry.width * c.geometry.width / (8.0 * c.fluid.nu);
    case CaseKind::Couette:
      return std::abs(c.forcing.wall_velocity);
    case CaseKind::CylinderLattice: {
      // Poiseuille peak through the gap between neighbouring cylinders.
      const double gap = c.geometry.cell - 2.0 * c.geometry.radius;
      return std::abs(c.forcing.body_force) * gap * gap / (8.0 * c.fluid.nu);
    }
  }
  return 0.0;
}

double length_scale(const Config& c) {
  return c.case_kind == CaseKind::CylinderLattice ? c.geometry.radius : c.geometry.width;
}

double morris_sound_speed(const Config& c) {
  const double v0 = velocity_scale(c), l0 = length_scale(c), delta = c.sph.density_variation;
  const double f = std::abs(c.forcing.body_force);
  const double c2 = std::max({v0 * v0 / delta, c.fluid.nu * v0 / (l0 * delta), f * l0 / delta});
  return std::sqrt(c2);
}

double Config::resolved_sound_speed() const {
  return sph.sound_speed ? *sph.sound_speed : sph.sound_speed_factor * morris_sound_speed(*this);
}

}  // namespace sph
