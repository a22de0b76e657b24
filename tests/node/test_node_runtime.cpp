// Node runtime: URL resolution keeps traffic on the host, channel remaps,
// and heartbeats over memq://.
#include "node/lcm_url.hpp"
#include "node/runtime.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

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
