// Shared by the launcher tests: a scratch folder, small file helpers, and
// run_launch with its output captured.
#pragma once

#include "launcher/launcher.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace launch_test {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "sph_launch_test_XXXXXX").string();
    path_ = ::mkdtemp(tmpl.data());
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const std::string& path() const { return path_; }
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

inline void write_file(const std::string& path, const std::string& text) {
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << text;
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline int count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

struct Outcome {
  int code = -1;
  std::string output;  // stdout and stderr of the launcher
};

// Runs a launch in this process with stdout and stderr going to a file.
inline Outcome launch(const std::string& dir, launcher::LaunchOptions o) {
  const std::string out_path = dir + "/launcher-output.txt";
  const int fd = ::open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  o.out_fd = o.err_fd = fd;
  if (o.exe_dir.empty()) o.exe_dir = dir;  // bare names: nothing there, so $PATH
  Outcome r;
  r.code = launcher::run_launch(o);
  ::close(fd);
  r.output = read_file(out_path);
  return r;
}

}  // namespace launch_test
