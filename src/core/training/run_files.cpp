#include "ppo_tracking/training/run_files.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "ppo_tracking/control/evaluation.hpp"
#include "ppo_tracking/io/atomic_file.hpp"
#include "ppo_tracking/io/json_writer.hpp"
#include "ppo_tracking/io/yaml_document.hpp"

namespace ppo_tracking {

bool RunFiles::finished() const { return std::filesystem::exists(test()); }

std::string runDirectory(const std::string& results, const std::string& experiment,
                         const std::string& argument, int run) {
  char name[32];
  std::snprintf(name, sizeof name, "run_%02d", run);
  return results + "/" + experiment + "/" + argument + "/" + name;
}

void writeCurve(const std::string& path, const std::vector<CurvePoint>& curve) {
  std::ostringstream out;
  out << "episode,training_reward,evaluation_reward\n";
  char line[96];
  for (const CurvePoint& p : curve) {
    std::snprintf(line, sizeof line, "%d,%.9g,", p.episode, p.training_reward);
    out << line;
    if (!std::isnan(p.evaluation_reward)) {
      std::snprintf(line, sizeof line, "%.9g", p.evaluation_reward);
      out << line;
    }
    out << '\n';
  }
  writeFileAtomically(path, out.str());
}

void writeRunSummary(const std::string& path, const RunSummary& s) {
  const RewardStatistics test = rewardStatistics(s.test_rewards);
  JsonWriter json;
  json.beginObject()
      .key("experiment")
      .value(s.experiment)
      .key("argument")
      .value(s.argument)
      .key("run")
      .value(s.run)
      .key("episodes")
      .value(s.episodes)
      .key("epochs")
      .value(s.epochs)
      .key("untrained_evaluation_reward")
      .value(s.untrained_evaluation)
      .key("best_episode")
      .value(s.best_episode)
      .key("best_evaluation_reward")
      .value(s.best_evaluation)
      .key("seconds")
      .value(s.seconds)
      .key("test_mean")
      .value(test.mean)
      .key("test_std")
      .value(test.std)
      .key("test_rewards")
      .values(s.test_rewards)
      .endObject();
  writeFileAtomically(path, json.str());
}

std::string describeConfig(const std::string& plant_yaml, const std::string& experiment_yaml,
                           const PpoConfig& config) {
  const auto list = [](const std::vector<int>& sizes) {
    std::string text = "[";
    for (std::size_t i = 0; i < sizes.size(); ++i)
      text += (i ? ", " : "") + std::to_string(sizes[i]);
    return text + "]";
  };
  const PpoHyperParameters& a = config.agent;
  const TrainingProtocol& t = config.training;
  std::ostringstream out;
  out.precision(17);
  out << plant_yaml << "\n"
      << experiment_yaml << "\n"
      << "ppo:\n"
      << "  actor_hidden_sizes: " << list(a.actor_hidden_sizes) << "\n"
      << "  critic_hidden_sizes: " << list(a.critic_hidden_sizes) << "\n"
      << "  actor_learning_rate: " << a.actor_learning_rate << "\n"
      << "  critic_learning_rate: " << a.critic_learning_rate << "\n"
      << "  batch_size: " << a.batch_size << "\n"
      << "  replay_buffer_size: " << a.replay_buffer_size << "\n"
      << "  initial_std: " << a.initial_std << "\n"
      << "  clip: " << a.clip << "\n"
      << "  target_smoothing: " << a.target_smoothing << "\n"
      << "  target_update_period: " << a.target_update_period << "\n"
      << "  entropy_coefficient: " << a.entropy_coefficient << "\n"
      << "  discount: " << a.discount << "\n"
      << "  gae_lambda: " << a.gae_lambda << "\n"
      << "  actor_output_bias: " << a.actor_output_bias << "\n"
      << "training:\n"
      << "  runs: " << t.runs << "\n"
      << "  episodes: " << t.episodes << "\n"
      << "  epochs_per_episode: " << t.epochs_per_episode << "\n"
      << "  evaluation_period: " << t.evaluation_period << "\n"
      << "  seed: " << t.seed << "\n"
      << "  checkpoint_period: " << t.checkpoint_period << "\n"
      << "  progress_period: " << t.progress_period << "\n";
  return out.str();
}

namespace {

// Every scalar and sequence of a document by its key path ("ppo.clip").
void flatten(const YamlNode& node, const std::string& path,
             std::map<std::string, std::string>& values) {
  switch (node.kind()) {
    case YamlNode::Kind::Scalar:
      values[path] = node.scalar();
      break;
    case YamlNode::Kind::Sequence: {
      std::string items;
      for (const YamlNode& item : node.items()) {
        std::map<std::string, std::string> flat;
        flatten(item, "", flat);
        for (const auto& [key, value] : flat) items += key + "=" + value + ";";
      }
      values[path] = items;
      break;
    }
    case YamlNode::Kind::Mapping:
      for (const auto& [key, value] : node.entries())
        flatten(value, path.empty() ? key : path + "." + key, values);
      break;
  }
}

}  // namespace

std::vector<std::string> configDifferences(const std::string& old_config,
                                           const std::string& new_config) {
  std::map<std::string, std::string> old_values;
  std::map<std::string, std::string> new_values;
  flatten(parseYaml(old_config, "the run's config.yaml"), "", old_values);
  flatten(parseYaml(new_config, "the new config"), "", new_values);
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
