// No heap allocation inside the step loop: once a run has taken its first
// steps, advance() reuses every buffer, through list rebuilds and reorders
// too. Counts calls of the global operator new (replaced in this test
// binary only).
#include "sph/simulation.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

namespace {
std::atomic<long> allocations{0};
}

void* operator new(std::size_t n) {
  ++allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace {

struct Case {
  const char* file;
  std::vector<std::string> overrides;
};

class NoAllocation : public testing::TestWithParam<Case> {};

TEST_P(NoAllocation, StepsAllocateNothingOnceWarm) {
  const Case& c = GetParam();
  std::vector<std::string> overrides = c.overrides;
  overrides.push_back("sph.reorder_every=5");
  overrides.push_back("time.t_end=1e9");
  const auto config = sph::Config::load(std::string(SPHLCM_SOURCE_DIR) + "/config/" + c.file, overrides);
  sph::Simulation sim(config);
  for (int i = 0; i < 6; ++i) sim.advance();  // first lists, a reorder, integrator buffers
  const long builds = sim.neighbor_list_builds();
  const long before = allocations.load();
  for (int i = 0; i < 20; ++i) sim.advance();
  EXPECT_EQ(allocations.load() - before, 0);
  EXPECT_GE(sim.neighbor_list_builds() - builds, 4) << "the counted steps must rebuild the lists";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, NoAllocation,
    testing::Values(Case{"poiseuille.yaml", {"geometry.particles_across=12"}},
                    Case{"poiseuille.yaml", {"geometry.particles_across=12", "time.integrator=leapfrog"}},
                    Case{"couette.yaml", {"geometry.particles_across=12", "sph.density=continuity",
                                          "sph.wall=morris"}},
                    Case{"cylinder_lattice_re003.yaml", {"geometry.spacing=4e-3"}}),
    [](const testing::TestParamInfo<Case>& info) { return std::to_string(info.index); });

}  // namespace
