#include "launcher/substitute.hpp"

#include "launcher/launch_error.hpp"

namespace launcher {

std::string substitute(const Text& text, const Variables& vars, const std::string& source) {
  const std::string& s = text.value;
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '$') {
      out += s[i];
      continue;
    }
    if (i + 1 < s.size() && s[i + 1] == '$') {
      out += '$';
      ++i;
      continue;
    }
    if (i + 1 >= s.size() || s[i + 1] != '{') {
      out += '$';
      continue;
    }
    const size_t close = s.find('}', i + 2);
    if (close == std::string::npos)
      throw LaunchError(where(source, text.key) + ": unclosed '${' in '" + s + "'");
    const std::string name = s.substr(i + 2, close - i - 2);
    const auto it = vars.find(name);
    if (it == vars.end()) {
      std::string known;
      for (const auto& kv : vars) known += (known.empty() ? "" : ", ") + kv.first;
      std::string hint = " (defined here: " + known + ")";
      if (name == "case" || name == "formulation") hint += "; ${case} and ${formulation} need run.config";
      throw LaunchError(where(source, text.key) + ": unknown variable '${" + name + "}'" + hint);
    }
    out += it->second;
    i = close;
  }
  return out;
}

}  // namespace launcher
