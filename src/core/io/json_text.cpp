#include "json_text.hpp"

namespace ppo_tracking {

namespace {

std::string scalarText(const nlohmann::ordered_json& value) {
  return value.dump(-1, ' ', false, nlohmann::ordered_json::error_handler_t::replace);
}

void append(std::string& out, const nlohmann::ordered_json& value) {
  if (value.is_object()) {
    out += '{';
    const char* separator = "";
    for (const auto& item : value.items()) {
      out += separator + scalarText(item.key()) + ": ";
      append(out, item.value());
      separator = ", ";
    }
    out += '}';
  } else if (value.is_array()) {
    out += '[';
    const char* separator = "";
    for (const auto& item : value) {
      out += separator;
      append(out, item);
      separator = ", ";
    }
    out += ']';
  } else {
    out += scalarText(value);
  }
}

}  // namespace

std::string jsonText(const nlohmann::ordered_json& value) {
  std::string out;
  append(out, value);
  return out + "\n";
}

}  // namespace ppo_tracking
