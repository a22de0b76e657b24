// --isolate: a private network namespace for the launcher and every node it
// starts, with only loopback (multicast on), so a run cannot hear or disturb
// any other LCM traffic. Needs root or CAP_SYS_ADMIN.
#pragma once

#include <functional>
#include <string>

namespace launcher {

// unshare(CLONE_NEWNET), then `ip link set lo up`, `ip link set lo multicast
// on`, `ip route add 224.0.0.0/4 dev lo`. Call while single-threaded and
// before opening any socket. Throws std::runtime_error with the reason.
void isolate_network(const std::function<void(const std::string&)>& say);

}  // namespace launcher
