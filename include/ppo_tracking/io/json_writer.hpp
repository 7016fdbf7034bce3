#pragma once

#include <string>
#include <vector>

namespace ppo_tracking {

// Builds a JSON document by appending: begin/end objects and arrays, keys and
// values. Numbers are written with full double precision; non-finite numbers
// become null (JSON has no NaN).
class JsonWriter {
 public:
  JsonWriter& beginObject();
  JsonWriter& endObject();
  JsonWriter& beginArray();
  JsonWriter& endArray();
  JsonWriter& key(const std::string& name);
  JsonWriter& value(double number);
  JsonWriter& value(long number);
  JsonWriter& value(int number) { return value(static_cast<long>(number)); }
  JsonWriter& value(bool flag);
  JsonWriter& value(const std::string& text);
  JsonWriter& value(const char* text) { return value(std::string(text)); }
  JsonWriter& values(const std::vector<double>& numbers);

  // The document, with a trailing newline.
  std::string str() const { return out_ + "\n"; }

 private:
  void separate();

  std::string out_;
  std::vector<bool> first_;  // per open container: nothing written yet
  bool after_key_ = false;
};

}  // namespace ppo_tracking
