// No heap allocation inside the step loop: once a run has taken its first
// steps, advance() reuses every buffer, through list rebuilds and reorders
// too. Counts every call of glibc's allocation functions (malloc, calloc,
// realloc, aligned_alloc, posix_memalign, memalign: operator new, Eigen and
// the aligned neighbour list all end in one of them), replaced in this test
// binary only and forwarded to glibc's own. Runs on two threads: on one,
// libgomp itself allocates a small team record for every parallel region
// (its own pooling starts at two threads), which is not the solver's.
#include "sph/simulation.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace {
std::atomic<long> allocations{0};
}

extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);

void* malloc(size_t n) {
  ++allocations;
  return __libc_malloc(n);
}
void* calloc(size_t n, size_t size) {
  ++allocations;
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t n) {
  ++allocations;
  return __libc_realloc(p, n);
}
void* memalign(size_t alignment, size_t n) {
  ++allocations;
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(size_t alignment, size_t n) {
  ++allocations;
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, size_t alignment, size_t n) {
  ++allocations;
  void* p = __libc_memalign(alignment, n);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
}

namespace {

struct Case {
  const char* file;
  std::vector<std::string> overrides;
};
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.file;
  for (const auto& o : c.overrides) *os << "," << o;
}

class NoAllocation : public testing::TestWithParam<Case> {};

TEST_P(NoAllocation, StepsAllocateNothingOnceWarm) {
  const Case& c = GetParam();
  omp_set_num_threads(2);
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
  // The counted steps must include list rebuilds and reorders, the steps
  // most likely to allocate.
  EXPECT_GE(sim.neighbor_list_builds() - builds, 4);
  EXPECT_GE(sim.reorders(), 5);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, NoAllocation,
    testing::Values(Case{"poiseuille.yaml", {"geometry.particles_across=12"}},
                    Case{"poiseuille.yaml", {"geometry.particles_across=12", "time.integrator=leapfrog"}},
                    Case{"couette.yaml", {"geometry.particles_across=12", "sph.density=continuity",
                                          "sph.wall=morris"}},
                    Case{"cylinder_lattice_re003.yaml", {"geometry.spacing=4e-3"}},
                    Case{"poiseuille.yaml", {"geometry.particles_across=12", "sph.regularisation=transport_velocity"}},
                    Case{"poiseuille.yaml", {"geometry.particles_across=12", "sph.wall=adami", "time.viscous=implicit"}},
                    Case{"poiseuille.yaml", {"geometry.particles_across=12", "time.viscous=implicit"}},
                    Case{"couette.yaml", {"geometry.particles_across=12", "sph.wall=morris", "time.viscous=implicit",
                                          "time.viscous_theta=0.5"}}),
    [](const testing::TestParamInfo<Case>& info) { return std::to_string(info.index); });

}  // namespace
