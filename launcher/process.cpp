#include "launcher/process.hpp"

#include <cerrno>
#include <climits>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace launcher {

ExitStatus ExitStatus::from_wait(int status) {
  if (WIFSIGNALED(status)) return {true, WTERMSIG(status)};
  return {false, WEXITSTATUS(status)};
}

std::string ExitStatus::describe() const {
  return signaled ? "killed by " + signal_name(value) : "exited " + std::to_string(value);
}

std::string signal_name(int sig) {
  switch (sig) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGKILL: return "SIGKILL";
    case SIGHUP: return "SIGHUP";
    case SIGQUIT: return "SIGQUIT";
    case SIGABRT: return "SIGABRT";
    case SIGSEGV: return "SIGSEGV";
    case SIGBUS: return "SIGBUS";
    case SIGFPE: return "SIGFPE";
    case SIGILL: return "SIGILL";
    case SIGPIPE: return "SIGPIPE";
    case SIGALRM: return "SIGALRM";
    case SIGUSR1: return "SIGUSR1";
    case SIGUSR2: return "SIGUSR2";
    default: return "signal " + std::to_string(sig);
  }
}

std::vector<std::string> environment_with(const std::vector<std::pair<std::string, std::string>>& extra) {
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e) {
    const std::string entry = *e;
    const std::string name = entry.substr(0, entry.find('='));
    bool replaced = false;
    for (const auto& kv : extra) replaced = replaced || kv.first == name;
    if (!replaced) env.push_back(entry);
  }
  for (const auto& [name, value] : extra) env.push_back(name + "=" + value);
  return env;
}

namespace {

void make_pipe(int fds[2]) {
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
}

std::vector<char*> c_strings(const std::vector<std::string>& v) {
  std::vector<char*> out;
  for (const auto& s : v) out.push_back(const_cast<char*>(s.c_str()));
  out.push_back(nullptr);
  return out;
}

void close_if_open(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

// In the forked child: only async-signal-safe calls until execve.
[[noreturn]] void exec_child(const SpawnSpec& spec, char* const* argv, char* const* envp, int out_w, int err_w,
                             int null_fd, int report_w) {
  ::setpgid(0, 0);  // own group: the terminal's Ctrl-C reaches the launcher only
  // Dispositions set to "ignore" survive execve; the nodes expect defaults.
  for (int sig : {SIGINT, SIGTERM, SIGPIPE, SIGCHLD, SIGHUP, SIGQUIT}) ::signal(sig, SIG_DFL);
  sigset_t none;
  sigemptyset(&none);
  ::sigprocmask(SIG_SETMASK, &none, nullptr);
  ::dup2(null_fd, STDIN_FILENO);
  ::dup2(spec.pipe_stdout ? out_w : spec.stdout_target, STDOUT_FILENO);
  if (spec.pipe_stderr) ::dup2(err_w, STDERR_FILENO);
  // Other children's pipes, log files, LCM sockets: not this node's business.
  ::syscall(SYS_close_range, 3U, ~0U, 4U /* CLOSE_RANGE_CLOEXEC */);
  ::execve(argv[0], argv, envp);
  const int err = errno;
  (void)!::write(report_w, &err, sizeof err);
  ::_exit(127);
}

}  // namespace

Child Child::start(const SpawnSpec& spec) {
  if (spec.argv.empty()) throw std::runtime_error("empty command");
  auto argv = c_strings(spec.argv);
  auto envp = c_strings(spec.env);
  int out[2] = {-1, -1}, err[2] = {-1, -1}, report[2] = {-1, -1};
  const int null_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  if (null_fd < 0) throw std::runtime_error(std::string("/dev/null: ") + std::strerror(errno));
  try {
    if (spec.pipe_stdout) make_pipe(out);
    if (spec.pipe_stderr) make_pipe(err);
    make_pipe(report);
  } catch (...) {
    for (int fd : {out[0], out[1], err[0], err[1], report[0], report[1], null_fd}) if (fd >= 0) ::close(fd);
    throw;
  }
  const pid_t pid = ::fork();
  if (pid == 0) exec_child(spec, argv.data(), envp.data(), out[1], err[1], null_fd, report[1]);
  const int fork_errno = errno;
  for (int fd : {out[1], err[1], report[1], null_fd}) if (fd >= 0) ::close(fd);
  if (pid < 0) {
    for (int fd : {out[0], err[0], report[0]}) if (fd >= 0) ::close(fd);
    throw std::runtime_error(std::string("fork: ") + std::strerror(fork_errno));
  }
  ::setpgid(pid, pid);  // also here, so the group exists before we might signal it

  Child c;
  c.pid_ = pid;
  c.out_fd_ = out[0];
  c.err_fd_ = err[0];
  // The report pipe closes on a successful exec, or carries exec's errno.
  int exec_errno = 0;
  ssize_t n;
  do n = ::read(report[0], &exec_errno, sizeof exec_errno);
  while (n < 0 && errno == EINTR);
  ::close(report[0]);
  if (n == sizeof exec_errno) {
    c.wait();
    throw std::runtime_error("cannot execute " + spec.argv[0] + ": " + std::strerror(exec_errno));
  }
  for (int fd : {c.out_fd_, c.err_fd_})
    if (fd >= 0) ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  return c;
}

Child::Child(Child&& o) noexcept { *this = std::move(o); }

Child& Child::operator=(Child&& o) noexcept {
  if (this != &o) {
    release();
    pid_ = std::exchange(o.pid_, -1);
    out_fd_ = std::exchange(o.out_fd_, -1);
    err_fd_ = std::exchange(o.err_fd_, -1);
    status_ = std::exchange(o.status_, std::nullopt);
  }
  return *this;
}

Child::~Child() { release(); }

void Child::release() {
  close_if_open(out_fd_);
  close_if_open(err_fd_);
}

void Child::close_fd(int fd) {
  if (fd == out_fd_) close_if_open(out_fd_);
  if (fd == err_fd_) close_if_open(err_fd_);
}

std::optional<ExitStatus> Child::try_wait() {
  if (status_ || pid_ <= 0) return status_;
  int status = 0;
  const pid_t r = ::waitpid(pid_, &status, WNOHANG);
  if (r == pid_) status_ = ExitStatus::from_wait(status);
  return status_;
}

ExitStatus Child::wait() {
  while (!status_) {
    int status = 0;
    const pid_t r = ::waitpid(pid_, &status, 0);
    if (r == pid_) status_ = ExitStatus::from_wait(status);
    else if (r < 0 && errno != EINTR) status_ = ExitStatus{false, 127};
  }
  return *status_;
}

void Child::signal(int sig) const {
  if (pid_ > 0) ::kill(-pid_, sig);
}

ExitStatus run_to_completion(const std::vector<std::string>& argv) {
  SpawnSpec spec;
  spec.argv = argv;
  spec.env = environment_with({});
  spec.pipe_stdout = spec.pipe_stderr = false;
  return Child::start(spec).wait();
}

}  // namespace launcher
