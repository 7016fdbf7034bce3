#include "ppo_tracking/nodes/node_main.hpp"
#include "ppo_tracking/nodes/reference.hpp"

int main(int argc, char** argv) {
  return ppo_tracking::nodes::spinNode<ppo_tracking::nodes::ReferenceNode>(argc, argv, "reference");
}
