#include "logger_node/pending_events.hpp"

namespace logger {

bool PendingEvents::push(const std::string& channel, const void* data, size_t size, int64_t utime) {
  const size_t cost = size + channel.size();
  if (bytes_ + cost > max_bytes_) {
    ++dropped_;
    return false;
  }
  const auto* p = static_cast<const uint8_t*>(data);
  events_.push_back({channel, std::vector<uint8_t>(p, p + size), utime});
  bytes_ += cost;
  return true;
}

std::vector<PendingEvent> PendingEvents::take() {
  std::vector<PendingEvent> out;
  out.swap(events_);
  bytes_ = 0;
  return out;
}

}  // namespace logger
