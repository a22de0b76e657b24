// Test helper: a node that says READY on the heartbeat channel and then
// beats until SIGINT/SIGTERM. Usage: launch_test_ready_node NAME
#include "node/runtime.hpp"
#include "node/shutdown.hpp"

#include <cstdio>
#include <thread>

int main(int argc, char** argv) {
  node::install_stop_handlers();
  node::NodeOptions options;
  try {
    node::NodeRuntime runtime(argc > 1 ? argv[1] : "ready_node", options);
    runtime.set_state(sphlcm::heartbeat_t::READY, "test helper");
    std::printf("ready on %s\n", runtime.url().c_str());
    std::fflush(stdout);
    while (!node::stop_requested()) {
      runtime.tick();
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ready_node: %s\n", e.what());
    return 1;
  }
  return 0;
}
