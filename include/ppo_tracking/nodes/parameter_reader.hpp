#pragma once

#include <ros/node_handle.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace ppo_tracking::nodes {

// A missing or invalid node parameter; the node refuses to start.
class ParameterError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Typed, validated access to a node's private parameters. Getters without a
// fallback require the parameter (a required text must not be empty); every
// error names the parameter's full name and what is wrong with it.
class ParameterReader {
 public:
  explicit ParameterReader(const ros::NodeHandle& private_handle);

  std::string text(const std::string& name) const;
  std::string text(const std::string& name, const std::string& fallback) const;
  std::string choice(const std::string& name, const std::vector<std::string>& options,
                     const std::string& fallback) const;
  int integer(const std::string& name, int min, int max) const;
  int integer(const std::string& name, int min, int max, int fallback) const;
  // A finite number in [min, max].
  double number(const std::string& name, double min, double max, double fallback) const;
  // A duration in seconds, > 0.
  double seconds(const std::string& name, double fallback) const;
  bool boolean(const std::string& name, bool fallback) const;

  // ~config_dir: the folder with plant.yaml and experiments/; the package's
  // config/ folder by default.
  std::string configDir() const;

  // Throws the ParameterError "parameter <full name>: <what>".
  [[noreturn]] void fail(const std::string& name, const std::string& what) const;

 private:
  template <typename T>
  bool read(const std::string& name, T& value, const char* type) const;

  ros::NodeHandle handle_;
};

}  // namespace ppo_tracking::nodes
