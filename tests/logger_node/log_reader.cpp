#include "log_reader.hpp"

#include <lcm/eventlog.h>

#include <fstream>

std::vector<LoggedEvent> read_log(const std::filesystem::path& path) {
  std::vector<LoggedEvent> events;
  lcm_eventlog_t* log = lcm_eventlog_create(path.c_str(), "r");
  if (!log) return events;
  while (lcm_eventlog_event_t* e = lcm_eventlog_read_next_event(log)) {
    const auto* p = static_cast<const uint8_t*>(e->data);
    events.push_back({e->eventnum, e->timestamp, std::string(e->channel, e->channellen),
                      std::vector<uint8_t>(p, p + e->datalen)});
    lcm_eventlog_free_event(e);
  }
  lcm_eventlog_destroy(log);
  return events;
}

std::map<std::string, int64_t> count_by_channel(const std::vector<LoggedEvent>& events) {
  std::map<std::string, int64_t> counts;
  for (const LoggedEvent& e : events) ++counts[e.channel];
  return counts;
}

int64_t count_on(const std::vector<LoggedEvent>& events, const std::string& channel) {
  int64_t n = 0;
  for (const LoggedEvent& e : events) n += e.channel == channel;
  return n;
}

nlohmann::json read_manifest(const std::filesystem::path& run_dir) {
  std::ifstream in(run_dir / "manifest.json");
  return nlohmann::json::parse(in);
}
