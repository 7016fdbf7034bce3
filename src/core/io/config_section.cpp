#include "ppo_tracking/io/config_section.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <sstream>

namespace ppo_tracking {

Range Range::positive() { return {0.0, std::numeric_limits<double>::infinity(), true}; }
Range Range::nonNegative() { return {0.0, std::numeric_limits<double>::infinity(), false}; }
Range Range::between(double lo, double hi) { return {lo, hi, false}; }
Range Range::any() {
  return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), false};
}

namespace {

std::string describe(const Range& range) {
  std::ostringstream out;
  if (std::isinf(range.max)) {
    out << (range.min_exclusive ? "> " : ">= ") << range.min;
  } else {
    out << "in " << (range.min_exclusive ? "(" : "[") << range.min << ", " << range.max << "]";
  }
  return out.str();
}

}  // namespace

ConfigSection::ConfigSection(std::shared_ptr<const YamlNode> document, std::string source)
    : ConfigSection(document, *document, std::move(source), "") {}

ConfigSection::ConfigSection(std::shared_ptr<const YamlNode> document, const YamlNode& node,
                             std::string source, std::string path)
    : document_(std::move(document)),
      node_(&node),
      source_(std::move(source)),
      path_(std::move(path)) {
  if (node.kind() != YamlNode::Kind::Mapping)
    throw ConfigError(source_ + ":" + std::to_string(node.line()) + ": " +
                      (path_.empty() ? "document" : path_) + ": expected a mapping");
}

ConfigSection ConfigSection::openFile(const std::string& path) {
  std::shared_ptr<const YamlNode> document;
  try {
    document = std::make_shared<const YamlNode>(loadYamlFile(path));
  } catch (const YamlError& error) {
    throw ConfigError(error.what());
  }
  return ConfigSection(document, path);
}

ConfigSection ConfigSection::fromFile(const std::string& path, const std::string& root_key) {
  ConfigSection root = openFile(path);
  ConfigSection section = root.section(root_key);
  root.finish();
  return section;
}

std::string ConfigSection::where(const std::string& key) const {
  const YamlNode* value = node_->find(key);
  const int line = value ? value->line() : node_->line();
  return source_ + ":" + std::to_string(line) + ": " + (path_.empty() ? key : path_ + "." + key);
}

void ConfigSection::fail(const std::string& key, const std::string& what) const {
  throw ConfigError(where(key) + ": " + what);
}

bool ConfigSection::has(const std::string& key) const { return node_->find(key) != nullptr; }

std::vector<std::string> ConfigSection::keys() const {
  std::vector<std::string> names;
  for (const auto& entry : node_->entries()) names.push_back(entry.first);
  return names;
}

const YamlNode& ConfigSection::require(const std::string& key, YamlNode::Kind kind) {
  const YamlNode* value = node_->find(key);
  if (!value) fail(key, "missing key");
  read_.insert(key);
  if (value->kind() != kind) {
    static const char* names[] = {"a scalar", "a sequence", "a mapping"};
    fail(key, std::string("expected ") + names[static_cast<int>(kind)]);
  }
  return *value;
}

double ConfigSection::parseNumber(const YamlNode& node, const std::string& key, Range range) const {
  const std::string& text = node.scalar();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value))
    fail(key, "expected a finite number, got '" + text + "'");
  const bool low = range.min_exclusive ? value <= range.min : value < range.min;
  if (low || value > range.max)
    fail(key, "value " + text + " out of range, must be " + describe(range));
  return value;
}

long ConfigSection::parseInteger(const YamlNode& node, const std::string& key, long min,
                                 long max) const {
  const std::string& text = node.scalar();
  char* end = nullptr;
  errno = 0;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE)
    fail(key, "expected an integer, got '" + text + "'");
  if (value < min || value > max)
    fail(key, "value " + text + " out of range, must be in [" + std::to_string(min) + ", " +
                  std::to_string(max) + "]");
  return value;
}

double ConfigSection::number(const std::string& key, Range range) {
  return parseNumber(require(key, YamlNode::Kind::Scalar), key, range);
}

long ConfigSection::integer(const std::string& key, long min, long max) {
  return parseInteger(require(key, YamlNode::Kind::Scalar), key, min, max);
}

std::uint64_t ConfigSection::seed(const std::string& key) {
  return static_cast<std::uint64_t>(integer(key, 0, std::numeric_limits<long>::max()));
}

bool ConfigSection::boolean(const std::string& key) {
  const std::string& text = require(key, YamlNode::Kind::Scalar).scalar();
  if (text == "true") return true;
  if (text == "false") return false;
  fail(key, "expected true or false, got '" + text + "'");
}

std::string ConfigSection::text(const std::string& key) {
  const std::string& value = require(key, YamlNode::Kind::Scalar).scalar();
  if (value.empty()) fail(key, "expected a non-empty string");
  return value;
}

std::string ConfigSection::choice(const std::string& key, const std::vector<std::string>& options) {
  const std::string value = text(key);
  std::string list;
  for (const auto& option : options) {
    if (option == value) return value;
    list += (list.empty() ? "" : ", ") + option;
  }
  fail(key, "unknown value '" + value + "', expected one of: " + list);
}

std::vector<double> ConfigSection::numbers(const std::string& key, Range range,
                                           std::size_t min_count) {
  const YamlNode& list = require(key, YamlNode::Kind::Sequence);
  if (list.items().size() < min_count)
    fail(key, "expected at least " + std::to_string(min_count) + " values");
  std::vector<double> values;
  for (const auto& item : list.items()) {
    if (item.kind() != YamlNode::Kind::Scalar) fail(key, "expected a list of numbers");
    values.push_back(parseNumber(item, key, range));
  }
  return values;
}

std::vector<int> ConfigSection::integers(const std::string& key, long min, long max,
                                         std::size_t min_count) {
  const YamlNode& list = require(key, YamlNode::Kind::Sequence);
  if (list.items().size() < min_count)
    fail(key, "expected at least " + std::to_string(min_count) + " values");
  std::vector<int> values;
  for (const auto& item : list.items()) {
    if (item.kind() != YamlNode::Kind::Scalar) fail(key, "expected a list of integers");
    values.push_back(static_cast<int>(parseInteger(item, key, min, max)));
  }
  return values;
}

ConfigSection ConfigSection::section(const std::string& key) {
  const YamlNode& value = require(key, YamlNode::Kind::Mapping);
  return ConfigSection(document_, value, source_, path_.empty() ? key : path_ + "." + key);
}

void ConfigSection::finish() const {
  for (const auto& entry : node_->entries())
    if (!read_.count(entry.first)) fail(entry.first, "unknown key");
}

}  // namespace ppo_tracking
