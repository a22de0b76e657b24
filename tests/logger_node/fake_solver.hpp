// Synthetic solver traffic, for logger tests that need no simulation.
#pragma once

#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <set>
#include <string>

class FakeSolver {
 public:
  explicit FakeSolver(lcm::LCM& lcm) : lcm_(lcm) {}

  void run_info(const std::string& case_name = "poiseuille",
                const std::string& formulation = "asymmetric");
  void heartbeat(int8_t state);
  // One snapshot of `chunks` chunks of n particles; chunk indices in `skip`
  // are left out, as if LCM lost them.
  void state(int64_t step, int chunks, int n, const std::set<int>& skip = {});
  // Raw bytes on a channel.
  void raw(const std::string& channel, const std::string& bytes);

  int64_t run_id = 4242;
  int64_t start_utime = 1700000000000000;  // fixed: the auto-named directory is predictable

 private:
  lcm::LCM& lcm_;
};
