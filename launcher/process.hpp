// One child process: fork + execve (never a shell), its own process group,
// stdout and stderr on pipes (or inherited), reaped without blocking.
#pragma once

#include <optional>
#include <string>
#include <sys/types.h>
#include <utility>
#include <vector>

namespace launcher {

struct ExitStatus {
  bool signaled = false;
  int value = 0;  // exit code, or the signal number if signaled

  static ExitStatus from_wait(int status);
  // What a shell would report: the code, or 128 + signal.
  int code() const { return signaled ? 128 + value : value; }
  std::string describe() const;  // "exited 0", "killed by SIGINT"
};

// "SIGINT", or "signal 42".
std::string signal_name(int sig);

struct SpawnSpec {
  std::vector<std::string> argv;  // argv[0]: the path to execute
  std::vector<std::string> env;   // the whole environment, NAME=value
  bool pipe_stdout = true;        // false: write straight to stdout_target
  bool pipe_stderr = true;        // false: inherit the launcher's
  int stdout_target = 1;          // e.g. the launcher's terminal
};

// This process's environment with `extra` set on top.
std::vector<std::string> environment_with(const std::vector<std::pair<std::string, std::string>>& extra);

class Child {
 public:
  // Starts the program; throws std::runtime_error if fork or execve fails
  // (the exec error is reported back through a close-on-exec pipe).
  static Child start(const SpawnSpec& spec);

  Child() = default;
  Child(Child&& other) noexcept;
  Child& operator=(Child&& other) noexcept;
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  ~Child();  // closes the pipes; never kills

  pid_t pid() const { return pid_; }
  bool running() const { return pid_ > 0 && !status_; }
  const std::optional<ExitStatus>& status() const { return status_; }
  // Read ends, non-blocking; -1 when not piped or closed.
  int stdout_fd() const { return out_fd_; }
  int stderr_fd() const { return err_fd_; }
  void close_fd(int fd);

  // Reaps the child if it has exited; returns its status from then on.
  std::optional<ExitStatus> try_wait();
  ExitStatus wait();
  // Sends `sig` to the child's whole process group.
  void signal(int sig) const;

 private:
  void release();
  pid_t pid_ = -1;
  int out_fd_ = -1;
  int err_fd_ = -1;
  std::optional<ExitStatus> status_;
};

// Runs a program to completion with inherited stdout/stderr.
ExitStatus run_to_completion(const std::vector<std::string>& argv);

}  // namespace launcher
