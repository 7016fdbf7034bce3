#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ppo_tracking {

// The subset of YAML our config files use: block mappings (nested by
// indentation), block sequences ("- item"), flow sequences of scalars
// ("[1, 2, 3]"), plain and quoted scalars, and comments. Anything else is a
// parse error naming the file and line, never a silent misreading.
class YamlNode {
 public:
  enum class Kind { Scalar, Sequence, Mapping };

  Kind kind() const { return kind_; }
  int line() const { return line_; }
  const std::string& scalar() const { return scalar_; }
  const std::vector<YamlNode>& items() const { return items_; }
  const std::vector<std::pair<std::string, YamlNode>>& entries() const { return entries_; }
  const YamlNode* find(const std::string& key) const;

  static YamlNode makeScalar(std::string value, int line);
  static YamlNode makeSequence(int line);
  static YamlNode makeMapping(int line);
  void append(YamlNode item) { items_.push_back(std::move(item)); }
  void insert(std::string key, YamlNode value) {
    entries_.emplace_back(std::move(key), std::move(value));
  }

 private:
  Kind kind_ = Kind::Scalar;
  int line_ = 0;
  std::string scalar_;
  std::vector<YamlNode> items_;
  std::vector<std::pair<std::string, YamlNode>> entries_;
};

class YamlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// `source` names the text in error messages ("config/plant.yaml").
YamlNode parseYaml(const std::string& text, const std::string& source);
YamlNode loadYamlFile(const std::string& path);

}  // namespace ppo_tracking
