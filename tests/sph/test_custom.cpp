// The described case (docs/physics.md sec. 21): the polygon solid's
// distances, the particle set of the shipped examples, the round trip of the
// custom section through to_yaml(), its errors, and two flows with exact
// steady states posed as described cases (Poiseuille, Couette).
#include "scalars.hpp"
#include "sph/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <algorithm>
#include <string>
#include <vector>

namespace {

const std::string kSource = SPHLCM_SOURCE_DIR;

sph::Config example(const std::string& name, std::vector<std::string> overrides = {}) {
  return sph::Config::load(kSource + "/config/" + name, overrides);
}

// The message of the ConfigError a config text raises ("" if none).
std::string error_of(const std::string& text) {
  try {
    sph::Config::from_text(text, "test.yaml");
  } catch (const sph::ConfigError& e) {
    return e.what();
  }
  return "";
}

sph::Box open_box() {
  sph::Box box;
  box.x0 = -10; box.x1 = 10; box.y0 = -10; box.y1 = 10;
  box.periodic_x = box.periodic_y = false;
  return box;
}

sph::Solid unit_square() {  // [0, 2] x [0, 2] about its centre (1, 1)
  sph::Solid s;
  s.shape = sph::Solid::Shape::Polygon;
  s.px = 1; s.py = 1;
  s.vertices = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  return s;
}

TEST(PolygonSolid, MorrisDistancesToTheNearestEdgeAreAPlane) {
  const sph::Box box = open_box();
  const sph::Solid square = unit_square();
  sph::Solid top;  // the plane of the square's top edge, y = 2, fluid above
  top.px = 0; top.py = 2; top.nx = 0; top.ny = 1;
  double da, db, pa, pb;
  // a at (0.7, 2.5) above the top edge, B at (0.4, 1.8): r_ab = (0.3, 0.7).
  square.morris_distances(box, 0.7, 2.5, 0.3, 0.7, da, db);
  top.morris_distances(box, 0.7, 2.5, 0.3, 0.7, pa, pb);
  EXPECT_DOUBLE_EQ(da, 0.5);
  EXPECT_NEAR(db, 0.2, 1e-14);
  EXPECT_DOUBLE_EQ(da, pa);
  EXPECT_NEAR(db, pb, 1e-14);
  // a at (3, 1) right of the right edge, B at (1.5, 1.2): da 1, db 0.5.
  square.morris_distances(box, 3.0, 1.0, 1.5, -0.2, da, db);
  EXPECT_DOUBLE_EQ(da, 1.0);
  EXPECT_NEAR(db, 0.5, 1e-14);
}

TEST(PolygonSolid, NearAVertexTheTangentPlaneIsTheVertexCircles) {
  const sph::Box box = open_box();
  const sph::Solid square = unit_square();
  sph::Solid corner;  // a circle of radius 0 about the vertex (2, 2)
  corner.shape = sph::Solid::Shape::Circle;
  corner.px = 2; corner.py = 2; corner.radius = 0;
  double da, db, ca, cb;
  // a at (2.3, 2.4): nearest point the vertex, da = 0.5; B at (1.8, 1.9).
  square.morris_distances(box, 2.3, 2.4, 0.5, 0.5, da, db);
  corner.morris_distances(box, 2.3, 2.4, 0.5, 0.5, ca, cb);
  EXPECT_NEAR(da, 0.5, 1e-14);
  EXPECT_NEAR(db, (0.2 * 0.3 + 0.1 * 0.4) / 0.5, 1e-14);  // (vertex - B) . n
  EXPECT_NEAR(da, ca, 1e-14);
  EXPECT_NEAR(db, cb, 1e-14);
}

TEST(PolygonSolid, SignedDistanceIsNegativeInsideAndFollowsPeriodicImages) {
  const sph::Box box = open_box();
  const sph::Solid square = unit_square();
  EXPECT_DOUBLE_EQ(square.signed_distance(box, 1.0, 1.5), -0.5);
  EXPECT_DOUBLE_EQ(square.signed_distance(box, 1.0, 3.0), 1.0);
  EXPECT_DOUBLE_EQ(square.signed_distance(box, 3.0, 3.0), std::sqrt(2.0));
  // A triangle, concave sides none: inside at its centroid.
  sph::Solid tri;
  tri.shape = sph::Solid::Shape::Polygon;
  tri.vertices = {{0, 0}, {3, 0}, {0, 3}};
  EXPECT_LT(tri.signed_distance(box, 1.0, 1.0), 0.0);
  EXPECT_NEAR(tri.signed_distance(box, 2.0, 2.0), std::sqrt(2.0) / 2, 1e-14);
  // Periodic in x with period 20: (-9.5, 1) is the image of (10.5, 1),
  // 8.5 from the right edge x = 2 (11.5 from the left edge directly).
  sph::Box periodic = box;
  periodic.periodic_x = true;
  EXPECT_DOUBLE_EQ(square.signed_distance(periodic, -9.5, 1.0), 8.5);
}

TEST(CustomCase, ChannelCylinderParticles) {
  const sph::Config c = example("custom_channel_cylinder.yaml");
  const sph::CaseSetup s = sph::build_case(c);
  const sph::Particles& P = s.particles;
  const double dx = 1e-3 / 40, support = 3 * 1.5 * dx;
  EXPECT_DOUBLE_EQ(s.dx, dx);
  ASSERT_EQ(s.solids.size(), 3u);  // the cylinder, bottom, top
  EXPECT_TRUE(s.box.periodic_x);
  EXPECT_FALSE(s.box.periodic_y);
  const int wall = static_cast<int>(std::ceil(support / dx));
  int cylinder = 0;
  for (int a = 0; a < P.size(); ++a) {
    const double r = std::hypot(P.x[a] - 1e-3, P.y[a] - 0.5e-3);
    if (a < P.fluid) {
      EXPECT_GE(r, 2e-4);
      EXPECT_GT(P.y[a], 0.0);
      EXPECT_LT(P.y[a], 1e-3);
      continue;
    }
    const int solid = P.solid[a - P.fluid];
    if (solid == 0) {
      ++cylinder;
      EXPECT_LT(r, 2e-4);
      EXPECT_GE(r, 2e-4 - support);
    } else {
      EXPECT_EQ(solid, P.y[a] < 0 ? 1 : 2);
      EXPECT_TRUE(P.y[a] < 0 || P.y[a] > 1e-3);
    }
  }
  // 80 columns; the walls 2 x wall rows; the cylinder's ring from the lattice.
  EXPECT_EQ(P.size() - P.fluid - cylinder, 80 * 2 * wall);
  int deep = 0;  // lattice sites deeper in the cylinder than the support: none
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 80; ++i)
      if (std::hypot((i + 0.5) * dx - 1e-3, (j + 0.5) * dx - 0.5e-3) < 2e-4 - support) ++deep;
  EXPECT_EQ(P.fluid + cylinder + deep, 80 * 40);
}

TEST(CustomCase, RandomCylindersFromTheCsvRoundTripInline) {
  const sph::Config c = example("custom_random_cylinders.yaml");
  ASSERT_EQ(c.custom.solids.size(), 20u);
  EXPECT_NE(c.custom.solids[3].key.find("random_cylinders_20.csv line 5"), std::string::npos);
  const std::string text = c.to_yaml();
  EXPECT_EQ(text.find("circles_csv"), std::string::npos);  // the circles are inline
  const sph::Config back = sph::Config::from_text(text, "run_info");
  EXPECT_EQ(back.to_yaml(), text);
  ASSERT_EQ(back.custom.solids.size(), 20u);
  for (size_t i = 0; i < 20; ++i) {
    EXPECT_EQ(back.custom.solids[i].x, c.custom.solids[i].x);
    EXPECT_EQ(back.custom.solids[i].radius, c.custom.solids[i].radius);
  }
  // Every fluid particle outside every cylinder; the box periodic both ways.
  const sph::CaseSetup s = sph::build_case(back);
  EXPECT_TRUE(s.box.periodic_x && s.box.periodic_y);
  for (int a = 0; a < s.particles.fluid; ++a)
    for (const auto& cyl : c.custom.solids)
      EXPECT_GE(std::hypot(s.particles.x[a] - cyl.x, s.particles.y[a] - cyl.y), cyl.radius);
  // The other sections' text is unchanged: a case other than custom writes no custom key.
  EXPECT_EQ(example("poiseuille.yaml").to_yaml().find("custom"), std::string::npos);
}

std::string head(double body_force = 1e-4) {
  return "case: custom\nforcing: {body_force: " + std::to_string(body_force) +
         "}\ngeometry: {particles_across: 20}\nfluid: {nu: 1e-6}\n";
}

TEST(CustomCase, ErrorsNameTheKey) {
  const std::string dom = "  domain: {width: 2e-3, height: 1e-3}\n";
  const std::string walls = "  sides: {left: periodic, right: periodic, bottom: wall, top: wall}\n";
  struct Bad { std::string body, fragment; };
  const std::vector<Bad> bad = {
      {"custom:\n" + dom + "  bogus: 1\n", "custom.bogus"},
      {"custom:\n" + dom + "  solids:\n    - {shape: circle, centre: [1e-3, 5e-4], radus: 2e-4}\n",
       "custom.solids[0].radus"},
      {"custom:\n" + dom + "  solids:\n    - {shape: circle, centre: [1e-3, 5e-4], radius: 2e-4}\n"
       "    - {shape: circle, centre: [1e-3, 5e-4], radius: big}\n", "custom.solids[1].radius"},
      {"custom:\n" + dom + "  solids:\n    - {shape: circle, centre: [1e-3, 5e-4], radius: 2e-4}\n"
       "    - {shape: rectangle, x0: 1.1e-3, x1: 1.6e-3, y0: 3e-4, y1: 7e-4}\n",
       "custom.solids[1]|overlaps custom.solids[0]"},
      {"custom:\n" + dom + "  solids:\n    - {shape: circle, centre: [1.9e-3, 5e-4], radius: 2e-4}\n",
       "custom.solids[0]|outside the domain"},
      {"custom:\n" + dom + walls + "  solids:\n    - {shape: circle, centre: [1e-3, 5e-4], radius: 1e-4}\n",
       "custom.solids[0]|too thin for the kernel"},
      {"custom:\n" + dom + walls + "  solids:\n    - {shape: polygon, vertices: [[1e-3, 2e-4], [1.5e-3, 2e-4], [1.2e-3, 2.5e-4]]}\n",
       "custom.solids[0]|too thin for the kernel"},
      {"custom:\n" + dom + "  sides: {left: periodic, right: wall}\n", "custom.sides.right"},
      {"custom:\n" + dom + "  sides: {top: {kind: moving_wall}, bottom: wall}\n", "custom.sides.top"},
      {"custom:\n" + dom + "  profiles: [{name: a, x: 5e-3}]\n", "custom.profiles[0].x"},
      {"custom:\n" + dom + "  solids:\n    - {shape: circles_csv, file: /nonexistent/c.csv}\n",
       "custom.solids[0].file"},
      {"custom:\n  domain: {width: 1.03e-3, height: 1e-3}\n", "custom.domain"},
  };
  for (const Bad& b : bad) {
    const std::string what = error_of(head() + b.body);
    EXPECT_NE(what.find("test.yaml"), std::string::npos) << b.body << " -> " << what;
    for (size_t start = 0, end; start <= b.fragment.size(); start = end + 1) {
      end = std::min(b.fragment.find('|', start), b.fragment.size());
      EXPECT_NE(what.find(b.fragment.substr(start, end - start)), std::string::npos) << b.body << " -> " << what;
    }
  }
  EXPECT_EQ(error_of(head() + "custom:\n" + dom + walls), "");
}

TEST(CustomCase, MalformedCsvNamesTheFileAndLine) {
  const std::string dir = ::testing::TempDir();
  {
    std::ofstream csv(dir + "/bad_circles.csv");
    csv << "x,y,r\n5e-4,5e-4,1e-4\n\n7e-4,2e-4\n";
    std::ofstream cfg(dir + "/bad_circles.yaml");
    cfg << head() << "custom:\n  domain: {width: 2e-3, height: 1e-3}\n"
        << "  solids: [{shape: circles_csv, file: bad_circles.csv}]\n";
  }
  try {
    sph::Config::load(dir + "/bad_circles.yaml");
    ADD_FAILURE() << "no error";
  } catch (const sph::ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("custom.solids[0].file"), std::string::npos) << what;
    EXPECT_NE(what.find("bad_circles.csv line 4"), std::string::npos) << what;
  }
  std::remove((dir + "/bad_circles.csv").c_str());
  std::remove((dir + "/bad_circles.yaml").c_str());
}

// u(y) of a run posed as a described case against the exact steady profile.
double steady_error(const std::string& text, double t_end, const std::function<double(double)>& exact,
                    sph::WallKind wall) {
  sph::Config c = sph::Config::from_text(text, "test.yaml");
  c.time.t_end = t_end;
  c.sph.wall = wall;
  sph::Simulation sim(c);
  while (!sim.finished()) sim.advance();
  const sph::Measures m = sph::case_of(c).measure(c, sph::FieldView::of(sim.particles()), sim.time());
  EXPECT_FALSE(m.has_exact);
  double num = 0, den = 0;
  for (size_t b = 0; b < m.profile->y.size(); ++b) {
    num += std::pow(m.profile->u[b] - exact(m.profile->y[b]), 2);
    den += std::pow(exact(m.profile->y[b]), 2);
  }
  return std::sqrt(num / den);
}

TEST(CustomCase, PoiseuilleAndCouetteAsDescribedCases) {
  const double H = 1e-3, nu = 1e-6, F = 1e-4, V = 1.25e-5;
  const std::string dom = "  domain: {width: 8e-4, height: 1e-3}\n  profiles: [{name: mid, x: 4e-4}]\n";
  for (sph::WallKind wall : {sph::WallKind::Adami, sph::WallKind::Morris}) {
    const double poiseuille = steady_error(
        head() + "custom:\n" + dom + "  sides: {bottom: wall, top: wall}\n", 1.5,
        [&](double y) { return F * y * (H - y) / (2 * nu); }, wall);
    const double couette = steady_error(
        head(0) + "custom:\n" + dom + "  sides: {bottom: wall, top: {kind: moving_wall, velocity: 1.25e-5}}\n", 1.5,
        [&](double y) { return V * y / H; }, wall);
    std::printf("%s: poiseuille L2 %.4f, couette L2 %.4f\n", wall == sph::WallKind::Adami ? "adami" : "morris",
                poiseuille, couette);
    // Adami 1.4 % and 0.08 %, Morris 8.5 % (its slip, config/README.md) and 1.2 %.
    EXPECT_LT(poiseuille, wall == sph::WallKind::Adami ? 0.02 : 0.10);
    EXPECT_LT(couette, wall == sph::WallKind::Adami ? 0.005 : 0.02);
  }
}

}  // namespace
