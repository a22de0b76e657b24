#include "node/channels.hpp"

#include <stdexcept>

namespace node {

bool valid_channel_name(const std::string& name) {
  if (name.empty() || name.size() > 63) return false;
  if (!(name[0] >= 'A' && name[0] <= 'Z')) return false;
  for (char ch : name)
    if (!((ch >= 'A' && ch <= 'Z') || (ch >= '0' && ch <= '9') || ch == '_')) return false;
  return true;
}

ChannelMap::ChannelMap(const std::vector<std::string>& remaps) {
  for (const auto& r : remaps) {
    const auto eq = r.find('=');
    if (eq == std::string::npos)
      throw std::invalid_argument("--remap " + r + ": expected FROM=TO, e.g. SPH_STATE=RUN2_STATE");
    const std::string from = r.substr(0, eq), to = r.substr(eq + 1);
    for (const auto& name : {from, to})
      if (!valid_channel_name(name))
        throw std::invalid_argument("--remap " + r + ": '" + name +
                                    "' is not an UPPER_SNAKE channel name of at most 63 characters");
    remap_[from] = to;
  }
}

std::string ChannelMap::operator()(const std::string& base) const {
  const auto it = remap_.find(base);
  return it == remap_.end() ? base : it->second;
}

}  // namespace node
