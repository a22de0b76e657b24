// Naming and creating the run folder. A run never reuses a folder: an
// existing one gets a -2, -3, ... suffix instead.
#pragma once

#include <ctime>
#include <string>

namespace launcher {

// Local time as YYYYmmdd-HHMMSS, the value of ${time}.
std::string timestamp(std::time_t when);

// `base` if nothing exists there, else the first free base-2, base-3, ...
// Creates nothing; the answer can go stale, create_unique_dir settles it.
std::string free_dir_name(const std::string& base);

// Creates the parents of `base`, then the first free name of the sequence
// above with mkdir (atomic: never takes a folder another run just made).
// Returns the created path; throws std::runtime_error if that fails.
std::string create_unique_dir(const std::string& base);

}  // namespace launcher
