// The nodelet plugins of nodelet_plugins.xml: every node class as a nodelet.
#include <pluginlib/class_list_macros.hpp>

#include "ppo_tracking/nodes/evaluator.hpp"
#include "ppo_tracking/nodes/nodelets.hpp"
#include "ppo_tracking/nodes/oracle.hpp"
#include "ppo_tracking/nodes/pi_controller.hpp"
#include "ppo_tracking/nodes/plant.hpp"
#include "ppo_tracking/nodes/ppo_policy.hpp"
#include "ppo_tracking/nodes/reference.hpp"
#include "ppo_tracking/nodes/trainer.hpp"

namespace ppo_tracking::nodes {

using PlantNodelet = SpinningNodelet<PlantNode>;
using ReferenceNodelet = SpinningNodelet<ReferenceNode>;
using PiControllerNodelet = SpinningNodelet<PiControllerNode>;
using OracleNodelet = SpinningNodelet<OracleNode>;
using PpoPolicyNodelet = SpinningNodelet<PpoPolicyNode>;
using TrainerNodelet = RunningNodelet<TrainerNode>;
using EvaluatorNodelet = RunningNodelet<EvaluatorNode>;

}  // namespace ppo_tracking::nodes

PLUGINLIB_EXPORT_CLASS(ppo_tracking::nodes::PlantNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(ppo_tracking::nodes::ReferenceNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(ppo_tracking::nodes::PiControllerNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(ppo_tracking::nodes::OracleNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(ppo_tracking::nodes::PpoPolicyNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(ppo_tracking::nodes::TrainerNodelet, nodelet::Nodelet)
PLUGINLIB_EXPORT_CLASS(ppo_tracking::nodes::EvaluatorNodelet, nodelet::Nodelet)
