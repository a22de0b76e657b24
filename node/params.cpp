#include "node/params.hpp"

#include <yaml-cpp/yaml.h>

#include <stdexcept>

namespace node {

namespace {

void add_key(std::vector<std::string>& out, const std::string& where, const std::string& key,
             const YAML::Node& value, const std::function<bool(const std::string&)>& known) {
  if (key == "params" || key == "set" || !known(key))
    throw std::invalid_argument(where + ": unknown key '" + key + "' (not an option of this node)");
  if (value.IsSequence()) {
    for (const auto& item : value) add_key(out, where, key, item, known);
    return;
  }
  if (!value.IsScalar())
    throw std::invalid_argument(where + ": key '" + key + "': expected a value or a list of values");
  out.push_back("--" + key + "=" + value.Scalar());
}

}  // namespace

std::vector<std::string> expand_params(int argc, const char* const* argv,
                                       const std::function<bool(const std::string&)>& known) {
  std::vector<std::string> from_file, rest;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool params = arg == "--params", set = arg == "--set";
    if ((params || set) && i + 1 >= argc) throw std::invalid_argument(arg + ": missing its value");
    if (params) {
      const std::string file = argv[++i];
      YAML::Node root;
      try {
        root = YAML::LoadFile(file);
      } catch (const YAML::BadFile&) {
        throw std::invalid_argument(file + ": cannot open params file");
      } catch (const YAML::Exception& e) {
        throw std::invalid_argument(file + ": malformed YAML: " + e.msg);
      }
      if (root.IsNull()) continue;
      if (!root.IsMap()) throw std::invalid_argument(file + ": expected a YAML map of node parameters");
      for (const auto& kv : root) add_key(from_file, file, kv.first.Scalar(), kv.second, known);
    } else if (set) {
      const std::string assignment = argv[++i];
      const auto eq = assignment.find('=');
      if (eq == std::string::npos || eq == 0)
        throw std::invalid_argument("--set " + assignment + ": expected key=value");
      const std::string key = assignment.substr(0, eq);
      add_key(rest, "--set " + key, key, YAML::Node(assignment.substr(eq + 1)), known);
    } else {
      rest.push_back(arg);
    }
  }
  from_file.insert(from_file.end(), rest.begin(), rest.end());
  return from_file;
}

}  // namespace node
