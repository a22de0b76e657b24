#include "launcher/isolate.hpp"

#include "launcher/process.hpp"
#include "launcher/resolve.hpp"

#include <cerrno>
#include <cstring>
#include <sched.h>
#include <stdexcept>
#include <unistd.h>

namespace launcher {

namespace {
std::string ip_program() {
  for (const char* dir : {"/usr/sbin", "/sbin", "/usr/bin", "/bin"}) {
    const std::string p = find_program("ip", dir);
    if (!p.empty()) return p;
  }
  throw std::runtime_error("--isolate: cannot find the 'ip' program (package iproute2)");
}
}  // namespace

void isolate_network(const std::function<void(const std::string&)>& say) {
  const std::string ip = ip_program();  // before unshare: nothing to undo if it is missing
  if (::unshare(CLONE_NEWNET) != 0) {
    const int err = errno;
    throw std::runtime_error(std::string("--isolate: unshare(CLONE_NEWNET) failed: ") + std::strerror(err) +
                             (err == EPERM ? " (needs root or CAP_SYS_ADMIN)" : ""));
  }
  const std::vector<std::vector<std::string>> steps = {
      {ip, "link", "set", "lo", "up"},
      {ip, "link", "set", "lo", "multicast", "on"},
      {ip, "route", "add", "224.0.0.0/4", "dev", "lo"},
  };
  for (const auto& argv : steps) {
    const ExitStatus st = run_to_completion(argv);
    std::string cmd;
    for (size_t i = 1; i < argv.size(); ++i) cmd += (i > 1 ? " " : "") + argv[i];
    if (st.signaled || st.value != 0) throw std::runtime_error("--isolate: 'ip " + cmd + "' " + st.describe());
  }
  say("isolated: private network namespace, loopback only, multicast on");
}

}  // namespace launcher
