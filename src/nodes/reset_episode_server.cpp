#include "ppo_tracking/nodes/reset_episode_server.hpp"

#include "ppo_tracking/io/config_section.hpp"

namespace ppo_tracking::nodes {

ResetEpisodeServer::ResetEpisodeServer(ros::NodeHandle& private_handle,
                                       const ParameterReader& parameters,
                                       InputStatistics& statistics, Start start)
    : experiments_(parameters.configDir()),
      default_experiment_(parameters.text("experiment")),
      statistics_(statistics),
      start_(std::move(start)) {
  try {
    defaultExperiment();
  } catch (const std::exception& e) {
    parameters.fail("experiment", e.what());
  }
  service_ = private_handle.advertiseService("reset_episode", &ResetEpisodeServer::serve, this);
}

EpisodeRequest ResetEpisodeServer::resolve(const ResetEpisode::Request& request) {
  const std::string name = request.experiment.empty() ? default_experiment_ : request.experiment;
  const Experiment* experiment = nullptr;
  try {
    experiment = &experiments_.get(name);
  } catch (const std::invalid_argument& e) {
    throw ResetRefused("unknown experiment", e.what());
  } catch (const ConfigError& e) {
    throw ResetRefused("invalid experiment", e.what());
  }
  if (request.episode <= episode_)
    throw ResetRefused("episode not increasing", "episode " + std::to_string(request.episode) +
                                                     " is not after the current episode " +
                                                     std::to_string(episode_));
  try {
    return {*experiment,
            referenceOfSet(*experiment, request.reference_set, request.reference_index),
            request.episode};
  } catch (const std::invalid_argument& e) {
    throw ResetRefused("invalid reference", e.what());
  }
}

bool ResetEpisodeServer::serve(ResetEpisode::Request& request, ResetEpisode::Response& response) {
  statistics_.received();
  try {
    const EpisodeRequest episode = resolve(request);
    start_(episode);
    episode_ = episode.episode;
    response.ok = true;
    response.steps = static_cast<std::uint32_t>(episode.reference.steps());
    response.message = "episode " + std::to_string(episode_) + ": " + episode.experiment.name() +
                       ", " + request.reference_set + " reference " +
                       std::to_string(request.reference_index) + ", " +
                       std::to_string(response.steps) + " steps";
  } catch (const ResetRefused& e) {
    statistics_.reject(e.reason(),
                       "ResetEpisode (experiment '" + request.experiment + "', " +
                           request.reference_set + " reference " +
                           std::to_string(request.reference_index) + ", episode " +
                           std::to_string(request.episode) + ")",
                       e.what());
    response.ok = false;
    response.message = e.what();
  }
  return true;
}

}  // namespace ppo_tracking::nodes
