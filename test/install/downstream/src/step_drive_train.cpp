// Loads the installed plant config through the core library and steps the
// drive train once: proof that the installed headers and library link.
#include <cstdio>

#include "ppo_tracking/experiment.hpp"
#include "ppo_tracking/plant/drive_train.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: step_drive_train PLANT_YAML\n");
    return 2;
  }
  const ppo_tracking::PlantConfig plant = ppo_tracking::loadPlantConfig(argv[1]);
  const ppo_tracking::DriveTrain<double> drive_train(plant.drive_train, {});
  const auto state = drive_train.initialState(209.0);
  const auto next = drive_train.step(state, drive_train.clutchTorque(state, 20.0));
  std::printf("w_in after one step: %.6f\n", next.input_speed);
  return 0;
}
