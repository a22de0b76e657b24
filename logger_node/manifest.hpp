// manifest.json beside run.lcmlog: what the log holds and how recording
// went, so tools need not scan the log to find a run.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>

namespace logger {

struct ChannelCount {
  int64_t messages = 0;
  int64_t bytes = 0;  // payload bytes
};

struct Manifest {
  // From the run's first sphlcm::run_info_t (0 / empty until seen).
  int64_t run_id = 0;
  std::string case_name, formulation, config_yaml, version;
  int64_t start_utime = 0;  // recording started (logger subscribed)
  int64_t end_utime = 0;    // last update; the end of recording once final
  std::string status = "recording";  // then "complete" or "ended_early"
  std::string error;                 // why recording failed, if it did
  // Events in the log, per channel and in all.
  std::map<std::string, ChannelCount> channels;
  int64_t events = 0;
  // Losses: buffer overflow before the run info, chunks of state snapshots
  // that never completed (LCM loss), messages that did not decode.
  int64_t buffer_overflow = 0;
  int64_t state_chunks_missing = 0;
  int64_t snapshots_complete = 0;
  int64_t snapshots_incomplete = 0;
  int64_t undecodable = 0;

  nlohmann::json to_json() const;
};

// Writes path.tmp, then renames it over path: a reader never sees half a
// file. Throws LogError naming the path.
void write_manifest(const Manifest& manifest, const std::filesystem::path& path);

}  // namespace logger
