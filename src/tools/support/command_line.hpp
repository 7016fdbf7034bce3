#pragma once

#include <functional>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace ppo_tracking {

class CommandLineError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "--name value" options and "--flag" switches for the headless tools. Each
// option is declared with its help text and default; unknown options and
// malformed values are errors naming the option.
class CommandLine {
 public:
  CommandLine(std::string program, std::string summary);

  CommandLine& option(const std::string& name, const std::string& default_value,
                      const std::string& help);
  CommandLine& flag(const std::string& name, const std::string& help);

  // Returns false when --help was given (usage is then printed).
  bool parse(int argc, char** argv);

  std::string text(const std::string& name) const;
  int integer(const std::string& name) const;
  double number(const std::string& name) const;
  bool isSet(const std::string& name) const;
  std::vector<std::string> list(const std::string& name) const;  // comma-separated
  // --config-dir, or the package's config folder when it is empty.
  std::string configDir() const;
  std::string usage() const;

 private:
  struct Option {
    std::string value;
    std::string help;
    bool is_flag;
  };
  std::string program_;
  std::string summary_;
  std::map<std::string, Option> options_;
  std::vector<std::string> order_;
  std::set<std::string> given_;
};

// Parses a whole string as an int; `what` names it in the error.
int parseInteger(const std::string& text, const std::string& what);

// Runs a tool's body: any exception becomes "<program>: error: ..." on stderr
// and exit code 2.
int runTool(const std::string& program, const std::function<int()>& body);

}  // namespace ppo_tracking
