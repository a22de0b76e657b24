// The `custom:` section of a case file: the described case
// (sph/cases/custom.cpp, docs/physics.md sec. 21). Its solids and profiles
// are lists of maps, which the visit() readers of schema/fields.hpp do not
// take, so this section is read here with yaml-cpp, as strictly: an unknown
// key, a value of the wrong type or out of range is an error naming its
// dotted path with the list index (`custom.solids[2].radius`) and the file
// or `--set` option it came from.
//
// A `circles_csv` solid is read at load time (its path relative to the case
// file) and kept as the circles it holds; to_yaml() writes those circles
// inline, so the resolved config the solver publishes carries its geometry
// and the monitor and logger re-parse it (Config::from_text) without the file.
#pragma once

#include "schema/fields.hpp"
#include "sph/boundary.hpp"

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace sph {

struct CustomSide {
  enum class Kind { Periodic, Wall, MovingWall };
  Kind kind = Kind::Periodic;
  double velocity = 0;  // moving_wall: velocity along the side (u on bottom/top, v on left/right) [m/s]
};

struct CustomSolid {
  enum class Shape { Circle, Polygon };  // a rectangle is read as its polygon
  Shape shape = Shape::Circle;
  double x = 0, y = 0, radius = 0;                // circle [m]
  std::vector<std::pair<double, double>> vertices; // polygon, absolute [m]
  std::string key;  // where it was given, for messages: custom.solids[2], or the CSV file and line
  // The wall treatments' solid (sph/boundary.hpp); a polygon about its vertices' mean.
  Solid solid() const;
};

// Whether two solids share interior points (touching is not overlapping).
bool overlap(const CustomSolid& a, const CustomSolid& b);

struct CustomProfile {
  std::string name;
  double x = 0;  // u(y) on the vertical line at this x [m]
};

struct CustomConfig {
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;  // domain [m]
  CustomSide left, right, bottom, top;    // all periodic by default
  std::vector<CustomSolid> solids;
  double body_force_y = 0;                // body force per unit mass along y [m/s^2]
  bool uniform = false;                   // initial field: rest or uniform
  double u0 = 0, v0 = 0;                  // uniform initial velocity [m/s]
  std::vector<CustomProfile> profiles;

  // Reads the section (a null node: the defaults). `base_dir` resolves CSV
  // paths; `fail(key, what)` throws naming the key and its source.
  using Fail = std::function<void(const std::string& key, const std::string& what)>;
  void read(const YAML::Node& node, const std::string& base_dir, const Fail& fail);
  // The resolved section, CSV circles inline.
  YAML::Node write() const;
};

}  // namespace sph
