#include "ppo_tracking/training/run_files.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <stdexcept>

#include <yaml-cpp/yaml.h>

#include "../io/yaml_document.hpp"
#include "best_actor_json.hpp"
#include "ppo_tracking/io/atomic_file.hpp"
#include "ppo_tracking/io/binary_archive.hpp"
#include "ppo_tracking/plant/plant_registry.hpp"

namespace ppo_tracking {

bool RunFiles::finished() const { return std::filesystem::exists(test()); }

RunFolderLock::RunFolderLock(const std::string& directory) {
  std::filesystem::create_directories(directory);
  const std::string path = directory + "/writer.lock";
  fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
  if (fd_ < 0) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    char holder[24] = {};
    const ssize_t read = ::pread(fd_, holder, sizeof holder - 1, 0);
    ::close(fd_);
    if (error != EWOULDBLOCK)
      throw std::runtime_error(path + ": cannot lock: " + std::strerror(error));
    const std::string pid(holder, read > 0 ? std::strcspn(holder, "\n") : 0);
    throw std::runtime_error(directory + ": another writer (PID " +
                             (pid.empty() ? "not written yet" : pid) +
                             ") holds this run folder (its writer.lock); wait for it to end or "
                             "train into another results folder");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd_, 0) != 0 ||
      ::pwrite(fd_, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size())) {
    const std::string reason = std::strerror(errno);
    ::close(fd_);
    throw std::runtime_error(path + ": cannot write the writer's PID: " + reason);
  }
}

RunFolderLock::~RunFolderLock() { ::close(fd_); }

std::string runDirectory(const std::string& results, const std::string& experiment,
                         const std::string& argument, int run) {
  char name[32];
  std::snprintf(name, sizeof name, "run_%02d", run);
  return results + "/" + experiment + "/" + argument + "/" + name;
}

namespace {

std::string curveRows(const std::vector<CurvePoint>& curve, std::size_t from) {
  std::string rows;
  char line[96];
  for (std::size_t i = from; i < curve.size(); ++i) {
    const CurvePoint& p = curve[i];
    std::snprintf(line, sizeof line, "%d,%.9g,", p.episode, p.training_reward);
    rows += line;
    if (!std::isnan(p.evaluation_reward)) {
      std::snprintf(line, sizeof line, "%.9g", p.evaluation_reward);
      rows += line;
    }
    rows += '\n';
  }
  return rows;
}

}  // namespace

void writeCurve(const std::string& path, const std::vector<CurvePoint>& curve) {
  writeFileAtomically(path, "episode,training_reward,evaluation_reward\n" + curveRows(curve, 0));
}

void appendCurve(const std::string& path, const std::vector<CurvePoint>& curve, std::size_t from) {
  appendDurably(path, curveRows(curve, from));
}

void writeRunSummary(const std::string& path, const RunSummary& s) {
  nlohmann::ordered_json json;
  json["experiment"] = s.experiment;
  json["argument"] = s.argument;
  json["run"] = s.run;
  json["episodes"] = s.episodes;
  json["epochs"] = s.epochs;
  json["untrained_evaluation_reward"] = s.untrained_evaluation;
  json["seconds"] = s.seconds;
  json["dispatch_target"] = s.dispatch_target;
  putBestActor(json, s.best_episode, s.best_evaluation, s.test_rewards);
  writeFileAtomically(path, jsonText(json));
}

std::string describeConfig(const std::string& plant_yaml, const std::string& experiment_yaml,
                           const PpoConfig& config, const std::string& csv_profile) {
  std::string text = plant_yaml + "\n" + experiment_yaml + "\n" + ppoConfigYaml(config);
  if (!csv_profile.empty()) {
    char hash[64];
    std::snprintf(hash, sizeof hash, "fnv1a64 %016llx, %zu bytes",
                  static_cast<unsigned long long>(fnv1a64(csv_profile.data(), csv_profile.size())),
                  csv_profile.size());
    text += "data_files:\n  csv_path: " + std::string(hash) + "\n";
  }
  return text;
}

namespace {

// Every scalar and sequence of a document by its key path ("ppo.clip").
void flatten(const YAML::Node& node, const std::string& path,
             std::map<std::string, std::string>& values) {
  if (node.IsMap()) {
    for (const auto& entry : node)
      flatten(entry.second, path.empty() ? entry.first.Scalar() : path + "." + entry.first.Scalar(),
              values);
  } else if (node.IsSequence()) {
    std::string items;
    for (const auto& item : node) {
      std::map<std::string, std::string> flat;
      flatten(item, "", flat);
      for (const auto& [key, value] : flat) items += key + "=" + value + ";";
    }
    values[path] = items;
  } else {
    values[path] = node.IsScalar() ? node.Scalar() : "";
  }
}

std::map<std::string, std::string> flatConfig(const std::string& text, const std::string& what) {
  std::map<std::string, std::string> values;
  flatten(loadYamlDocument(text, what), "", values);
  return values;
}

}  // namespace

std::vector<std::string> configDifferences(const std::string& old_config,
                                           const std::string& new_config) {
  std::map<std::string, std::string> old_values = flatConfig(old_config, "the run's config.yaml");
  std::map<std::string, std::string> new_values = flatConfig(new_config, "the new config");
  // Optional keys a run's config.yaml may predate hold their defaults.
  std::vector<std::pair<std::string, std::string>> defaults = ppoConfigOptionalDefaults();
  defaults.emplace_back("plant.class", kDefaultPlantClass);
  for (const auto& [key, value] : defaults) {
    old_values.emplace(key, value);
    new_values.emplace(key, value);
  }
  std::vector<std::string> keys;
  for (const auto& [key, value] : old_values) {
    const auto found = new_values.find(key);
    if (found == new_values.end() || found->second != value) keys.push_back(key);
  }
  for (const auto& [key, value] : new_values)
    if (old_values.count(key) == 0) keys.push_back(key);
  return keys;
}

}  // namespace ppo_tracking
