#include "launcher/run_dir.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <sys/stat.h>

namespace fs = std::filesystem;

namespace launcher {

std::string timestamp(std::time_t when) {
  std::tm local{};
  localtime_r(&when, &local);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d-%H%M%S", &local);
  return buf;
}

namespace {
std::string candidate(const std::string& base, int n) {
  return n == 1 ? base : base + "-" + std::to_string(n);
}
bool taken(const std::string& path) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(path, ec));
}
}  // namespace

std::string free_dir_name(const std::string& base) {
  for (int n = 1;; ++n)
    if (!taken(candidate(base, n))) return candidate(base, n);
}

std::string create_unique_dir(const std::string& base) {
  std::error_code ec;
  const fs::path parent = fs::path(base).parent_path();
  if (!parent.empty()) fs::create_directories(parent, ec);
  if (ec) throw std::runtime_error("cannot create " + parent.string() + ": " + ec.message());
  for (int n = 1;; ++n) {
    const std::string path = candidate(base, n);
    if (::mkdir(path.c_str(), 0777) == 0) return path;
    if (errno != EEXIST) throw std::runtime_error("cannot create " + path + ": " + std::strerror(errno));
  }
}

}  // namespace launcher
