#include "logger_node/run_directory.hpp"

#include "logger_node/log_error.hpp"

#include <cctype>
#include <cerrno>
#include <ctime>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace logger {

namespace {
std::string sanitize(const std::string& s) {
  std::string out = s.empty() ? "unknown" : s;
  for (char& c : out)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.') c = '_';
  return out;
}
}  // namespace

std::string run_dir_name(const std::string& case_name, const std::string& formulation,
                         int64_t utime) {
  const std::time_t seconds = static_cast<std::time_t>(utime / 1000000);
  std::tm local{};
  localtime_r(&seconds, &local);
  char stamp[32];
  std::strftime(stamp, sizeof stamp, "%Y%m%d-%H%M%S", &local);
  return sanitize(case_name) + "-" + sanitize(formulation) + "-" + stamp;
}

void ensure_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw io_error("create directory", dir.string(), ec.value());
  if (!std::filesystem::is_directory(dir, ec))
    throw io_error("create directory", dir.string(), ENOTDIR);
}

std::filesystem::path create_unique_dir(const std::filesystem::path& root, const std::string& base) {
  ensure_dir(root);
  for (int n = 1; n < 10000; ++n) {
    const std::filesystem::path dir = root / (n == 1 ? base : base + "-" + std::to_string(n));
    if (::mkdir(dir.c_str(), 0777) == 0) return dir;
    if (errno != EEXIST) throw io_error("create directory", dir.string(), errno);
  }
  throw LogError(kIoError, "cannot create directory " + (root / base).string() +
                               ": all suffixes up to -9999 are taken");
}

void claim_new_file(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) {
    if (errno == EEXIST)
      throw LogError(kUsage, path.string() + " already exists; the logger never overwrites a log");
    throw io_error("create", path.string(), errno);
  }
  ::close(fd);
}

}  // namespace logger
