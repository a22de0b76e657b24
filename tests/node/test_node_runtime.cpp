// Node runtime: URL resolution keeps traffic on the host, channel remaps,
// and heartbeats over memq://.
#include "node/lcm_url.hpp"
#include "node/params.hpp"
#include "node/runtime.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

namespace {

TEST(LcmUrl, DefaultIsHostLocalWithLargeReceiveBuffer) {
  unsetenv("LCM_DEFAULT_URL");
  const std::string url = node::resolve_lcm_url("");
  EXPECT_EQ(url, "udpm://239.255.76.67:7667?ttl=0&recv_buf_size=8388608");
}

TEST(LcmUrl, AddsTtlZeroButKeepsWhatTheUserSet) {
  EXPECT_EQ(node::resolve_lcm_url("udpm://239.255.76.67:7700"),
            "udpm://239.255.76.67:7700?ttl=0&recv_buf_size=8388608");
  EXPECT_EQ(node::resolve_lcm_url("udpm://239.255.76.67:7700?recv_buf_size=1000&ttl=0"),
            "udpm://239.255.76.67:7700?recv_buf_size=1000&ttl=0");
  EXPECT_EQ(node::resolve_lcm_url("memq://"), "memq://");
}

TEST(LcmUrl, EnvironmentComesBeforeTheDefault) {
  setenv("LCM_DEFAULT_URL", "udpm://239.255.76.67:7801?ttl=0", 1);
  EXPECT_EQ(node::resolve_lcm_url(""), "udpm://239.255.76.67:7801?ttl=0&recv_buf_size=8388608");
  EXPECT_EQ(node::resolve_lcm_url("memq://"), "memq://");
  unsetenv("LCM_DEFAULT_URL");
}

TEST(Channels, RemapRenamesOnlyWhatItNames) {
  node::ChannelMap map({"SPH_STATE=RUN2_STATE"});
  EXPECT_EQ(map(node::channel::kState), "RUN2_STATE");
  EXPECT_EQ(map(node::channel::kDiagnostics), "SPH_DIAGNOSTICS");
  EXPECT_THROW(node::ChannelMap({"SPH_STATE"}), std::invalid_argument);
  EXPECT_THROW(node::ChannelMap({"SPH_STATE=lower"}), std::invalid_argument);
  EXPECT_THROW(node::ChannelMap({"SPH_STATE=" + std::string(64, 'A')}), std::invalid_argument);
}

class HeartbeatSink {
 public:
  void on(const lcm::ReceiveBuffer*, const std::string&, const sphlcm::heartbeat_t* hb) {
    beats.push_back(*hb);
  }
  std::vector<sphlcm::heartbeat_t> beats;
};

TEST(NodeRuntime, PublishesHeartbeatsOnTheRemappedChannel) {
  auto lcm = std::make_shared<lcm::LCM>("memq://");
  HeartbeatSink sink;
  lcm->subscribe("OTHER_HEARTBEAT", &HeartbeatSink::on, &sink);
  node::NodeOptions options;
  options.shared_lcm = lcm;
  options.remaps = {"SPH_HEARTBEAT=OTHER_HEARTBEAT"};
  node::NodeRuntime rt("test_node", options);
  rt.set_run_id(42);
  rt.set_state(sphlcm::heartbeat_t::RUNNING, "busy");
  while (lcm->handleTimeout(0) > 0) {}
  ASSERT_EQ(sink.beats.size(), 2u);  // one at start, one on the state change
  EXPECT_EQ(sink.beats[0].state, sphlcm::heartbeat_t::STARTING);
  EXPECT_EQ(sink.beats[1].node, "test_node");
  EXPECT_EQ(sink.beats[1].state, sphlcm::heartbeat_t::RUNNING);
  EXPECT_EQ(sink.beats[1].text, "busy");
  EXPECT_EQ(sink.beats[1].run_id, 42);
  EXPECT_EQ(sink.beats[1].pid, getpid());
}

}  // namespace

TEST(Params, FileKeysBecomeOptionsAndTheCommandLineWins) {
  const std::string file = testing::TempDir() + "/node_params.yaml";
  std::ofstream(file) << "timeout: 5\nremap: [SPH_STATE=A_STATE, SPH_DIAGNOSTICS=A_DIAG]\n";
  const char* argv[] = {"node", "--quiet", "--params", file.c_str(), "--set", "timeout=7"};
  auto known = [](const std::string& k) { return k == "timeout" || k == "remap" || k == "quiet"; };
  const auto args = node::expand_params(6, argv, known);
  EXPECT_EQ(args, (std::vector<std::string>{"--timeout=5", "--remap=SPH_STATE=A_STATE",
                                            "--remap=SPH_DIAGNOSTICS=A_DIAG", "--quiet", "--timeout=7"}));
}

TEST(Params, UnknownKeysAndMissingFilesAreNamed) {
  auto known = [](const std::string& k) { return k == "timeout"; };
  const std::string file = testing::TempDir() + "/node_params_bad.yaml";
  std::ofstream(file) << "timout: 5\n";
  auto message = [&](std::vector<const char*> argv) {
    try {
      node::expand_params(static_cast<int>(argv.size()), argv.data(), known);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message({"node", "--params", file.c_str()}).find(file + ": unknown key 'timout'"), std::string::npos);
  EXPECT_NE(message({"node", "--set", "nope=1"}).find("--set nope: unknown key 'nope'"), std::string::npos);
  EXPECT_NE(message({"node", "--params", "/no/such.yaml"}).find("/no/such.yaml: cannot open"), std::string::npos);
  EXPECT_NE(message({"node", "--set", "timeout"}).find("expected key=value"), std::string::npos);
}
