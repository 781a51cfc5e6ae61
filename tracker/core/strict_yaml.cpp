#include "tracker/core/strict_yaml.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

namespace tracker {
namespace {

std::string composeWhat(const std::string& file, const std::string& path,
                        const std::string& problem) {
  std::string what = file.empty() ? std::string("<config>") : file;
  what += ": ";
  if (!path.empty()) what += path + ": ";
  return what + problem;
}

// Shortest round-trip text of a bound, so messages show "0.6" rather than "0.600000".
std::string formatNumber(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

// Whole-text parse; YAML plain scalars carry no surrounding blanks, so none are accepted.
template <class T>
bool parseWhole(const std::string& text, T& out) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') {  // from_chars rejects a leading '+'; YAML allows one
    ++begin;
    if (begin != end && (*begin == '+' || *begin == '-')) return false;
  }
  if (begin == end) return false;
  const auto res = std::from_chars(begin, end, out);
  return res.ec == std::errc() && res.ptr == end;
}

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  return list;
}

}  // namespace

ConfigError::ConfigError(std::string file, std::string key_path, std::string problem)
    : std::runtime_error(composeWhat(file, key_path, problem)),
      file_(std::move(file)),
      key_path_(std::move(key_path)),
      problem_(std::move(problem)) {}

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool above_min = min_open ? v > min : v >= min;
  const bool below_max = max_open ? v < max : v <= max;
  return above_min && below_max;
}

std::string Range::describe() const {
  if (std::isinf(min) && std::isinf(max)) return "finite";
  if (std::isinf(max)) return std::string(min_open ? "> " : ">= ") + formatNumber(min);
  if (std::isinf(min)) return std::string(max_open ? "< " : "<= ") + formatNumber(max);
  return std::string(min_open ? "(" : "[") + formatNumber(min) + ", " + formatNumber(max) +
         (max_open ? ")" : "]");
}

YAML::Node parseYaml(const std::string& text, const std::string& origin) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    std::string where;
    if (!e.mark.is_null())
      where = " at line " + std::to_string(e.mark.line + 1) + ", column " +
              std::to_string(e.mark.column + 1);
    throw ConfigError(origin, "", "YAML syntax error" + where + ": " + e.msg);
  }
}

YAML::Node loadYamlFile(const std::string& path) {
  // A directory opens and reads as empty text, which would pass for an empty document.
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ConfigError(path, "", "is a directory, expected a YAML file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  return parseYaml(text.str(), path);
}

std::string describeNode(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing (null)";
  if (node.IsMap()) return "a mapping";
  if (node.IsSequence()) return "a sequence";
  std::string text = node.Scalar();
  constexpr std::size_t kMaxShown = 60;
  if (text.size() > kMaxShown) text = text.substr(0, kMaxShown) + "...";
  return "\"" + text + "\"";
}

std::string joinKeyPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

std::string indexKeyPath(const std::string& parent, std::size_t index) {
  return parent + "[" + std::to_string(index) + "]";
}

// ---- StrictValue ----

StrictValue::StrictValue(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {}

void StrictValue::fail(const std::string& problem) const {
  throw ConfigError(file_, path_, problem);
}

void StrictValue::failExpected(const std::string& expected) const {
  fail("expected " + expected + ", got " + describeNode(node_));
}

const std::string& StrictValue::scalarOrFail(const std::string& expected) const {
  if (!node_.IsScalar()) failExpected(expected);
  return node_.Scalar();
}

double StrictValue::asDouble(const Range& range, const std::string& unit) const {
  const bool bounded = std::isfinite(range.min) && std::isfinite(range.max);
  const bool unbounded = !std::isfinite(range.min) && !std::isfinite(range.max);
  const std::string expected =
      (unbounded ? std::string("a finite number")
                 : "a number " + std::string(bounded ? "in " : "") + range.describe()) +
      (unit.empty() ? "" : " " + unit);
  double v = 0.0;
  if (!parseWhole(scalarOrFail(expected), v) || !range.contains(v)) failExpected(expected);
  return v;
}

int64_t StrictValue::asInt(int64_t min, int64_t max) const {
  const std::string expected =
      "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  int64_t v = 0;
  if (!parseWhole(scalarOrFail(expected), v) || v < min || v > max) failExpected(expected);
  return v;
}

uint64_t StrictValue::asUnsigned() const {
  const std::string expected = "an integer in [0, 18446744073709551615]";
  uint64_t v = 0;
  const std::string& text = scalarOrFail(expected);
  if (!text.empty() && text[0] == '-') failExpected(expected);
  if (!parseWhole(text, v)) failExpected(expected);
  return v;
}

bool StrictValue::asBool() const {
  const std::string& text = scalarOrFail("true or false");
  if (text == "true" || text == "True" || text == "TRUE") return true;
  if (text == "false" || text == "False" || text == "FALSE") return false;
  failExpected("true or false");
}

std::string StrictValue::asString() const { return scalarOrFail("a string"); }

std::string StrictValue::asNonEmptyString() const {
  const std::string& text = scalarOrFail("a non-empty string");
  if (text.empty()) failExpected("a non-empty string");
  return text;
}

std::vector<StrictValue> StrictValue::asSequence(std::size_t min_size, std::size_t max_size) const {
  std::string expected = "a sequence";
  if (min_size == max_size)
    expected += " of " + std::to_string(min_size) + " elements";
  else if (max_size != static_cast<std::size_t>(-1))
    expected += " of " + std::to_string(min_size) + " to " + std::to_string(max_size) + " elements";
  else if (min_size > 0)
    expected += " of at least " + std::to_string(min_size) + " elements";
  if (!node_.IsSequence()) failExpected(expected);
  if (node_.size() < min_size || node_.size() > max_size)
    fail("expected " + expected + ", got " + std::to_string(node_.size()));
  std::vector<StrictValue> elements;
  elements.reserve(node_.size());
  for (std::size_t i = 0; i < node_.size(); ++i)
    elements.emplace_back(node_[i], file_, indexKeyPath(path_, i));
  return elements;
}

void StrictValue::asDoubles(double* out, std::size_t n, const Range& range,
                            const std::string& unit) const {
  const auto elements = asSequence(n, n);
  for (std::size_t i = 0; i < n; ++i) out[i] = elements[i].asDouble(range, unit);
}

// ---- StrictReader ----

StrictReader::StrictReader(const YAML::Node& mapping, std::string file, std::string path)
    : map_(mapping), file_(std::move(file)), path_(std::move(path)) {
  if (!map_.IsDefined() || map_.IsNull()) {
    map_ = YAML::Node(YAML::NodeType::Map);
    return;
  }
  if (!map_.IsMap())
    throw ConfigError(file_, path_,
                      std::string("expected a mapping") +
                          (path_.empty() ? " at the top level" : "") + ", got " +
                          describeNode(map_));
  for (const auto& entry : map_) {
    if (!entry.first.IsScalar())
      throw ConfigError(file_, path_, "keys must be plain names, got " + describeNode(entry.first));
    const std::string& key = entry.first.Scalar();
    if (std::find(present_.begin(), present_.end(), key) != present_.end())
      throw ConfigError(file_, keyPath(key), "duplicate key");
    present_.push_back(key);
  }
}

StrictReader::StrictReader(const StrictValue& value)
    : StrictReader(value.node(), value.file(), value.path()) {}

void StrictReader::allow(const std::string& key) {
  if (std::find(allowed_.begin(), allowed_.end(), key) == allowed_.end()) allowed_.push_back(key);
}

bool StrictReader::has(const std::string& key) {
  allow(key);
  return std::find(present_.begin(), present_.end(), key) != present_.end();
}

std::optional<StrictValue> StrictReader::take(const std::string& key) {
  if (!has(key)) return std::nullopt;
  if (std::find(consumed_.begin(), consumed_.end(), key) == consumed_.end())
    consumed_.push_back(key);
  const YAML::Node& const_map = map_;  // const lookup: never inserts
  return StrictValue(const_map[key], file_, keyPath(key));
}

bool StrictReader::read(const std::string& key, double& out, const Range& range,
                        const std::string& unit) {
  auto v = take(key);
  if (v) out = v->asDouble(range, unit);
  return v.has_value();
}

bool StrictReader::read(const std::string& key, int& out, int min, int max) {
  auto v = take(key);
  if (v) out = static_cast<int>(v->asInt(min, max));
  return v.has_value();
}

bool StrictReader::read(const std::string& key, uint64_t& out) {
  auto v = take(key);
  if (v) out = v->asUnsigned();
  return v.has_value();
}

bool StrictReader::read(const std::string& key, bool& out) {
  auto v = take(key);
  if (v) out = v->asBool();
  return v.has_value();
}

bool StrictReader::read(const std::string& key, std::string& out) {
  auto v = take(key);
  if (v) out = v->asString();
  return v.has_value();
}

bool StrictReader::readSection(const std::string& key,
                               const std::function<void(StrictReader&)>& body) {
  auto v = take(key);
  StrictReader section(v ? v->node() : YAML::Node(), file_, keyPath(key));
  body(section);
  section.finish();
  return v.has_value();
}

YAML::Node StrictReader::raw(const std::string& key) {
  auto v = take(key);
  return v ? YAML::Clone(v->node()) : YAML::Node();
}

void StrictReader::fail(const std::string& key, const std::string& problem) const {
  throw ConfigError(file_, keyPath(key), problem);
}

void StrictReader::finish() const {
  for (const auto& key : present_) {
    if (std::find(consumed_.begin(), consumed_.end(), key) != consumed_.end()) continue;
    std::string problem = "unknown key \"" + key + "\" (allowed: " +
                          (allowed_.empty() ? std::string("none") : joinNames(allowed_)) + ")";
    // Suggest the closest allowed key when the unknown one looks like a typo of it.
    const std::string* best = nullptr;
    std::size_t best_distance = 3;  // more than 2 edits is not a typo
    for (const auto& candidate : allowed_) {
      const std::size_t d = editDistance(key, candidate);
      if (d < best_distance) best_distance = d, best = &candidate;
    }
    if (best) problem += "; did you mean \"" + *best + "\"?";
    throw ConfigError(file_, path_, problem);
  }
}

YAML::Node mergeYaml(const YAML::Node& base, const YAML::Node& child) {
  if (!base.IsMap() || !child.IsMap()) return YAML::Clone(child);
  YAML::Node merged(YAML::NodeType::Map);
  for (const auto& entry : base) {
    const std::string& key = entry.first.Scalar();
    const YAML::Node override_value = child[key];
    merged[key] =
        override_value ? mergeYaml(entry.second, override_value) : YAML::Clone(entry.second);
  }
  for (const auto& entry : child) {
    const std::string& key = entry.first.Scalar();
    if (!base[key]) merged[key] = YAML::Clone(entry.second);
  }
  return merged;
}

}  // namespace tracker
