// What a SIGKILL may lose: at most the last flush period.
#include "log_reader.hpp"
#include "logger_test.hpp"

#include <chrono>
#include <csignal>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

using logger_flush = LoggerTest;
using Clock = std::chrono::steady_clock;

namespace {
constexpr int kEvents = 20;
// Small messages: together they fit the stdio buffer, so only a flush gets
// them to disk.
const std::string kPayload(100, 'd');

void publish_events(FakeSolver& solver) {
  solver.run_info();
  for (int i = 0; i < kEvents; ++i) solver.raw(node::channel::kDiagnostics, kPayload);
}
}  // namespace

TEST_F(logger_flush, SecondReaderSeesEventsAfterAFlushPeriod) {
  auto o = options();
  o.run_dir = (tmp_ / "run").string();
  logger::LoggerNode logger(o);
  publish_events(solver_);
  const auto until = Clock::now() + std::chrono::duration<double>(1.5 * o.flush_period);
  while (Clock::now() < until) ASSERT_TRUE(logger.spin_once(20));
  // The logger is still open: this is what a SIGKILL now would leave.
  const auto events = read_log(logger.log_path());
  EXPECT_EQ(count_on(events, node::channel::kDiagnostics), kEvents);
  EXPECT_EQ(count_on(events, node::channel::kRunInfo), 1);
}

TEST_F(logger_flush, SigkilledLoggerKeepsWhatItRecorded) {
  const auto dir = tmp_ / "run";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {  // child: a logger on its own memq bus, killed mid-recording
    try {
      auto lcm = std::make_shared<lcm::LCM>("memq://");
      logger::LoggerOptions o;
      o.node.shared_lcm = lcm;
      o.run_dir = dir.string();
      logger::LoggerNode logger(o);
      FakeSolver solver(*lcm);
      publish_events(solver);
      for (;;) logger.spin_once(20);
    } catch (...) {
    }
    _exit(1);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(1000));
  kill(pid, SIGKILL);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the child logger exited by itself";
  EXPECT_EQ(count_on(read_log(dir / "run.lcmlog"), node::channel::kDiagnostics), kEvents);
  EXPECT_EQ(read_manifest(dir)["status"], "recording");
}
