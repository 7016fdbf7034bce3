#pragma once

#include <ros/node_handle.h>

#include "ppo_tracking/control/preview_oracle.hpp"
#include "ppo_tracking/nodes/controller_loop.hpp"

namespace ppo_tracking::nodes {

// The core PreviewOracle on the live loop: it knows the plant of ~experiment
// and sees ~horizon future reference values.
class OracleNode {
 public:
  OracleNode(ros::NodeHandle& handle, ros::NodeHandle& private_handle);

 private:
  OracleNode(ros::NodeHandle& handle, ros::NodeHandle& private_handle,
             const ParameterReader& parameters);

  PreviewOracle oracle_;
  ControllerLoop loop_;
};

}  // namespace ppo_tracking::nodes
