// The logger_node executable: exit codes and clean shutdown on SIGTERM.
#include "log_reader.hpp"
#include "temp_dir.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace {
const std::string kLogger = SPHLCM_BINARY_DIR "/bin/logger_node";

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs the logger on memq:// with `args`; returns its exit code, stderr in `err`.
int run_logger(const std::string& args, const std::filesystem::path& err) {
  const int status = std::system((kLogger + " --lcm-url memq:// " + args + " 2> " + err.string()).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}
}  // namespace

TEST(logger_cli, ExistingLogExitsTwoAndIsKept) {
  TempDir tmp;
  std::filesystem::create_directories(tmp / "run");
  std::ofstream(tmp / "run" / "run.lcmlog") << "earlier run";
  EXPECT_EQ(run_logger("--run-dir " + (tmp / "run").string(), tmp / "err"), 2);
  EXPECT_NE(slurp(tmp / "err").find((tmp / "run" / "run.lcmlog").string()), std::string::npos)
      << slurp(tmp / "err");
  EXPECT_EQ(slurp(tmp / "run" / "run.lcmlog"), "earlier run");
}

TEST(logger_cli, UnwritableDirectoryExitsOneNamingIt) {
  TempDir tmp;
  std::ofstream(tmp / "file") << "x";
  const auto dir = tmp / "file" / "run";
  EXPECT_EQ(run_logger("--run-dir " + dir.string(), tmp / "err"), 1);
  EXPECT_NE(slurp(tmp / "err").find(dir.string()), std::string::npos) << slurp(tmp / "err");
}

TEST(logger_cli, SigtermClosesTheLogCleanly) {
  TempDir tmp;
  const auto dir = tmp / "run";
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    execl(kLogger.c_str(), kLogger.c_str(), "--lcm-url", "memq://", "--run-dir", dir.c_str(),
          static_cast<char*>(nullptr));
    _exit(127);
  }
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (!std::filesystem::exists(dir / "manifest.json") && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  kill(pid, SIGTERM);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  const auto m = read_manifest(dir);
  EXPECT_EQ(m["status"], "ended_early");  // no solver finished
  EXPECT_EQ(m["events"], read_log(dir / "run.lcmlog").size());
  EXPECT_GE(m["events"].get<int64_t>(), 1);  // its own READY heartbeat, over memq
}
