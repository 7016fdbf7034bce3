#include "command_line.hpp"

#include "ppo_tracking/io/config_directory.hpp"

#include <cerrno>
#include <cstdlib>
#include <iostream>
#include <sstream>

namespace ppo_tracking {

CommandLine::CommandLine(std::string program, std::string summary)
    : program_(std::move(program)), summary_(std::move(summary)) {}

CommandLine& CommandLine::option(const std::string& name, const std::string& default_value,
                                 const std::string& help) {
  options_[name] = {default_value, help, false};
  order_.push_back(name);
  return *this;
}

CommandLine& CommandLine::flag(const std::string& name, const std::string& help) {
  options_[name] = {"false", help, true};
  order_.push_back(name);
  return *this;
}

bool CommandLine::parse(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << usage();
      return false;
    }
    if (arg.rfind("--", 0) != 0) throw CommandLineError("unexpected argument '" + arg + "'");
    std::string name = arg.substr(2);
    std::string value;
    const auto equals = name.find('=');
    const bool inline_value = equals != std::string::npos;
    if (inline_value) {
      value = name.substr(equals + 1);
      name = name.substr(0, equals);
    }
    const auto it = options_.find(name);
    if (it == options_.end()) throw CommandLineError("unknown option --" + name + "\n" + usage());
    if (it->second.is_flag) {
      if (inline_value) throw CommandLineError("--" + name + " takes no value");
      value = "true";
    } else if (!inline_value) {
      if (i + 1 >= argc) throw CommandLineError("--" + name + " needs a value");
      value = argv[++i];
    }
    it->second.value = value;
    given_.insert(name);
  }
  return true;
}

std::string CommandLine::text(const std::string& name) const {
  const auto it = options_.find(name);
  if (it == options_.end()) throw std::logic_error("undeclared option --" + name);
  return it->second.value;
}

int CommandLine::integer(const std::string& name) const {
  return parseInteger(text(name), "--" + name);
}

int parseInteger(const std::string& value, const std::string& what) {
  char* end = nullptr;
  errno = 0;
  const long parsed = std::strtol(value.c_str(), &end, 10);
  if (value.empty() || *end != '\0' || errno == ERANGE || parsed < -2147483647L ||
      parsed > 2147483647L)
    throw CommandLineError(what + ": expected an integer, got '" + value + "'");
  return static_cast<int>(parsed);
}

double CommandLine::number(const std::string& name) const {
  const std::string value = text(name);
  char* end = nullptr;
  errno = 0;
  const double parsed = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || errno == ERANGE)
    throw CommandLineError("--" + name + ": expected a number, got '" + value + "'");
  return parsed;
}

bool CommandLine::isSet(const std::string& name) const {
  return given_.count(name) > 0 || text(name) == "true";
}

std::vector<std::string> CommandLine::list(const std::string& name) const {
  std::vector<std::string> items;
  std::stringstream in(text(name));
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) items.push_back(item);
  return items;
}

std::string CommandLine::usage() const {
  std::ostringstream out;
  out << "usage: " << program_ << " [options]\n" << summary_ << "\n\noptions:\n";
  for (const auto& name : order_) {
    const Option& o = options_.at(name);
    out << "  --" << name << (o.is_flag ? "" : " VALUE") << "\n      " << o.help;
    if (!o.is_flag && !o.value.empty()) out << " (default: " << o.value << ")";
    out << "\n";
  }
  return out.str();
}

std::string CommandLine::configDir() const {
  const std::string dir = text("config-dir");
  return dir.empty() ? packageConfigDir() : dir;
}

int runTool(const std::string& program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const std::exception& error) {
    std::cerr << program << ": error: " << error.what() << "\n";
    return 2;
  }
}

}  // namespace ppo_tracking
