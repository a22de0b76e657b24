// Node parameters from a YAML file plus --set overrides, for nodes whose
// parameters are their command-line options (monitor_node, logger_node):
// each key of the file's top-level map, and KEY of `--set KEY=VALUE`, becomes
// `--KEY=VALUE` (a list: one per item), so the option parser checks names,
// types and ranges in one place. Order: the file's keys, then the command
// line as given, so explicit options and --set win over the file.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace node {

// Expands `--params FILE` and `--set KEY=VALUE` in argv[1..]. `known` says
// whether an option name (without dashes) exists; an unknown key, a missing
// or malformed file throws std::invalid_argument naming the file or --set
// and the key. Returns the arguments without the program name.
std::vector<std::string> expand_params(int argc, const char* const* argv,
                                       const std::function<bool(const std::string&)>& known);

}  // namespace node
