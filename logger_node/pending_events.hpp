// Messages held in memory until the run's directory is known (the first run
// info names it), bounded so a run info that never comes cannot exhaust memory.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace logger {

struct PendingEvent {
  std::string channel;
  std::vector<uint8_t> data;
  int64_t utime = 0;
};

class PendingEvents {
 public:
  explicit PendingEvents(size_t max_bytes) : max_bytes_(max_bytes) {}

  // False, and counted in dropped(), when the message would pass the bound.
  bool push(const std::string& channel, const void* data, size_t size, int64_t utime);
  // Hands the events over in arrival order and empties the buffer.
  std::vector<PendingEvent> take();

  bool empty() const { return events_.empty(); }
  size_t bytes() const { return bytes_; }
  int64_t dropped() const { return dropped_; }

 private:
  size_t max_bytes_;
  size_t bytes_ = 0;
  int64_t dropped_ = 0;
  std::vector<PendingEvent> events_;
};

}  // namespace logger
