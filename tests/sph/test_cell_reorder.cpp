// Reordering the fluid particles by cell: a permutation of every
// per-particle array into cell order, and the physics does not see it.
#include "sph/cell_reorder.hpp"
#include "sph/simulation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>
#include <vector>

namespace {

TEST(CountingSort, StableByKeyWithStarts) {
  const std::vector<int> keys{3, 0, 2, 3, 0, 1, 3};
  std::vector<int> start, order;
  sph::counting_sort(keys, 5, start, order);
  EXPECT_EQ(order, (std::vector<int>{1, 4, 5, 2, 0, 3, 6}));
  EXPECT_EQ(start, (std::vector<int>{0, 2, 3, 4, 7, 7}));
}

// One particle's values across every per-particle array.
using Record = std::vector<double>;
std::vector<Record> records(sph::Particles& P, int lo, int hi) {
  std::vector<Record> out;
  for (int i = lo; i < hi; ++i) {
    Record r;
    for (const Eigen::ArrayXd* a : P.per_particle()) r.push_back((*a)[i]);
    out.push_back(r);
  }
  return out;
}

TEST(CellReorder, PermutesFluidIntoCellOrderAndLeavesBoundaryInPlace) {
  sph::Box box;
  box.x0 = 0; box.x1 = 2; box.y0 = -0.3; box.y1 = 1.3;
  box.periodic_x = true;
  const int fluid = 500, boundary = 60;
  sph::Particles P;
  P.resize(fluid, boundary);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(0, 2), uy(-0.3, 1.3), any(-1, 1);
  for (int i = 0; i < P.size(); ++i) {
    P.x[i] = ux(rng);
    P.y[i] = uy(rng);
    for (Eigen::ArrayXd* a : P.per_particle())
      if (a != &P.x && a != &P.y) (*a)[i] = any(rng);
  }
  auto fluid_before = records(P, 0, fluid);
  const auto boundary_before = records(P, fluid, P.size());

  sph::NeighborGrid grid(box, 0.2);
  sph::CellReorder reorder;
  reorder.apply(P, grid);

  for (int i = 1; i < fluid; ++i)
    ASSERT_LE(grid.cell_index(P.x[i - 1], P.y[i - 1]), grid.cell_index(P.x[i], P.y[i])) << i;
  // The same particles, each with all of its values: a permutation.
  auto fluid_after = records(P, 0, fluid);
  std::sort(fluid_before.begin(), fluid_before.end());
  std::sort(fluid_after.begin(), fluid_after.end());
  EXPECT_EQ(fluid_after, fluid_before);
  EXPECT_EQ(records(P, fluid, P.size()), boundary_before);
  EXPECT_EQ(P.fluid, fluid);
}

// Reordering changes only the order of the sums: the same flow to round-off.
TEST(CellReorder, PoiseuilleProfileDoesNotDependOnTheOrder) {
  auto profile_with = [](int every) {
    const auto config = sph::Config::load(
        std::string(SPHLCM_SOURCE_DIR) + "/config/poiseuille.yaml",
        {"time.t_end=0.05", "geometry.particles_across=16", "sph.reorder_every=" + std::to_string(every)});
    sph::Simulation sim(config);
    while (!sim.finished()) sim.advance();
    return std::make_tuple(*sim.measure().profile, sim.step(), sim.neighbor_list_builds());
  };
  const auto [never, steps, builds_never] = profile_with(0);
  const auto [often, steps_often, builds_often] = profile_with(3);
  ASSERT_EQ(steps, steps_often);
  EXPECT_GT(builds_often, builds_never) << "every reorder rebuilds the lists";
  ASSERT_EQ(never.u.size(), often.u.size());
  const double peak = *std::max_element(never.u_exact.begin(), never.u_exact.end());
  ASSERT_GT(peak, 0);
  for (size_t k = 0; k < never.u.size(); ++k) {
    EXPECT_EQ(never.count[k], often.count[k]) << k;
    EXPECT_NEAR(never.u[k], often.u[k], 1e-10 * peak) << k;
  }
}

// A run whose particles are out of cell order (here: shuffled, as a
// checkpoint could load them) reorders at its next step, long before
// sph.reorder_every, and not again while they stay in order.
TEST(CellReorder, ARunReordersOnceItsParticlesAreOutOfCellOrder) {
  const auto config = sph::Config::load(std::string(SPHLCM_SOURCE_DIR) + "/config/poiseuille.yaml",
                                        {"geometry.particles_across=16", "sph.reorder_every=100000"});
  sph::Simulation sim(config);
  sim.advance();
  EXPECT_LT(sim.out_of_order(), sph::Simulation::kReorderOutOfOrder);
  const long before = sim.reorders();
  sph::RestartState s = sim.restart_state();
  const int fluid = sim.particles().fluid;
  std::vector<int> perm(fluid);
  for (int i = 0; i < fluid; ++i) perm[i] = i;
  std::shuffle(perm.begin(), perm.end(), std::mt19937(5));
  for (Eigen::ArrayXd* a : {&s.x, &s.y, &s.u, &s.v, &s.rho, &s.m, &s.visc_ax, &s.visc_ay}) {
    if (a->size() == 0) continue;
    const Eigen::ArrayXd from = *a;
    for (int i = 0; i < fluid; ++i) (*a)[i] = from[perm[i]];
  }
  sim.restore(s);
  EXPECT_GT(sim.out_of_order(), 0.3);  // about half, for a random order
  sim.advance();
  EXPECT_EQ(sim.reorders(), before + 1);
  for (int i = 0; i < 20; ++i) sim.advance();
  EXPECT_EQ(sim.reorders(), before + 1);
  EXPECT_LT(sim.out_of_order(), sph::Simulation::kReorderOutOfOrder);
}

}  // namespace
