// Runs a shipped channel case to t_end and returns its profile errors.
#pragma once

#include "sph/simulation.hpp"

#include <string>
#include <vector>

inline sph::ProfileErrors run_channel(const std::string& name, std::vector<std::string> overrides) {
  const auto config = sph::Config::load(std::string(SPHLCM_SOURCE_DIR) + "/config/" + name + ".yaml",
                                        overrides);
  sph::Simulation sim(config);
  while (!sim.finished()) sim.advance();
  return sph::profile_errors(*sim.measure().profile);
}
