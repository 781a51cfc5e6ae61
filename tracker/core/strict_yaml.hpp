// Strict reading of YAML configuration: typed values with range checks, unknown keys are
// errors, and every error names the file, the key path and what was expected, e.g.
//   scenarios/x.yaml: enemy.spin.rate: expected a number in [0, 50] rad/s, got "fast"
// Generic: it knows nothing of what the keys mean (scenarios, tracker config, ...).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

namespace tracker {

// Bad configuration input. what() = "<file>: <key.path>: <problem>" (path omitted when empty).
class ConfigError : public std::runtime_error {
 public:
  ConfigError(std::string file, std::string key_path, std::string problem);
  const std::string& file() const noexcept { return file_; }
  const std::string& keyPath() const noexcept { return key_path_; }
  const std::string& problem() const noexcept { return problem_; }

 private:
  std::string file_, key_path_, problem_;
};

// An allowed interval of numbers; each end inclusive or exclusive. Values must be finite.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;
  bool max_open = false;

  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }  // [lo, hi]
  static Range open(double lo, double hi) { return {lo, hi, true, true}; }      // (lo, hi)
  static Range openMin(double lo, double hi) { return {lo, hi, true, false}; }  // (lo, hi]
  static Range openMax(double lo, double hi) { return {lo, hi, false, true}; }  // [lo, hi)
  static Range anyFinite() { return {}; }
  bool contains(double v) const;
  std::string describe() const;  // "[0, 50]", "(0, 1000]", "finite"
};

// Allowed names of an enum, in the order they are listed in messages.
template <class E>
using EnumNames = std::vector<std::pair<std::string, E>>;

// Parses a file / a text; syntax errors become ConfigError naming origin, line and column.
// An empty document yields a null node.
YAML::Node loadYamlFile(const std::string& path);
YAML::Node parseYaml(const std::string& text, const std::string& origin);

// Deep merge: mappings merge key by key (recursively); anything else in `child` replaces
// what `base` has. Returns a new tree; the inputs are not modified.
YAML::Node mergeYaml(const YAML::Node& base, const YAML::Node& child);

// How a node reads in a message: "fast" (quoted scalar text), a mapping, a sequence, nothing
// (null).
std::string describeNode(const YAML::Node& node);

// Key paths: "enemy" + "spin" -> "enemy.spin"; "" + "seed" -> "seed"; index -> "waypoints[2]".
std::string joinKeyPath(const std::string& parent, const std::string& key);
std::string indexKeyPath(const std::string& parent, std::size_t index);

// One value at a key path of a file, read as a given type or rejected with a ConfigError.
class StrictValue {
 public:
  StrictValue(const YAML::Node& node, std::string file, std::string path);
  const YAML::Node& node() const { return node_; }
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  [[noreturn]] void fail(const std::string& problem) const;

  double asDouble(const Range& range, const std::string& unit = "") const;
  int64_t asInt(int64_t min, int64_t max) const;
  uint64_t asUnsigned() const;   // any integer in [0, 2^64-1]
  bool asBool() const;           // true/false only (not yes/no/on/off)
  std::string asString() const;  // any scalar, as written
  std::string asNonEmptyString() const;
  template <class E>
  E asEnum(const EnumNames<E>& names) const;
  // Elements of a sequence, with paths "key[i]"; size checked against [min_size, max_size].
  std::vector<StrictValue> asSequence(std::size_t min_size = 0,
                                      std::size_t max_size = static_cast<std::size_t>(-1)) const;
  // A sequence of exactly n numbers, each in range: [x, y] and the like.
  void asDoubles(double* out, std::size_t n, const Range& range,
                 const std::string& unit = "") const;
  template <int N>
  Eigen::Matrix<double, N, 1> asVector(const Range& range, const std::string& unit = "") const {
    Eigen::Matrix<double, N, 1> v;
    asDoubles(v.data(), N, range, unit);
    return v;
  }
  template <std::size_t N>
  std::array<double, N> asArray(const Range& range, const std::string& unit = "") const {
    std::array<double, N> a{};
    asDoubles(a.data(), N, range, unit);
    return a;
  }

 private:
  const std::string& scalarOrFail(const std::string& expected) const;
  [[noreturn]] void failExpected(const std::string& expected) const;
  YAML::Node node_;
  std::string file_, path_;
};

// Reads a YAML mapping key by key. Every key the caller asks about (read, take, has) is
// "allowed"; finish() rejects any key present in the mapping that was never consumed,
// listing the allowed ones. Typed reads leave the output untouched when the key is
// absent, so the struct's member initialisers stay the one place for defaults.
class StrictReader {
 public:
  // `mapping` must be a mapping or null (read as empty). Duplicate and non-scalar keys are errors.
  StrictReader(const YAML::Node& mapping, std::string file, std::string path = "");
  explicit StrictReader(const StrictValue& value);

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  std::string keyPath(const std::string& key) const { return joinKeyPath(path_, key); }
  // Keys present in the mapping, in document order.
  const std::vector<std::string>& keys() const { return present_; }

  bool has(const std::string& key);
  // Marks the key consumed and returns its value, or nothing when absent.
  std::optional<StrictValue> take(const std::string& key);

  bool read(const std::string& key, double& out, const Range& range, const std::string& unit = "");
  bool read(const std::string& key, int& out, int min, int max);
  bool read(const std::string& key, uint64_t& out);
  bool read(const std::string& key, bool& out);
  bool read(const std::string& key, std::string& out);
  template <class E>
  bool readEnum(const std::string& key, E& out, const EnumNames<E>& names) {
    auto v = take(key);
    if (v) out = v->asEnum(names);
    return v.has_value();
  }
  template <int N>
  bool read(const std::string& key, Eigen::Matrix<double, N, 1>& out, const Range& range,
            const std::string& unit = "") {
    auto v = take(key);
    if (v) out = v->asVector<N>(range, unit);
    return v.has_value();
  }
  template <std::size_t N>
  bool read(const std::string& key, std::array<double, N>& out, const Range& range,
            const std::string& unit = "") {
    auto v = take(key);
    if (v) out = v->asArray<N>(range, unit);
    return v.has_value();
  }
  // Reads a nested mapping with `body` (run with an empty reader when the key is absent,
  // so defaults stay), then rejects its unknown keys. Returns whether the key was present.
  bool readSection(const std::string& key, const std::function<void(StrictReader&)>& body);
  // The value as an unchecked deep copy (someone else validates it); null when absent.
  YAML::Node raw(const std::string& key);

  // An error about `key` of this mapping (cross-key sanity rules and the like).
  [[noreturn]] void fail(const std::string& key, const std::string& problem) const;
  // Throws on the first key that was not consumed: unknown key "spinn" (allowed: rate, kind, ...).
  void finish() const;

 private:
  void allow(const std::string& key);
  YAML::Node map_;
  std::string file_, path_;
  std::vector<std::string> present_;
  std::vector<std::string> allowed_;
  std::vector<std::string> consumed_;
};

template <class E>
E StrictValue::asEnum(const EnumNames<E>& names) const {
  std::string list;
  for (const auto& [name, value] : names) list += (list.empty() ? "" : ", ") + name;
  const std::string& text = scalarOrFail("one of " + list);
  for (const auto& [name, value] : names)
    if (name == text) return value;
  failExpected("one of " + list);
}

}  // namespace tracker
