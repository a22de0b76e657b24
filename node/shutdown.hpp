// Clean stop on SIGINT / SIGTERM: the handler only sets a flag; node loops
// poll it between handleTimeout calls (which return -1 with EINTR on a signal).
#pragma once

namespace node {

// Installs the handlers (idempotent) and clears the flag.
void install_stop_handlers();
bool stop_requested();
// For tests and in-process shutdown.
void request_stop();
void clear_stop();

}  // namespace node
