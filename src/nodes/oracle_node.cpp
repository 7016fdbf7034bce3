#include "ppo_tracking/ros/node_main.hpp"
#include "ppo_tracking/ros/oracle.hpp"

int main(int argc, char** argv) {
  return ppo_tracking::nodes::spinNode<ppo_tracking::nodes::OracleNode>(argc, argv, "oracle");
}
