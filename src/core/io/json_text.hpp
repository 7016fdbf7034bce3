#pragma once

// Internal to the core (not installed): nlohmann-json stays out of the
// public headers.
#include <nlohmann/json.hpp>

#include <string>

namespace ppo_tracking {

// `value` on one line with ", " between items and ": " after keys (the
// layout scripts/result_files.py and the trainer equality test read), keys
// in insertion order, numbers in nlohmann's shortest form that reads back
// to the same double, non-finite numbers as null, invalid UTF-8 replaced;
// with a trailing newline.
std::string jsonText(const nlohmann::ordered_json& value);

}  // namespace ppo_tracking
