#include "sph/config_schema.hpp"

#include <algorithm>
#include <sstream>

namespace sph {

namespace {
std::string number(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}
}  // namespace

std::string Range::describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (has_lo && has_hi) return "in [" + number(lo) + ", " + number(hi) + "]";
  if (has_lo) return std::string(lo_open ? "> " : ">= ") + number(lo);
  if (has_hi) return std::string(hi_open ? "< " : "<= ") + number(hi);
  return "that is a number";
}

YamlReader::YamlReader(const YAML::Node& node, std::string source, std::string path,
                       const std::set<std::string>* overrides)
    : node_(node), source_(std::move(source)), path_(std::move(path)), overrides_(overrides) {}

const YAML::Node* YamlReader::find(const char* key) {
  seen_.emplace_back(key);
  if (!node_.IsMap()) return nullptr;
  found_ = node_[key];
  if (!found_.IsDefined()) return nullptr;
  return &found_;
}

std::string YamlReader::where(const std::string& dotted) const {
  if (overrides_ && overrides_->count(dotted)) return "--set " + dotted;
  return source_ + ": key '" + dotted + "'";
}

void YamlReader::fail(const std::string& key, const std::string& what) const {
  throw ConfigError(where(path_ + key) + ": " + what);
}

void YamlReader::finish() const {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    const std::string key = kv.first.Scalar();
    if (std::find(seen_.begin(), seen_.end(), key) == seen_.end()) {
      std::string known;
      for (const auto& s : seen_) known += (known.empty() ? "" : ", ") + s;
      throw ConfigError(where(path_ + key) + ": unknown key (known here: " + known + ")");
    }
  }
}

}  // namespace sph
