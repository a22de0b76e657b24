// Reading and writing config structs from one field list.
//
// Each config struct lists its fields once, in a `visit(V&)` member:
//     v.field("nu", nu, positive());
//     v.choice("kernel", kernel);
//     v.section("fluid", fluid);
// YamlReader walks that list to parse YAML (rejecting unknown keys and
// out-of-range values with the key's dotted path); YamlWriter walks the same
// list to emit the fully resolved config. No field is named twice.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sph {

// A configuration problem. The message names the file or option and the
// key's dotted path; callers print it and exit with code 2.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Allowed range of a numeric field.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;
  bool contains(double x) const {
    if (std::isnan(x)) return false;
    if (lo_open ? !(x > lo) : !(x >= lo)) return false;
    if (hi_open ? !(x < hi) : !(x <= hi)) return false;
    return true;
  }
  std::string describe() const;
};
inline Range any_value() { return {}; }
inline Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
inline Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
inline Range at_least(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
inline Range between(double lo, double hi) { return {lo, hi, false, false}; }

// Names of an enum's values, specialised next to each enum:
//   template <> struct EnumNames<Kernel> { static const std::vector<...>& list(); };
template <class E>
struct EnumNames;

template <class E>
const char* to_string(E value) {
  for (const auto& [name, v] : EnumNames<E>::list())
    if (v == value) return name;
  return "?";
}

template <class E>
std::optional<E> enum_from_string(const std::string& text) {
  for (const auto& [name, v] : EnumNames<E>::list())
    if (text == name) return v;
  return std::nullopt;
}

template <class E>
std::string enum_choices() {
  std::string out;
  for (const auto& [name, v] : EnumNames<E>::list()) {
    (void)v;
    if (!out.empty()) out += "|";
    out += name;
  }
  return out;
}

// Parses a YAML map into a config struct through its visit() list.
class YamlReader {
 public:
  // `source` names where the YAML came from (a file path); `overrides` holds
  // the dotted keys that came from --set, so errors can name that option.
  YamlReader(const YAML::Node& node, std::string source, std::string path = "",
             const std::set<std::string>* overrides = nullptr);

  template <class T>
  void field(const char* key, T& value, Range range = any_value());
  template <class T>
  void field(const char* key, std::optional<T>& value, Range range = any_value());
  template <class E>
  void choice(const char* key, E& value);
  template <class S>
  void section(const char* key, S& sub);

  // Rejects keys of this map that no field claimed.
  void finish() const;

  // Throws a ConfigError naming the key at `path + key`.
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;

 private:
  const YAML::Node* find(const char* key);
  std::string where(const std::string& dotted) const;
  template <class T>
  T convert(const char* key, const YAML::Node& n) const;

  YAML::Node node_;
  std::string source_;
  std::string path_;
  const std::set<std::string>* overrides_;
  std::vector<std::string> seen_;
  YAML::Node found_;
};

// Emits a config struct through its visit() list.
class YamlWriter {
 public:
  YAML::Node node;

  template <class T>
  void field(const char* key, const T& value, Range = any_value()) { node[key] = value; }
  template <class T>
  void field(const char* key, const std::optional<T>& value, Range = any_value()) {
    if (value) node[key] = *value;
  }
  template <class E>
  void choice(const char* key, const E& value) { node[key] = std::string(to_string(value)); }
  template <class S>
  void section(const char* key, const S& sub) {
    YamlWriter child;
    const_cast<S&>(sub).visit(child);
    node[key] = child.node;
  }
};

// ---- YamlReader templates -------------------------------------------------

template <class T>
T YamlReader::convert(const char* key, const YAML::Node& n) const {
  if (!n.IsScalar()) fail(key, "expected a scalar value");
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    if constexpr (std::is_same_v<T, bool>) fail(key, "expected true or false, got '" + n.Scalar() + "'");
    else if constexpr (std::is_integral_v<T>) fail(key, "expected an integer, got '" + n.Scalar() + "'");
    else if constexpr (std::is_floating_point_v<T>) fail(key, "expected a number, got '" + n.Scalar() + "'");
    else fail(key, "cannot read value '" + n.Scalar() + "'");
  }
}

template <class T>
void YamlReader::field(const char* key, T& value, Range range) {
  const YAML::Node* n = find(key);
  if (!n) return;
  T parsed = convert<T>(key, *n);
  if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
    if (!range.contains(static_cast<double>(parsed)))
      fail(key, "expected a value " + range.describe() + ", got " + n->Scalar());
  }
  value = parsed;
}

template <class T>
void YamlReader::field(const char* key, std::optional<T>& value, Range range) {
  const YAML::Node* n = find(key);
  if (!n) return;
  if (n->IsNull()) {
    value.reset();
    return;
  }
  T parsed = value.value_or(T{});
  field(key, parsed, range);
  value = parsed;
}

template <class E>
void YamlReader::choice(const char* key, E& value) {
  const YAML::Node* n = find(key);
  if (!n) return;
  const std::string text = convert<std::string>(key, *n);
  auto parsed = enum_from_string<E>(text);
  if (!parsed) fail(key, "expected one of " + enum_choices<E>() + ", got '" + text + "'");
  value = *parsed;
}

template <class S>
void YamlReader::section(const char* key, S& sub) {
  const YAML::Node* n = find(key);
  if (!n) return;
  if (n->IsNull()) return;
  if (!n->IsMap()) fail(key, "expected a map of keys");
  YamlReader child(*n, source_, path_ + key + ".", overrides_);
  sub.visit(child);
  child.finish();
}

}  // namespace sph
