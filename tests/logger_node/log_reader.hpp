// Reads a recorded run back the way other tools would: the log through
// LCM's C API, the manifest as JSON.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

struct LoggedEvent {
  int64_t eventnum = 0;
  int64_t timestamp = 0;
  std::string channel;
  std::vector<uint8_t> data;

  template <class Msg> std::optional<Msg> decode() const {
    Msg msg;
    if (msg.decode(data.data(), 0, static_cast<int>(data.size())) < 0) return std::nullopt;
    return msg;
  }
};

// All events up to the end (or a truncated tail); empty if it cannot open.
std::vector<LoggedEvent> read_log(const std::filesystem::path& path);
// Events per channel.
std::map<std::string, int64_t> count_by_channel(const std::vector<LoggedEvent>& events);
// Events on one channel.
int64_t count_on(const std::vector<LoggedEvent>& events, const std::string& channel);
nlohmann::json read_manifest(const std::filesystem::path& run_dir);
