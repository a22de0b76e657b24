// Cell-linked list against brute force, with periodic x and y.
#include "sph/neighbor_grid.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <random>
#include <set>
#include <string>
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

namespace {

// Each row by its definition: the particles b != a within the list radius,
// fluid ones first, then (fluid a only) boundary ones, each part sorted by
// the place of b's cell in a's 3x3 block (row by row, left to right), then
// by index.
std::vector<std::vector<int>> reference_rows(const sph::Box& box, const sph::NeighborGrid& grid,
                                             const Eigen::ArrayXd& x, const Eigen::ArrayXd& y,
                                             int fluid, std::vector<int>& splits) {
  const int n = static_cast<int>(x.size()), nx = grid.cells_x(), ny = grid.cells_y();
  const sph::PeriodicImage image(box);
  const double radius = grid.support() + grid.skin();
  // Offset of cell index b from a along one axis, across a periodic side
  // if need be; 2 when b is outside a's block.
  auto offset = [](int a, int b, int cells, bool periodic) {
    int d = b - a;
    if (periodic && d > 1) d -= cells;
    if (periodic && d < -1) d += cells;
    return std::abs(d) <= 1 ? d : 2;
  };
  std::vector<int> cell(n);
  for (int b = 0; b < n; ++b) cell[b] = grid.cell_index(x[b], y[b]);
  std::vector<std::vector<int>> rows(n);
  splits.assign(n, 0);
  for (int a = 0; a < n; ++a) {
    const int ca = cell[a];
    std::vector<std::pair<long, int>> part[2];  // (place in the block, b)
    for (int b = 0; b < n; ++b) {
      if (b == a || (a >= fluid && b >= fluid)) continue;
      const int cb = cell[b];
      const int ox = offset(ca % nx, cb % nx, nx, box.periodic_x);
      const int oy = offset(ca / nx, cb / nx, ny, box.periodic_y);
      if (ox == 2 || oy == 2) continue;
      double dx = x[a] - x[b], dy = y[a] - y[b];
      image.apply(dx, dy);
      if (dx * dx + dy * dy < radius * radius) part[b >= fluid].push_back({3 * (oy + 1) + ox + 1, b});
    }
    for (auto& p : part) {
      std::sort(p.begin(), p.end());
      for (const auto& [place, b] : p) rows[a].push_back(b);
      if (&p == &part[0]) splits[a] = static_cast<int>(rows[a].size());
    }
  }
  return rows;
}

// Checks every row of `grid` against reference_rows() (entries, order and
// fluid part; `where` names the setup) and returns the rows' entries.
size_t expect_reference_rows(const sph::Box& box, const sph::NeighborGrid& grid, const Eigen::ArrayXd& x,
                             const Eigen::ArrayXd& y, int fluid, const std::string& where) {
  std::vector<int> splits;
  const auto rows = reference_rows(box, grid, x, y, fluid, splits);
  size_t total = 0;
  for (int a = 0; a < static_cast<int>(x.size()); ++a) {
    const auto r = grid.row(a);
    EXPECT_EQ(std::vector<int>(r.begin, r.end), rows[a]) << "row " << a << ", " << where;
    EXPECT_EQ(r.fluid_end - r.begin, splits[a]) << "row " << a << ", " << where;
    for (int k = 0; k < sph::NeighborGrid::kOverrun; ++k)  // loops in blocks read past any row's end
      EXPECT_TRUE(r.end[k] >= 0 && r.end[k] < x.size()) << "row " << a << ", " << k << " past its end, " << where;
    EXPECT_GE(r.begin - grid.first_slot(), 0) << "row " << a << ", " << where;
    EXPECT_LE(static_cast<size_t>(r.end - grid.first_slot()), grid.entry_span()) << "row " << a << ", " << where;
    total += rows[a].size();
  }
  return total;
}

// Rows hold exactly the reference's entries in the reference's order (the
// order the pair sums run in), on any thread count. `by_cell`: fluid, then
// boundary particles in cell order, as the solver keeps them, so each
// thread's rows read only some cells.
void check_rows(bool periodic_x, bool periodic_y, bool by_cell = false) {
  sph::Box box;
  box.x0 = -1; box.x1 = 2.3; box.y0 = 0.5; box.y1 = 2.0;
  box.periodic_x = periodic_x;
  box.periodic_y = periodic_y;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(box.x0, box.x1), uy(box.y0, box.y1);
  const int n = 1500, fluid = 1200;
  Eigen::ArrayXd x(n), y(n);
  for (int i = 0; i < n; ++i) { x[i] = ux(rng); y[i] = uy(rng); }
  x[5] = x[4]; y[5] = y[4];  // coincident particles list each other
  x[fluid + 1] = x[3]; y[fluid + 1] = y[3];
  x[6] = box.x0; y[6] = box.y0;  // on the box's lower edges
  x[7] = box.x1; y[8] = box.y1;  // on its upper edges: the next image along periodic sides
  if (by_cell) {
    const sph::NeighborGrid cells(box, 0.23);
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    const auto key = [&](int i) { return std::pair(i >= fluid, cells.cell_index(x[i], y[i])); };
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
    const Eigen::ArrayXd x0 = x, y0 = y;
    for (int i = 0; i < n; ++i) x[i] = x0[order[i]], y[i] = y0[order[i]];
  }
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    sph::NeighborGrid grid(box, 0.23);
    grid.build(x, y, fluid);
    const size_t total = expect_reference_rows(box, grid, x, y, fluid, std::to_string(threads) + " threads");
    EXPECT_EQ(grid.pair_count(), total);
    EXPECT_GT(total, 20u * n);
    // A second build of the same grid (its buffers sized by the first).
    Eigen::ArrayXd x2 = x, y2 = y;
    for (int i = 0; i < n; i += 3) x2[i] = std::clamp(x2[i] + 0.05, box.x0, box.x1);
    grid.build(x2, y2, fluid);
    EXPECT_EQ(grid.pair_count(),
              expect_reference_rows(box, grid, x2, y2, fluid, std::to_string(threads) + " threads, rebuilt"));
  }
  omp_set_num_threads(1);
}

// out_of_order(): the share of fluid particles after the first whose cell
// comes before the previous particle's, the same on any thread count, and
// zero once they are sorted by cell.
TEST(NeighborGrid, OutOfOrderCountsFluidParticlesSortedBeforeTheOneBefore) {
  sph::Box box;
  box.x0 = 0; box.x1 = 2.0; box.y0 = 0; box.y1 = 1.5;
  box.periodic_x = true;
  const int n = 900, fluid = 800;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(box.x0, box.x1), uy(box.y0, box.y1);
  Eigen::ArrayXd x(n), y(n);
  for (int i = 0; i < n; ++i) { x[i] = ux(rng); y[i] = uy(rng); }
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    sph::NeighborGrid grid(box, 0.2);
    grid.build(x, y, fluid);
    int descents = 0;
    for (int i = 1; i < fluid; ++i) descents += grid.cell_index(x[i], y[i]) < grid.cell_index(x[i - 1], y[i - 1]);
    EXPECT_GT(descents, fluid / 3);
    EXPECT_DOUBLE_EQ(grid.out_of_order(), static_cast<double>(descents) / (fluid - 1)) << threads << " threads";
    std::vector<int> order(fluid);
    for (int i = 0; i < fluid; ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return grid.cell_index(x[a], y[a]) < grid.cell_index(x[b], y[b]); });
    Eigen::ArrayXd xs = x, ys = y;
    for (int i = 0; i < fluid; ++i) { xs[i] = x[order[i]]; ys[i] = y[order[i]]; }
    grid.build(xs, ys, fluid);
    EXPECT_EQ(grid.out_of_order(), 0.0) << threads << " threads";
  }
  omp_set_num_threads(1);
}

// One grid rebuilt on positions with ever more pairs (the particles drawn
// into a smaller part of the box each time): rows stay the reference's on
// any thread count when the list outgrows the buffers sized from the last
// build (they grow inside the build), and again when it shrinks.
TEST(NeighborGrid, RowsInTheFixedOrderWhenTheListGrowsOrShrinks) {
  sph::Box box;
  box.x0 = 0; box.x1 = 3.0; box.y0 = 0; box.y1 = 2.0;
  box.periodic_x = box.periodic_y = true;
  const int n = 1200, fluid = 1000;
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    sph::NeighborGrid grid(box, 0.2);
    size_t last = 0;
    for (double part : {1.0, 0.5, 0.3, 1.0}) {  // the share of each side the particles fill
      std::mt19937 rng(17);
      std::uniform_real_distribution<double> ux(box.x0, box.x0 + part * box.lx()), uy(box.y0, box.y0 + part * box.ly());
      Eigen::ArrayXd x(n), y(n);
      for (int i = 0; i < n; ++i) { x[i] = ux(rng); y[i] = uy(rng); }
      grid.build(x, y, fluid);
      const size_t total = expect_reference_rows(box, grid, x, y, fluid,
                                                 std::to_string(threads) + " threads, part " + std::to_string(part));
      EXPECT_EQ(grid.pair_count(), total);
      for (int k = 0; k < sph::NeighborGrid::kOverrun; ++k) {  // valid indices past the last row
        const int b = grid.row(n - 1).end[k];
        EXPECT_TRUE(b >= 0 && b < n) << k;
      }
      if (part < 1.0) {
        EXPECT_GT(total, last * 2);  // the list outgrew the last one's buffers
      }
      last = total;
    }
  }
  omp_set_num_threads(1);
}

// Fewer particles than threads, no fluid or no boundary ones: threads whose
// blocks are empty still take part in the halo swap, and every row is the
// reference's.
TEST(NeighborGrid, RowsInTheFixedOrderWithEmptyBlocks) {
  sph::Box box;
  box.x0 = 0; box.x1 = 1.0; box.y0 = 0; box.y1 = 1.0;
  box.periodic_x = true;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n : {1, 2, 3, 7, 40})
    for (int fluid : {0, n / 2, n}) {
      Eigen::ArrayXd x(n), y(n);
      for (int i = 0; i < n; ++i) { x[i] = u(rng); y[i] = 0.5 * u(rng); }  // half the cells hold none
      for (int threads : {1, 2, 3, 4}) {
        omp_set_num_threads(threads);
        sph::NeighborGrid grid(box, 0.3);
        const std::string where = std::to_string(n) + " particles, " + std::to_string(fluid) + " fluid, " +
                                  std::to_string(threads) + " threads";
        grid.build(x, y, fluid);
        EXPECT_EQ(grid.pair_count(), expect_reference_rows(box, grid, x, y, fluid, where));
        grid.build(x, y, fluid);  // again, on the buffers the first build sized
        EXPECT_EQ(grid.pair_count(), expect_reference_rows(box, grid, x, y, fluid, where + ", rebuilt"));
      }
    }
  omp_set_num_threads(1);
}

// time_phases(): every build while attached adds each thread's phase
// times, which lie within the builds' wall time, with the rows and (on
// several threads) the halo swap among them; the lists are the untimed
// grid's; detached, the times stay as they were.
TEST(NeighborGrid, PhaseTimesAddUpWithinTheBuilds) {
  sph::Box box;
  box.x0 = 0; box.x1 = 2.0; box.y0 = 0; box.y1 = 1.5;
  box.periodic_x = box.periodic_y = true;
  const int n = 3000, fluid = 2500;
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> ux(box.x0, box.x1), uy(box.y0, box.y1);
  Eigen::ArrayXd x(n), y(n);
  for (int i = 0; i < n; ++i) { x[i] = ux(rng); y[i] = uy(rng); }
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    const std::string where = std::to_string(threads) + " threads";
    sph::NeighborGrid timed(box, 0.1), plain(box, 0.1);
    sph::PhaseTimes times;
    timed.time_phases(&times);
    const int builds = 5;
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < builds; ++k) timed.build(x, y, fluid);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    plain.build(x, y, fluid);
    ASSERT_EQ(times.calls, builds) << where;
    ASSERT_EQ(times.threads, threads) << where;
    for (int t = 0; t < threads; ++t) {
      double sum = 0;
      for (int p = 0; p < sph::NeighborGrid::kBuildPhases; ++p) {
        EXPECT_GE(times.seconds[t][p], 0.0) << where << ", thread " << t << ", phase " << p;
        sum += times.seconds[t][p];
      }
      EXPECT_GT(times.seconds[t][sph::NeighborGrid::kRows], 0.0) << where << ", thread " << t;
      EXPECT_EQ(times.seconds[t][sph::NeighborGrid::kHalos] > 0.0, threads > 1) << where << ", thread " << t;
      EXPECT_LE(sum, wall) << where << ", thread " << t;
    }
    for (int t = threads; t < sph::PhaseTimes::kThreads; ++t)
      for (double s : times.seconds[t]) EXPECT_EQ(s, 0.0) << where << ", untimed thread " << t;
    ASSERT_EQ(timed.pair_count(), plain.pair_count()) << where;
    for (int a = 0; a < n; ++a) {
      const auto r = timed.row(a), q = plain.row(a);
      ASSERT_TRUE(std::equal(r.begin, r.end, q.begin, q.end)) << where << ", row " << a;
    }
    const sph::PhaseTimes before = times;
    timed.time_phases(nullptr);
    timed.build(x, y, fluid);
    EXPECT_EQ(times.calls, before.calls) << where;
    EXPECT_EQ(times.seconds, before.seconds) << where;
  }
  omp_set_num_threads(1);
}

TEST(NeighborGrid, RowsInTheFixedOrderOnAnyThreadCountPeriodicX) { check_rows(true, false); }
TEST(NeighborGrid, RowsInTheFixedOrderOnAnyThreadCountPeriodicXY) { check_rows(true, true); }
TEST(NeighborGrid, RowsInTheFixedOrderOnAnyThreadCountClosedBox) { check_rows(false, false); }
TEST(NeighborGrid, RowsInTheFixedOrderOnAnyThreadCountSortedByCellPeriodicX) { check_rows(true, false, true); }
TEST(NeighborGrid, RowsInTheFixedOrderOnAnyThreadCountSortedByCellPeriodicXY) { check_rows(true, true, true); }
TEST(NeighborGrid, RowsInTheFixedOrderOnAnyThreadCountSortedByCellClosedBox) { check_rows(false, false, true); }

// Particles on the box's edges and corners, and just inside them, in boxes
// from the smallest a periodic side allows (three cells) up: every row holds
// exactly the pairs within the list radius under the minimum image (brute
// force), each once, in the reference's order.
void check_edges(bool periodic_x, bool periodic_y, double lx, double ly, bool by_cell = false) {
  sph::Box box;
  box.x0 = -0.7; box.x1 = box.x0 + lx; box.y0 = 0.3; box.y1 = box.y0 + ly;
  box.periodic_x = periodic_x;
  box.periodic_y = periodic_y;
  const double support = 0.3;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(box.x0, box.x1), uy(box.y0, box.y1), u(0, 1);
  std::vector<double> xs, ys;
  const double below_x1 = std::nextafter(box.x1, box.x0), below_y1 = std::nextafter(box.y1, box.y0);
  for (double ex : {box.x0, std::nextafter(box.x0, box.x1), below_x1})
    for (double ey : {box.y0, std::nextafter(box.y0, box.y1), below_y1}) {
      xs.push_back(ex); ys.push_back(ey);  // the corners
    }
  for (int i = 0; i < 40; ++i) {  // along the edges
    xs.push_back(i % 2 ? box.x0 : below_x1); ys.push_back(uy(rng));
    xs.push_back(ux(rng)); ys.push_back(i % 2 ? box.y0 : below_y1);
  }
  for (int i = 0; i < 20; ++i) {  // a cell width from the edges: the cell bounds
    xs.push_back(box.x0 + (i % 4) * lx / 3.0 * (1 - 1e-15)); ys.push_back(uy(rng));
  }
  while (xs.size() < 500) { xs.push_back(ux(rng)); ys.push_back(uy(rng)); }
  const int n = static_cast<int>(xs.size()), fluid = n - 60;
  if (by_cell) {  // fluid, then boundary particles sorted by cell: rows built two at a time
    const sph::NeighborGrid cells(box, support);
    std::vector<int> order(n);
    for (int i = 0; i < n; ++i) order[i] = i;
    const auto key = [&](int i) { return std::pair(i >= fluid, cells.cell_index(xs[i], ys[i])); };
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key(a) < key(b); });
    std::vector<double> sx(n), sy(n);
    for (int i = 0; i < n; ++i) { sx[i] = xs[order[i]]; sy[i] = ys[order[i]]; }
    xs.swap(sx);
    ys.swap(sy);
  }
  Eigen::ArrayXd x = Eigen::Map<Eigen::ArrayXd>(xs.data(), n), y = Eigen::Map<Eigen::ArrayXd>(ys.data(), n);
  for (int threads : {1, 2, 3}) {
    omp_set_num_threads(threads);
    sph::NeighborGrid grid(box, support);
    grid.build(x, y, fluid);
    const double radius = grid.support() + grid.skin();
    Pairs listed, expected;
    for (int a = 0; a < n; ++a) {
      const auto r = grid.row(a);
      for (const int* k = r.begin; k != r.end; ++k) EXPECT_TRUE(listed.insert({a, *k}).second) << a << " " << *k;
    }
    for (const auto& [a, b] : brute_force(box, x, y, radius))
      if (a < fluid || b < fluid) expected.insert({a, b});
    EXPECT_EQ(listed, expected) << threads << " threads";
    expect_reference_rows(box, grid, x, y, fluid, std::to_string(threads) + " threads");
    EXPECT_GT(listed.size(), 10u * n);
  }
  omp_set_num_threads(1);
}

// Three supports (+ skin) per periodic side, the fewest allowed, and more.
TEST(NeighborGrid, EdgeParticlesListedAsBruteForceSmallestPeriodicBox) { check_edges(true, true, 0.99, 1.0); }
TEST(NeighborGrid, EdgeParticlesListedAsBruteForcePeriodicXY) { check_edges(true, true, 2.3, 1.7); }
TEST(NeighborGrid, EdgeParticlesListedAsBruteForcePeriodicX) { check_edges(true, false, 1.3, 1.1); }
TEST(NeighborGrid, EdgeParticlesListedAsBruteForceClosedBox) { check_edges(false, false, 1.3, 1.1); }
// A closed box one cell wide and two cells high (list radius 0.33): each
// thread's cells and their neighbours reach past no side.
TEST(NeighborGrid, EdgeParticlesListedAsBruteForceClosedBoxOfOneByTwoCells) { check_edges(false, false, 0.5, 0.7); }
TEST(NeighborGrid, EdgeParticlesListedAsBruteForceSortedByCellClosedBoxOfOneByTwoCells) {
  check_edges(false, false, 0.5, 0.7, true);
}
TEST(NeighborGrid, EdgeParticlesListedAsBruteForceSortedByCellClosedBoxOfTwoByOneCells) {
  check_edges(false, false, 0.7, 0.5, true);
}
// Particles in cell order, as the solver keeps them: consecutive rows share
// their cell's candidates.
TEST(NeighborGrid, EdgeParticlesListedAsBruteForceSortedByCellSmallestPeriodicBox) {
  check_edges(true, true, 0.99, 1.0, true);
}
TEST(NeighborGrid, EdgeParticlesListedAsBruteForceSortedByCellPeriodicXY) { check_edges(true, true, 2.3, 1.7, true); }
TEST(NeighborGrid, EdgeParticlesListedAsBruteForceSortedByCellClosedBox) { check_edges(false, false, 1.3, 1.1, true); }

// The adaptive skin: larger when particles move further per update() call,
// within its bounds, and the lists stay complete throughout.
TEST(NeighborGrid, AdaptiveSkinFollowsTheDisplacementPerCall) {
  sph::Box box;
  box.x0 = 0; box.x1 = 4; box.y0 = 0; box.y1 = 3;
  box.periodic_x = box.periodic_y = true;
  const double support = 0.3;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> ux(box.x0, box.x1), uy(box.y0, box.y1), angle(0, 6.283);
  const int n = 600;
  Eigen::ArrayXd x0(n), y0(n), vx(n), vy(n);
  for (int i = 0; i < n; ++i) {
    x0[i] = ux(rng); y0[i] = uy(rng);
    const double phi = angle(rng);
    vx[i] = std::cos(phi); vy[i] = std::sin(phi);
  }
  sph::NeighborGrid::Skin policy;
  policy.adaptive = true;
  auto skin_after = [&](double step) {  // moving `step` supports a call
    sph::NeighborGrid grid(box, support, policy);
    Eigen::ArrayXd x = x0, y = y0;
    grid.build(x, y);
    for (int call = 0; call < 60; ++call) {
      x += step * support * vx;
      y += step * support * vy;
      for (int i = 0; i < n; ++i) box.wrap(x[i], y[i]);
      grid.update(x, y);
      Pairs found;
      for (int a = 0; a < n; ++a)
        grid.for_each_neighbor(a, x, y, [&](int b, double, double, double r2) {
          if (r2 < support * support) found.insert({a, b});
        });
      EXPECT_EQ(found, brute_force(box, x, y, support)) << "call " << call;
      EXPECT_GE(grid.skin(), policy.min_fraction * support * (1 - 1e-12));
      EXPECT_LE(grid.skin(), policy.max_fraction * support * (1 + 1e-12));
    }
    return grid.skin();
  };
  const double slow = skin_after(0.001), fast = skin_after(0.05), faster = skin_after(2.0);
  EXPECT_LT(slow, 0.1 * support);  // slow motion: a skin thinner than the fixed one
  EXPECT_LT(slow, fast);
  EXPECT_LT(fast, faster);
  EXPECT_NEAR(faster, policy.max_fraction * support, 1e-12);  // bounded
}

}  // namespace

// pair_reach() bounds every listed pair's distance after update(): particles
// moved by random steps (each update() call either keeps the lists, all
// displacements under half the skin, or rebuilds them) stay within it. A
// bound of support + skin (the list radius at the build) fails here.
TEST(NeighborGrid, PairReachBoundsEveryListedPairAfterUpdate) {
  sph::Box box;
  box.x1 = box.y1 = 1.0;
  box.periodic_x = box.periodic_y = true;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1), step(-1, 1);
  const int n = 400;
  Eigen::ArrayXd x(n), y(n);
  for (int i = 0; i < n; ++i) { x[i] = u(rng); y[i] = u(rng); }
  sph::NeighborGrid grid(box, 0.2);
  grid.build(x, y);
  double farthest = 0;
  for (int call = 0; call < 60; ++call) {
    for (int i = 0; i < n; ++i) {
      double xi = x[i] + 0.004 * step(rng), yi = y[i] + 0.004 * step(rng);
      box.wrap(xi, yi);
      x[i] = xi;
      y[i] = yi;
    }
    grid.update(x, y);
    for (int a = 0; a < n; ++a) {
      const auto r = grid.row(a);
      for (const int* k = r.begin; k != r.end; ++k) {
        double dx = x[a] - x[*k], dy = y[a] - y[*k];
        box.min_image(dx, dy);
        const double d = std::hypot(dx, dy);
        ASSERT_LT(d, grid.pair_reach()) << "call " << call;
        farthest = std::max(farthest, d);
      }
    }
  }
  EXPECT_GT(grid.builds(), 1);  // the walk used the skin up at least once
  EXPECT_GT(farthest, grid.support());  // lists reach past the support, into the skin
}
