#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <sstream>

#include "ppo_tracking/io/atomic_file.hpp"
#include "ppo_tracking/reference/reference_classes.hpp"

namespace ppo_tracking {

namespace {

double parseField(const std::string& text, const std::string& where, const char* column) {
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(value))
    throw CsvReferenceError(where + ": " + column + " '" + text + "' is not a finite number");
  return value;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
  while (!s.empty() && s.front() == ' ') s.erase(s.begin());
  return s;
}

}  // namespace

CsvReference::CsvReference(const std::string& path, double time_step) {
  std::string text;
  try {
    text = readFile(path);
  } catch (const std::runtime_error& error) {
    throw CsvReferenceError(error.what());
  }
  std::istringstream in(text);
  std::string line;
  int number = 0;
  std::string first_column;
  std::vector<double> keys;
  std::vector<double> values;
  while (std::getline(in, line)) {
    ++number;
    line = trimmed(line);
    if (line.empty() || line[0] == '#') continue;
    const std::string where = path + ":" + std::to_string(number);
    const auto comma = line.find(',');
    if (comma == std::string::npos || line.find(',', comma + 1) != std::string::npos)
      throw CsvReferenceError(where + ": expected two columns '<step|time>,value'");
    const std::string key = trimmed(line.substr(0, comma));
    const std::string value = trimmed(line.substr(comma + 1));
    if (first_column.empty()) {
      if ((key != "step" && key != "time") || value != "value")
        throw CsvReferenceError(where + ": expected header 'step,value' or 'time,value'");
      first_column = key;
      continue;
    }
    const double k = parseField(key, where, first_column.c_str());
    const double v = parseField(value, where, "value");
    if (first_column == "step" && k != static_cast<double>(keys.size()))
      throw CsvReferenceError(where + ": step " + key + " out of order, expected " +
                              std::to_string(keys.size()));
    if (first_column == "time" && !keys.empty() && !(k > keys.back()))
      throw CsvReferenceError(where + ": time " + key + " does not increase");
    keys.push_back(k);
    values.push_back(v);
  }
  if (first_column.empty()) throw CsvReferenceError(path + ": no header line");
  if (values.size() < 2) throw CsvReferenceError(path + ": needs at least two rows");

  if (first_column == "step") {
    values_ = std::move(values);
    return;
  }
  const double start = keys.front();
  const int steps = static_cast<int>(std::floor((keys.back() - start) / time_step + 1e-9));
  if (steps < 1) throw CsvReferenceError(path + ": spans less than one time step");
  std::size_t segment = 0;
  for (int k = 0; k <= steps; ++k) {
    const double t = start + k * time_step;
    while (segment + 2 < keys.size() && keys[segment + 1] < t) ++segment;
    const double w =
        std::clamp((t - keys[segment]) / (keys[segment + 1] - keys[segment]), 0.0, 1.0);
    values_.push_back((1.0 - w) * values[segment] + w * values[segment + 1]);
  }
}

Reference CsvReference::generate(std::uint64_t, std::uint64_t) const {
  return Reference(values_, values_.front());
}

void writeReferenceCsv(const std::string& path, const Reference& reference) {
  std::ostringstream out;
  out << "step,value\n" << std::setprecision(std::numeric_limits<double>::max_digits10);
  for (int k = 0; k <= reference.steps(); ++k) out << k << ',' << reference.at(k) << '\n';
  writeFileAtomically(path, out.str());
}

}  // namespace ppo_tracking
