#include "ppo_tracking/nodes/node_main.hpp"
#include "ppo_tracking/nodes/ppo_policy.hpp"

int main(int argc, char** argv) {
  return ppo_tracking::nodes::spinNode<ppo_tracking::nodes::PpoPolicyNode>(argc, argv,
                                                                           "ppo_policy");
}
