// Cell-linked list against brute force, with periodic x and y.
#include "sph/neighbor_grid.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

namespace {

using Pairs = std::set<std::pair<int, int>>;

Pairs brute_force(const sph::Box& box, const Eigen::ArrayXd& x, const Eigen::ArrayXd& y, double rc) {
  Pairs out;
  for (int a = 0; a < x.size(); ++a)
    for (int b = 0; b < x.size(); ++b) {
      if (a == b) continue;
      double dx = x[a] - x[b], dy = y[a] - y[b];
      box.min_image(dx, dy);
      if (dx * dx + dy * dy < rc * rc) out.insert({a, b});
    }
  return out;
}

void check(bool periodic_y) {
  sph::Box box;
  box.x0 = -1; box.x1 = 2.3; box.y0 = 0.5; box.y1 = 2.0;
  box.periodic_x = true;
  box.periodic_y = periodic_y;
  const double rc = 0.31;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> ux(box.x0, box.x1), uy(box.y0, box.y1);
  const int n = 400;
  Eigen::ArrayXd x(n), y(n);
  for (int i = 0; i < n; ++i) { x[i] = ux(rng); y[i] = uy(rng); }
  sph::NeighborGrid grid(box, rc);
  grid.build(x, y);
  // The lists hold every pair within rc and, fresh from a build, none beyond rc + skin.
  auto within = [&](double radius, bool fresh = false) {
    Pairs found;
    for (int a = 0; a < n; ++a)
      grid.for_each_neighbor(a, x, y, [&](int b, double dx, double dy, double r2) {
        EXPECT_NEAR(dx * dx + dy * dy, r2, 1e-15);
        if (fresh) {
          EXPECT_LT(r2, std::pow(rc + grid.skin(), 2) * (1 + 1e-12));
        }
        if (r2 < radius * radius) {
          EXPECT_TRUE(found.insert({a, b}).second) << "pair visited twice";
        }
      });
    return found;
  };
  EXPECT_GT(grid.skin(), 0.0);
  EXPECT_EQ(within(rc, true), brute_force(box, x, y, rc));
  EXPECT_GT(within(rc).size(), 100u);

  // Moving every particle by less than skin/2 keeps the lists valid without a rebuild.
  std::uniform_real_distribution<double> step(-0.34 * grid.skin(), 0.34 * grid.skin());
  for (int i = 0; i < n; ++i) { x[i] += step(rng); y[i] = std::clamp(y[i] + step(rng), box.y0, box.y1); }
  for (int i = 0; i < n; ++i) box.wrap(x[i], y[i]);
  const long before = grid.builds();
  grid.update(x, y);
  EXPECT_EQ(grid.builds(), before);
  EXPECT_EQ(within(rc), brute_force(box, x, y, rc));
  // One particle moving further forces a rebuild.
  x[0] += 0.6 * grid.skin();
  box.wrap(x[0], y[0]);
  grid.update(x, y);
  EXPECT_EQ(grid.builds(), before + 1);
  EXPECT_EQ(within(rc), brute_force(box, x, y, rc));
}

TEST(NeighborGrid, MatchesBruteForcePeriodicX) { check(false); }
TEST(NeighborGrid, MatchesBruteForcePeriodicXY) { check(true); }

TEST(NeighborGrid, RejectsPeriodicBoxShorterThanThreeSupports) {
  sph::Box box;
  box.x0 = 0; box.x1 = 1.0; box.y0 = 0; box.y1 = 1;
  EXPECT_THROW(sph::NeighborGrid(box, 0.4), std::invalid_argument);
}

}  // namespace

namespace {
// The array wrap (one box length either way, no division) agrees with the
// scalar floor-based one for positions less than a length outside the box.
TEST(Box, ArrayWrapMatchesScalarWrapWithinOneLength) {
  sph::Box box;
  box.x0 = -1; box.x1 = 2.3; box.y0 = 0.5; box.y1 = 2.0;
  box.periodic_x = box.periodic_y = true;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(box.x0 - 0.99 * box.lx(), box.x1 + 0.99 * box.lx()),
      uy(box.y0 - 0.99 * box.ly(), box.y1 + 0.99 * box.ly());
  const int n = 1000;
  std::vector<double> x(n), y(n), xs(n), ys(n);
  for (int i = 0; i < n; ++i) { xs[i] = x[i] = ux(rng); ys[i] = y[i] = uy(rng); }
  x[0] = xs[0] = box.x1;  // the upper edge belongs to the next image
  box.wrap(x.data(), y.data(), n);
  for (int i = 0; i < n; ++i) {
    box.wrap(xs[i], ys[i]);
    EXPECT_NEAR(x[i], xs[i], 1e-12) << i;
    EXPECT_NEAR(y[i], ys[i], 1e-12) << i;
    EXPECT_TRUE(x[i] >= box.x0 && x[i] < box.x1 && y[i] >= box.y0 && y[i] < box.y1) << i;
  }
}
}  // namespace
