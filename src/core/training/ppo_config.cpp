#include "ppo_tracking/training/ppo_config.hpp"

#include "ppo_tracking/io/config_section.hpp"
#include "ppo_tracking/ppo/weights_file.hpp"

namespace ppo_tracking {

PpoConfig loadPpoConfig(const std::string& path) {
  ConfigSection root = ConfigSection::openFile(path);
  PpoConfig c;

  ConfigSection ppo = root.section("ppo");
  PpoHyperParameters& a = c.agent;
  // Widths a weights file may hold; learning rates above 1 only diverge.
  a.actor_hidden_sizes = ppo.integers("actor_hidden_sizes", 1, kMaxLayerWidth);
  a.critic_hidden_sizes = ppo.integers("critic_hidden_sizes", 1, kMaxLayerWidth);
  const Range learning_rate{0.0, 1.0, /*min_exclusive=*/true};
  a.actor_learning_rate = ppo.number("actor_learning_rate", learning_rate);
  a.critic_learning_rate = ppo.number("critic_learning_rate", learning_rate);
  a.batch_size = static_cast<int>(ppo.integer("batch_size", 1, 1000000));
  a.replay_buffer_size =
      static_cast<int>(ppo.integer("replay_buffer_size", a.batch_size, 100000000));
  a.initial_std = ppo.number("initial_std", Range{0.0, 1e4, true});
  a.clip = ppo.number("clip", Range::between(0.0, 1.0));
  a.target_smoothing = ppo.number("target_smoothing", Range::between(0.0, 1.0));
  a.target_update_period = static_cast<int>(ppo.integer("target_update_period", 1, 1000000));
  a.entropy_coefficient = ppo.number("entropy_coefficient", Range::between(0.0, 1e4));
  a.discount = ppo.number("discount", Range::between(0.0, 1.0));
  a.gae_lambda = ppo.number("gae_lambda", Range::between(0.0, 1.0));
  a.actor_output_bias = ppo.number("actor_output_bias", Range::between(-1e4, 1e4));
  ppo.finish();

  ConfigSection training = root.section("training");
  TrainingProtocol& t = c.training;
  t.runs = static_cast<int>(training.integer("runs", 1, 100000));
  t.episodes = static_cast<int>(training.integer("episodes", 1, 100000000));
  t.epochs_per_episode = static_cast<int>(training.integer("epochs_per_episode", 0, 1000000));
  t.evaluation_period = static_cast<int>(training.integer("evaluation_period", 1, 100000000));
  t.seed = training.seed("seed");
  t.checkpoint_period = static_cast<int>(training.integer("checkpoint_period", 1, 100000000));
  t.progress_period = static_cast<int>(training.integer("progress_period", 1, 100000000));
  training.finish();

  root.finish();
  return c;
}

}  // namespace ppo_tracking
