// Where a run's log goes: one directory per run, never reusing a name or
// overwriting a log.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace logger {

inline constexpr const char* kLogFileName = "run.lcmlog";
inline constexpr const char* kManifestFileName = "manifest.json";

// "<case>-<formulation>-YYYYmmdd-HHMMSS" in local time of `utime`. The names
// come off the bus, so anything but [A-Za-z0-9_.] becomes '_' (no "../").
std::string run_dir_name(const std::string& case_name, const std::string& formulation,
                         int64_t utime);

// Creates `dir` and its parents if missing. Throws LogError naming the path.
void ensure_dir(const std::filesystem::path& dir);

// Creates a fresh root/base, or root/base-2, base-3, ... when taken (mkdir is
// atomic, so two loggers never share one). Creates root if missing.
std::filesystem::path create_unique_dir(const std::filesystem::path& root, const std::string& base);

// Creates `path` empty, failing if anything is there (O_EXCL, also for a
// dangling symlink): LogError kUsage if it exists, kIoError otherwise.
void claim_new_file(const std::filesystem::path& path);

}  // namespace logger
