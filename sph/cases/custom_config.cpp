#include "sph/cases/custom_config.hpp"

#include <fstream>
#include <stdexcept>
#include <string>

namespace sph {

namespace {

// The reader's helpers: every failure names the dotted key.
struct Reader {
  const CustomConfig::Fail& fail_;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    fail_(key, what);
    throw std::logic_error("fail() returned");
  }
  // A map whose keys are all in `allowed`.
  void map(const YAML::Node& n, const std::string& key, std::initializer_list<const char*> allowed) const {
    if (!n.IsMap()) fail(key, "expected a map");
    for (const auto& kv : n) {
      const std::string k = kv.first.Scalar();
      bool known = false;
      std::string list;
      for (const char* a : allowed) {
        known = known || k == a;
        list += (list.empty() ? "" : ", ") + std::string(a);
      }
      if (!known) fail(key + "." + k, "unknown key; expected one of " + list);
    }
  }
  std::string text(const YAML::Node& n, const std::string& key) const {
    if (!n || !n.IsScalar()) fail(key, "expected a scalar value");
    return n.Scalar();
  }
  double number(const YAML::Node& n, const std::string& key) const {
    if (!n) fail(key, "missing");
    const std::string t = text(n, key);
    const auto x = schema::plain_number(t);
    if (!x) fail(key, "expected a finite number, got '" + schema::clip(t) + "'");
    return *x;
  }
  double positive(const YAML::Node& n, const std::string& key) const {
    const double x = number(n, key);
    if (!(x > 0)) fail(key, "expected a value > 0, got " + schema::clip(n.Scalar()));
    return x;
  }
  std::pair<double, double> point(const YAML::Node& n, const std::string& key) const {
    if (!n) fail(key, "missing");
    if (!n.IsSequence() || n.size() != 2) fail(key, "expected [x, y]");
    return {number(n[0], key + "[0]"), number(n[1], key + "[1]")};
  }
};

CustomSide read_side(const Reader& r, const YAML::Node& n, const std::string& key) {
  CustomSide s;
  std::string kind;
  if (n.IsMap()) {
    r.map(n, key, {"kind", "velocity"});
    kind = r.text(n["kind"], key + ".kind");
    if (n["velocity"]) s.velocity = r.number(n["velocity"], key + ".velocity");
  } else {
    kind = r.text(n, key);
  }
  if (kind == "periodic") s.kind = CustomSide::Kind::Periodic;
  else if (kind == "wall") s.kind = CustomSide::Kind::Wall;
  else if (kind == "moving_wall") s.kind = CustomSide::Kind::MovingWall;
  else r.fail(n.IsMap() ? key + ".kind" : key, "expected periodic, wall or moving_wall, got '" + schema::clip(kind) + "'");
  if (s.kind != CustomSide::Kind::MovingWall && s.velocity != 0)
    r.fail(key + ".velocity", "only a moving_wall has a velocity");
  if (s.kind == CustomSide::Kind::MovingWall && !(n.IsMap() && n["velocity"]))
    r.fail(key, "a moving_wall needs its velocity: {kind: moving_wall, velocity: V}");
  return s;
}

// Circles from a CSV file, one `x,y,r` a line; blank lines, `#` comments and
// a first line `x,y,r` are skipped.
void read_csv(const Reader& r, const std::string& file, const std::string& path, const std::string& key,
              std::vector<CustomSolid>& out) {
  std::ifstream in(path);
  if (!in) r.fail(key, "cannot open the CSV file " + schema::clip(path));
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const std::string trimmed = line.substr(0, line.find('#'));
    if (trimmed.find_first_not_of(" \t") == std::string::npos) continue;
    if (number == 1 && trimmed == "x,y,r") continue;
    const std::string where = file + " line " + std::to_string(number);
    double v[3];
    size_t start = 0;
    for (int k = 0; k < 3; ++k) {
      const size_t end = k < 2 ? trimmed.find(',', start) : trimmed.size();
      const auto x = end == std::string::npos ? std::nullopt
                                              : schema::plain_number(trimmed.substr(start, end - start));
      if (!x || (k == 2 && trimmed.find(',', start) != std::string::npos))
        r.fail(key, where + ": expected x,y,r (three numbers), got '" + schema::clip(line) + "'");
      v[k] = *x;
      start = end + 1;
    }
    if (!(v[2] > 0)) r.fail(key, where + ": expected a radius > 0, got " + std::to_string(v[2]));
    CustomSolid c;
    c.x = v[0];
    c.y = v[1];
    c.radius = v[2];
    c.key = key + " (" + where + ")";
    out.push_back(c);
  }
}

void read_solid(const Reader& r, const YAML::Node& n, const std::string& key, const std::string& base_dir,
                std::vector<CustomSolid>& out) {
  if (!n.IsMap()) r.fail(key, "expected a map with a shape");
  const std::string shape = r.text(n["shape"], key + ".shape");
  CustomSolid s;
  s.key = key;
  if (shape == "circle") {
    r.map(n, key, {"shape", "centre", "radius"});
    std::tie(s.x, s.y) = r.point(n["centre"], key + ".centre");
    s.radius = r.positive(n["radius"], key + ".radius");
  } else if (shape == "rectangle") {
    r.map(n, key, {"shape", "x0", "x1", "y0", "y1"});
    const double x0 = r.number(n["x0"], key + ".x0"), x1 = r.number(n["x1"], key + ".x1");
    const double y0 = r.number(n["y0"], key + ".y0"), y1 = r.number(n["y1"], key + ".y1");
    if (!(x1 > x0)) r.fail(key + ".x1", "expected x1 > x0");
    if (!(y1 > y0)) r.fail(key + ".y1", "expected y1 > y0");
    s.shape = CustomSolid::Shape::Polygon;
    s.vertices = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  } else if (shape == "polygon") {
    r.map(n, key, {"shape", "vertices"});
    const YAML::Node v = n["vertices"];
    if (!v || !v.IsSequence() || v.size() < 3) r.fail(key + ".vertices", "expected a list of at least three [x, y]");
    s.shape = CustomSolid::Shape::Polygon;
    for (size_t i = 0; i < v.size(); ++i)
      s.vertices.push_back(r.point(v[i], key + ".vertices[" + std::to_string(i) + "]"));
  } else if (shape == "circles_csv") {
    r.map(n, key, {"shape", "file"});
    const std::string file = r.text(n["file"], key + ".file");
    const std::string path = file.empty() || file[0] == '/' || base_dir.empty() ? file : base_dir + "/" + file;
    read_csv(r, file, path, key + ".file", out);
    return;
  } else {
    r.fail(key + ".shape", "expected circle, rectangle, polygon or circles_csv, got '" + schema::clip(shape) + "'");
  }
  out.push_back(s);
}

}  // namespace

Solid CustomSolid::solid() const {
  Solid s;
  if (shape == Shape::Circle) {
    s.shape = Solid::Shape::Circle;
    s.px = x;
    s.py = y;
    s.radius = radius;
    return s;
  }
  s.shape = Solid::Shape::Polygon;
  for (const auto& [vx, vy] : vertices) {
    s.px += vx / vertices.size();
    s.py += vy / vertices.size();
  }
  for (const auto& [vx, vy] : vertices) s.vertices.emplace_back(vx - s.px, vy - s.py);
  return s;
}

void CustomConfig::read(const YAML::Node& node, const std::string& base_dir, const Fail& f) {
  if (!node || node.IsNull()) return;
  const Reader r{f};
  r.map(node, "custom", {"domain", "sides", "solids", "body_force_y", "initial", "profiles"});
  if (const YAML::Node d = node["domain"]) {
    if (d.IsMap() && (d["width"] || d["height"])) {
      r.map(d, "custom.domain", {"width", "height"});
      x1 = r.positive(d["width"], "custom.domain.width");
      y1 = r.positive(d["height"], "custom.domain.height");
    } else {
      r.map(d, "custom.domain", {"x0", "x1", "y0", "y1"});
      x0 = r.number(d["x0"], "custom.domain.x0");
      x1 = r.number(d["x1"], "custom.domain.x1");
      y0 = r.number(d["y0"], "custom.domain.y0");
      y1 = r.number(d["y1"], "custom.domain.y1");
      if (!(x1 > x0)) r.fail("custom.domain.x1", "expected x1 > x0");
      if (!(y1 > y0)) r.fail("custom.domain.y1", "expected y1 > y0");
    }
  }
  if (const YAML::Node s = node["sides"]) {
    r.map(s, "custom.sides", {"left", "right", "bottom", "top"});
    if (s["left"]) left = read_side(r, s["left"], "custom.sides.left");
    if (s["right"]) right = read_side(r, s["right"], "custom.sides.right");
    if (s["bottom"]) bottom = read_side(r, s["bottom"], "custom.sides.bottom");
    if (s["top"]) top = read_side(r, s["top"], "custom.sides.top");
    const auto periodic = [](const CustomSide& side) { return side.kind == CustomSide::Kind::Periodic; };
    if (periodic(left) != periodic(right))
      r.fail(periodic(left) ? "custom.sides.right" : "custom.sides.left",
             "a periodic side faces a wall: left and right must both be periodic or both not");
    if (periodic(bottom) != periodic(top))
      r.fail(periodic(bottom) ? "custom.sides.top" : "custom.sides.bottom",
             "a periodic side faces a wall: bottom and top must both be periodic or both not");
  }
  if (const YAML::Node s = node["solids"]) {
    if (!s.IsSequence()) r.fail("custom.solids", "expected a list of solids");
    for (size_t i = 0; i < s.size(); ++i)
      read_solid(r, s[i], "custom.solids[" + std::to_string(i) + "]", base_dir, solids);
  }
  if (node["body_force_y"]) body_force_y = r.number(node["body_force_y"], "custom.body_force_y");
  if (const YAML::Node i = node["initial"]) {
    r.map(i, "custom.initial", {"field", "velocity"});
    const std::string field = r.text(i["field"], "custom.initial.field");
    if (field != "rest" && field != "uniform")
      r.fail("custom.initial.field", "expected rest or uniform, got '" + schema::clip(field) + "'");
    uniform = field == "uniform";
    if (uniform) std::tie(u0, v0) = r.point(i["velocity"], "custom.initial.velocity");
    else if (i["velocity"]) r.fail("custom.initial.velocity", "a fluid at rest has no velocity");
  }
  if (const YAML::Node p = node["profiles"]) {
    if (!p.IsSequence()) r.fail("custom.profiles", "expected a list of {name, x}");
    for (size_t i = 0; i < p.size(); ++i) {
      const std::string key = "custom.profiles[" + std::to_string(i) + "]";
      r.map(p[i], key, {"name", "x"});
      CustomProfile prof;
      prof.name = r.text(p[i]["name"], key + ".name");
      if (prof.name.empty() || prof.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
        r.fail(key + ".name", "expected lower-case letters, digits and _ (it names scalars)");
      for (const auto& other : profiles)
        if (other.name == prof.name) r.fail(key + ".name", "'" + prof.name + "' names two profiles");
      prof.x = r.number(p[i]["x"], key + ".x");
      if (!(prof.x >= x0 && prof.x <= x1))
        r.fail(key + ".x", "the line x = " + std::to_string(prof.x) + " is outside the domain");
      profiles.push_back(prof);
    }
  }
  // Every solid inside the domain and none overlapping another.
  Box open;
  open.periodic_x = open.periodic_y = false;
  for (size_t i = 0; i < solids.size(); ++i) {
    const CustomSolid& a = solids[i];
    double lo_x = a.x - a.radius, hi_x = a.x + a.radius, lo_y = a.y - a.radius, hi_y = a.y + a.radius;
    if (a.shape == CustomSolid::Shape::Polygon) {
      lo_x = lo_y = INFINITY;
      hi_x = hi_y = -INFINITY;
      for (const auto& [vx, vy] : a.vertices) {
        lo_x = std::min(lo_x, vx); hi_x = std::max(hi_x, vx);
        lo_y = std::min(lo_y, vy); hi_y = std::max(hi_y, vy);
      }
    }
    if (lo_x < x0 || hi_x > x1 || lo_y < y0 || hi_y > y1)
      r.fail(a.key, "the solid (x " + std::to_string(lo_x) + " to " + std::to_string(hi_x) + ", y " +
                        std::to_string(lo_y) + " to " + std::to_string(hi_y) + ") is outside the domain");
    for (size_t j = 0; j < i; ++j)
      if (overlap(solids[j], a)) r.fail(a.key, "overlaps " + solids[j].key);
  }
}

bool overlap(const CustomSolid& a, const CustomSolid& b) {
  using Shape = CustomSolid::Shape;
  Box open;
  open.periodic_x = open.periodic_y = false;
  if (a.shape == Shape::Circle && b.shape == Shape::Circle) return std::hypot(a.x - b.x, a.y - b.y) < a.radius + b.radius;
  if (a.shape == Shape::Circle) return b.solid().signed_distance(open, a.x, a.y) < a.radius;
  if (b.shape == Shape::Circle) return a.solid().signed_distance(open, b.x, b.y) < b.radius;
  // Two polygons: a vertex of one inside the other, or two edges crossing.
  const Solid sa = a.solid(), sb = b.solid();
  for (const auto& [x, y] : a.vertices)
    if (sb.signed_distance(open, x, y) < 0) return true;
  for (const auto& [x, y] : b.vertices)
    if (sa.signed_distance(open, x, y) < 0) return true;
  const auto side = [](std::pair<double, double> p, std::pair<double, double> q, std::pair<double, double> r) {
    return (q.first - p.first) * (r.second - p.second) - (q.second - p.second) * (r.first - p.first);
  };
  const size_t na = a.vertices.size(), nb = b.vertices.size();
  for (size_t i = 0; i < na; ++i)
    for (size_t j = 0; j < nb; ++j) {
      const auto p = a.vertices[i], q = a.vertices[(i + 1) % na];
      const auto u = b.vertices[j], w = b.vertices[(j + 1) % nb];
      if (side(p, q, u) * side(p, q, w) < 0 && side(u, w, p) * side(u, w, q) < 0) return true;
    }
  return false;
}

YAML::Node CustomConfig::write() const {
  YAML::Node n;
  n["domain"]["x0"] = x0;
  n["domain"]["x1"] = x1;
  n["domain"]["y0"] = y0;
  n["domain"]["y1"] = y1;
  const auto side = [](const CustomSide& s) {
    YAML::Node out;
    if (s.kind == CustomSide::Kind::MovingWall) {
      out["kind"] = "moving_wall";
      out["velocity"] = s.velocity;
    } else {
      out = s.kind == CustomSide::Kind::Wall ? "wall" : "periodic";
    }
    return out;
  };
  n["sides"]["left"] = side(left);
  n["sides"]["right"] = side(right);
  n["sides"]["bottom"] = side(bottom);
  n["sides"]["top"] = side(top);
  n["solids"] = YAML::Node(YAML::NodeType::Sequence);
  for (const CustomSolid& s : solids) {
    YAML::Node out;
    if (s.shape == CustomSolid::Shape::Circle) {
      out["shape"] = "circle";
      out["centre"].push_back(s.x);
      out["centre"].push_back(s.y);
      out["radius"] = s.radius;
    } else {
      out["shape"] = "polygon";
      for (const auto& [x, y] : s.vertices) {
        YAML::Node v;
        v.push_back(x);
        v.push_back(y);
        out["vertices"].push_back(v);
      }
    }
    n["solids"].push_back(out);
  }
  n["body_force_y"] = body_force_y;
  n["initial"]["field"] = uniform ? "uniform" : "rest";
  if (uniform) {
    n["initial"]["velocity"].push_back(u0);
    n["initial"]["velocity"].push_back(v0);
  }
  n["profiles"] = YAML::Node(YAML::NodeType::Sequence);
  for (const CustomProfile& p : profiles) {
    YAML::Node out;
    out["name"] = p.name;
    out["x"] = p.x;
    n["profiles"].push_back(out);
  }
  return n;
}

}  // namespace sph
