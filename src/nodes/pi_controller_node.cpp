#include "ppo_tracking/nodes/node_main.hpp"
#include "ppo_tracking/nodes/pi_controller.hpp"

int main(int argc, char** argv) {
  return ppo_tracking::nodes::spinNode<ppo_tracking::nodes::PiControllerNode>(argc, argv,
                                                                              "pi_controller");
}
