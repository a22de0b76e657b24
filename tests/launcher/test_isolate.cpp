// sph_launch --isolate end to end (root only): the nodes run in a network
// namespace of their own, with loopback multicast, and READY is heard there.
#include "launch_test_util.hpp"

#include "launcher/process.hpp"

#include <sys/stat.h>

using namespace launcher;
using namespace launch_test;

namespace {
std::string own_net_ns() {
  std::error_code ec;
  return fs::read_symlink("/proc/self/ns/net", ec).string();
}
}  // namespace

TEST(launch_isolate, NodesRunInPrivateNamespaceWithMulticast) {
  if (::geteuid() != 0) GTEST_SKIP() << "--isolate needs root";
  TempDir dir;
  write_file(dir / "l.yaml",
             "run: {root: runs, name: iso}\n"
             "nodes:\n"
             "  - {name: beat, exec: " LAUNCH_TEST_READY_NODE ", args: [beat], wait_ready: true, ready_timeout: 5}\n"
             "  - {name: routes, exec: ip, args: [route, show, table, all]}\n"
             "  - {name: ns, exec: readlink, args: [/proc/self/ns/net], required: true, stop_grace: 1}\n");
  SpawnSpec spec;
  spec.argv = {std::string(SPHLCM_BINARY_DIR) + "/bin/sph_launch", dir / "l.yaml", "--isolate"};
  spec.env = environment_with({{"LCM_DEFAULT_URL", ""}});
  spec.pipe_stderr = false;
  Child child = Child::start(spec);
  std::string output;
  char buf[4096];
  for (ssize_t n; (n = ::read(child.stdout_fd(), buf, sizeof buf)) != 0;)
    if (n > 0) output.append(buf, static_cast<size_t>(n));
    else if (errno != EAGAIN && errno != EINTR) break;
    else ::usleep(10000);
  const ExitStatus st = child.wait();
  ASSERT_EQ(st.code(), 0) << output;

  const std::string ns = read_file(dir / "runs/iso/ns.log");
  EXPECT_EQ(ns.rfind("net:[", 0), 0u) << ns;
  EXPECT_NE(ns, own_net_ns() + "\n") << "the node shares the test's network namespace";
  EXPECT_NE(read_file(dir / "runs/iso/routes.log").find("224.0.0.0/4 dev lo"), std::string::npos);
  EXPECT_NE(output.find("[launch] beat is ready"), std::string::npos) << output;
  EXPECT_NE(output.find("beat    exited 0 (stopped by the launcher with SIGINT)"), std::string::npos) << output;
  EXPECT_NE(read_file(dir / "runs/iso/launch.yaml").find("isolate: true"), std::string::npos);
}
