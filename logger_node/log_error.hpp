// The one error type that ends the logger, carrying the exit code
// logger_node returns for it.
#pragma once

#include <cstring>
#include <stdexcept>
#include <string>

namespace logger {

// Exit codes of logger_node.
enum ExitCode : int { kOk = 0, kIoError = 1, kUsage = 2 };

class LogError : public std::runtime_error {
 public:
  LogError(ExitCode code, const std::string& what) : std::runtime_error(what), code_(code) {}
  ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

// "cannot <action> <path>: <strerror(err)>", exit code kIoError.
inline LogError io_error(const std::string& action, const std::string& path, int err) {
  return LogError(kIoError, "cannot " + action + " " + path + ": " + std::strerror(err));
}

}  // namespace logger
