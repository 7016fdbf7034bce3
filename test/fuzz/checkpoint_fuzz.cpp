// The training checkpoint loader, into a run of a tiny RPPO1 config (the
// sizes a checkpoint must match come from the config, as on a resume).
#include <exception>

#include "framed_payload.hpp"
#include "fuzz_input.hpp"
#include "ppo_tracking/experiment.hpp"
#include "ppo_tracking/io/atomic_file.hpp"
#include "ppo_tracking/training/ppo_config.hpp"
#include "ppo_tracking/training/training_run.hpp"

namespace {

ppo_tracking::TrainingRun& run() {
  using namespace ppo_tracking;
  static const Experiment experiment = Experiment::load(PPO_TRACKING_FUZZ_CONFIG_DIR, "smooth");
  static TrainingRun run = [] {
    PpoConfig config = loadPpoConfig(PPO_TRACKING_FUZZ_CONFIG_DIR "/ppo.yaml");
    config.agent.actor_hidden_sizes = {4};
    config.agent.critic_hidden_sizes = {4};
    config.agent.replay_buffer_size = config.agent.batch_size;
    return TrainingRun(
        experiment, ArgumentLayout::parse("RPPO1", experiment.plant().operating_point), config, 0);
  }();
  return run;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = ppo_tracking::fuzz::inputFile("checkpoint.bin");
  try {
    ppo_tracking::writeFileAtomically(path,
                                      ppo_tracking::fuzz::fileOfInput(data, size, "PPOTRKCK", 1));
    static_cast<void>(run().loadCheckpoint(path));
  } catch (const std::exception&) {
  }
  return 0;
}
