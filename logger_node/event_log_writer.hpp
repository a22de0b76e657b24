// Appends events to a standard LCM event log through the C API, which
// numbers the events (C++ LogFile::writeEvent leaves the number as garbage).
#pragma once

#include <lcm/eventlog.h>

#include <cstddef>
#include <cstdint>
#include <string>

namespace logger {

class EventLogWriter {
 public:
  // Opens `path` for writing (truncating it: claim it first, see
  // run_directory.hpp). Throws LogError naming the path.
  explicit EventLogWriter(std::string path);
  ~EventLogWriter();
  EventLogWriter(const EventLogWriter&) = delete;
  EventLogWriter& operator=(const EventLogWriter&) = delete;

  // Throws LogError naming the path on failure.
  void write(const std::string& channel, const void* data, size_t size, int64_t utime);
  void flush();
  // Flushes and closes; throws on a failed flush. Idempotent.
  void close();

  int64_t events() const { return events_; }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  lcm_eventlog_t* log_ = nullptr;
  int64_t events_ = 0;
};

}  // namespace logger
