#include "ppo_tracking/io/yaml_document.hpp"

#include <sstream>

#include "ppo_tracking/io/atomic_file.hpp"

namespace ppo_tracking {

const YamlNode* YamlNode::find(const std::string& key) const {
  for (const auto& entry : entries_)
    if (entry.first == key) return &entry.second;
  return nullptr;
}

YamlNode YamlNode::makeScalar(std::string value, int line) {
  YamlNode node;
  node.kind_ = Kind::Scalar;
  node.scalar_ = std::move(value);
  node.line_ = line;
  return node;
}

YamlNode YamlNode::makeSequence(int line) {
  YamlNode node;
  node.kind_ = Kind::Sequence;
  node.line_ = line;
  return node;
}

YamlNode YamlNode::makeMapping(int line) {
  YamlNode node;
  node.kind_ = Kind::Mapping;
  node.line_ = line;
  return node;
}

namespace {

struct Line {
  int number;
  int indent;
  std::string text;  // without indentation and comment, right-trimmed
};

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(' ');
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(' ');
  return s.substr(first, last - first + 1);
}

class Parser {
 public:
  Parser(const std::string& text, std::string source) : source_(std::move(source)) {
    std::istringstream in(text);
    std::string raw;
    int number = 0;
    while (std::getline(in, raw)) {
      ++number;
      if (!raw.empty() && raw.back() == '\r') raw.pop_back();
      if (raw.find('\t') != std::string::npos) fail(number, "tab character (indent with spaces)");
      const std::string content = stripComment(raw, number);
      const std::string trimmed = trim(content);
      if (trimmed.empty() || trimmed == "---") continue;
      const int indent = static_cast<int>(content.find_first_not_of(' '));
      lines_.push_back({number, indent, trimmed});
    }
  }

  YamlNode parseDocument() {
    if (lines_.empty()) fail(1, "empty document");
    YamlNode root = parseBlock(lines_[0].indent);
    if (pos_ < lines_.size()) fail(lines_[pos_].number, "unexpected indentation");
    return root;
  }

 private:
  [[noreturn]] void fail(int line, const std::string& what) const {
    throw YamlError(source_ + ":" + std::to_string(line) + ": " + what);
  }

  std::string stripComment(const std::string& raw, int number) const {
    char quote = 0;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      const char c = raw[i];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '"' || c == '\'') {
        quote = c;
      } else if (c == '#' && (i == 0 || raw[i - 1] == ' ')) {
        return raw.substr(0, i);
      }
    }
    if (quote) fail(number, "unterminated quoted string");
    return raw;
  }

  YamlNode parseBlock(int indent) {
    const Line& first = lines_[pos_];
    if (first.text.rfind("- ", 0) == 0 || first.text == "-") return parseSequence(indent);
    return parseMapping(indent);
  }

  YamlNode parseSequence(int indent) {
    YamlNode node = YamlNode::makeSequence(lines_[pos_].number);
    while (pos_ < lines_.size() && lines_[pos_].indent == indent) {
      const Line line = lines_[pos_];
      if (line.text.rfind("- ", 0) != 0 && line.text != "-")
        fail(line.number, "expected '- ' item in sequence");
      const std::string rest = trim(line.text.substr(1));
      if (rest.empty()) fail(line.number, "empty sequence item");
      if (rest.find(": ") != std::string::npos || rest.back() == ':')
        fail(line.number, "mappings inside sequences are not supported");
      node.append(parseValue(rest, line.number));
      ++pos_;
    }
    return node;
  }

  YamlNode parseMapping(int indent) {
    YamlNode node = YamlNode::makeMapping(lines_[pos_].number);
    while (pos_ < lines_.size() && lines_[pos_].indent == indent) {
      const Line line = lines_[pos_];
      std::size_t colon = line.text.find(": ");
      if (colon == std::string::npos && line.text.back() == ':') colon = line.text.size() - 1;
      if (colon == std::string::npos || colon == 0) fail(line.number, "expected 'key: value'");
      const std::string key = unquote(trim(line.text.substr(0, colon)), line.number);
      if (node.find(key)) fail(line.number, "duplicate key '" + key + "'");
      const std::string rest = trim(line.text.substr(colon + 1));
      ++pos_;
      if (!rest.empty()) {
        node.insert(key, parseValue(rest, line.number));
        continue;
      }
      if (pos_ >= lines_.size() || lines_[pos_].indent <= indent)
        fail(line.number, "key '" + key + "' has no value");
      node.insert(key, parseBlock(lines_[pos_].indent));
    }
    if (pos_ < lines_.size() && lines_[pos_].indent > indent)
      fail(lines_[pos_].number, "unexpected indentation");
    return node;
  }

  YamlNode parseValue(const std::string& text, int line) {
    if (text.front() == '{') fail(line, "flow mappings are not supported");
    if (text.front() != '[') return YamlNode::makeScalar(unquote(text, line), line);
    if (text.back() != ']') fail(line, "unterminated flow sequence");
    YamlNode node = YamlNode::makeSequence(line);
    const std::string inner = trim(text.substr(1, text.size() - 2));
    if (inner.empty()) return node;
    std::stringstream items(inner);
    std::string item;
    while (std::getline(items, item, ',')) {
      item = trim(item);
      if (item.empty()) fail(line, "empty item in flow sequence");
      if (item.front() == '[') fail(line, "nested flow sequences are not supported");
      node.append(YamlNode::makeScalar(unquote(item, line), line));
    }
    return node;
  }

  std::string unquote(const std::string& text, int line) const {
    if (text.size() >= 2 && (text.front() == '"' || text.front() == '\'')) {
      if (text.back() != text.front()) fail(line, "unterminated quoted string");
      return text.substr(1, text.size() - 2);
    }
    return text;
  }

  std::string source_;
  std::vector<Line> lines_;
  std::size_t pos_ = 0;
};

}  // namespace

YamlNode parseYaml(const std::string& text, const std::string& source) {
  return Parser(text, source).parseDocument();
}

YamlNode loadYamlFile(const std::string& path) {
  std::string text;
  try {
    text = readFile(path);  // says why: missing, a directory, ...
  } catch (const std::runtime_error& error) {
    throw YamlError(error.what());
  }
  return parseYaml(text, path);
}

}  // namespace ppo_tracking
