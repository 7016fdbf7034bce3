#include "ppo_tracking/nodes/oracle.hpp"

#include "ppo_tracking/nodes/experiment_library.hpp"

namespace ppo_tracking::nodes {

namespace {

PreviewOracle makeOracle(const ParameterReader& parameters) {
  const Experiment experiment = loadExperimentParameter(parameters);
  return PreviewOracle(experiment.plant().drive_train, experiment.config().lag,
                       experiment.config().reward_beta, parameters.integer("horizon", 0, 10000));
}

}  // namespace

OracleNode::OracleNode(ros::NodeHandle& handle, ros::NodeHandle& private_handle)
    : OracleNode(handle, private_handle, ParameterReader(private_handle)) {}

OracleNode::OracleNode(ros::NodeHandle& handle, ros::NodeHandle& private_handle,
                       const ParameterReader& parameters)
    : oracle_(makeOracle(parameters)),
      loop_(handle, private_handle, parameters, oracle_.horizon(),
            [this]() -> Controller* { return &oracle_; }) {}

}  // namespace ppo_tracking::nodes
