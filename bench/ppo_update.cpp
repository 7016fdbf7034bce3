// Times the PPO epoch (Algorithm 1's inner loop) of ppo_tracking against the
// same epoch in PyTorch (bench/ppo_update_torch.py), one core each.
//   bench_ppo_update [--epochs N] [--dimension D] [--torch-script PATH]

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "ppo_tracking/ppo/ppo_agent.hpp"

namespace {

using ppo_tracking::MlpShape;
using ppo_tracking::PpoAgent;
using ppo_tracking::PpoHyperParameters;
using ppo_tracking::Random;
using ppo_tracking::ReplayBuffer;
using Clock = std::chrono::steady_clock;

// One Zen 5 core as given for this machine: 2 x 512-bit FMA per cycle
// (64 FP32 FLOP) at 3.5 GHz. (A register-only FMA loop runs faster at boost
// clock; a broadcast-and-FMA GEMM kernel with data in L1 reaches about this.)
constexpr double kCorePeakGflops = 225.0;
// Paper: 2000 episodes x 100 steps, each episode followed by 100 epochs.
constexpr double kRunEpochs = 200000;
constexpr double kRunSteps = 200000;

double forwardFlopsPerSample(const MlpShape& shape) {
  double flops = 0;
  for (int l = 0; l < shape.layers(); ++l)
    flops += 2.0 * shape.layerInputs(l) * shape.layerOutputs(l);
  return flops;
}

// Weight gradients of every layer, input gradients of all but the first.
double backwardFlopsPerSample(const MlpShape& shape) {
  const double first = 2.0 * shape.layerInputs(0) * shape.layerOutputs(0);
  return 2 * forwardFlopsPerSample(shape) - first;
}

// Critic: V(s), V'(s'), backward, updated V on [s | s']; actor: forward, backward.
double flopsPerEpoch(const PpoAgent& agent) {
  const double batch = agent.hyperParameters().batch_size;
  const MlpShape& critic = agent.critic().shape();
  const MlpShape& actor = agent.policy().meanNetwork().shape();
  return batch * (4 * forwardFlopsPerSample(critic) + backwardFlopsPerSample(critic) +
                  forwardFlopsPerSample(actor) + backwardFlopsPerSample(actor));
}

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Runs the PyTorch script; returns its epochs/s, or a negative value.
double torchEpochsPerSecond(const std::string& script, int epochs, int dimension) {
  if (!std::filesystem::exists(script)) return -1;
  const std::string command = "env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/python3 '" +
                              script + "' --epochs " + std::to_string(epochs) + " --dimension " +
                              std::to_string(dimension) + " 2>/dev/null";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return -1;
  char line[512];
  double rate = -1;
  while (std::fgets(line, sizeof line, pipe.get())) {
    std::sscanf(line, "epochs_per_second: %lf", &rate);
  }
  return rate;
}

}  // namespace

int main(int argc, char** argv) {
  int epochs = 2000;
  int dimension = 4;  // GPPO1
  std::string torch_script =
      (std::filesystem::path(__FILE__).parent_path() / "ppo_update_torch.py").string();
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string option = argv[i];
    if (option == "--epochs") {
      epochs = std::atoi(argv[i + 1]);
    } else if (option == "--dimension") {
      dimension = std::atoi(argv[i + 1]);
    } else if (option == "--torch-script") {
      torch_script = argv[i + 1];
    } else {
      std::fprintf(stderr, "unknown option %s\n", option.c_str());
      return 2;
    }
  }

  const PpoHyperParameters parameters;
  PpoAgent agent(dimension, parameters);
  Random random(1);
  ReplayBuffer buffer(dimension, parameters.replay_buffer_size);
  Eigen::VectorXf argument(dimension), next(dimension);
  for (int n = 0; n < parameters.replay_buffer_size; ++n) {
    for (int i = 0; i < dimension; ++i) {
      argument[i] = static_cast<float>(random.normal());
      next[i] = static_cast<float>(random.normal());
    }
    const auto action = agent.act(argument, true, random);
    buffer.add(argument, action.action, -static_cast<float>(random.uniform()), next,
               action.log_probability, n / 100, n % 100);
  }

  const int acting_steps = 20000;
  auto start = Clock::now();
  float sink = 0;
  for (int k = 0; k < acting_steps; ++k) sink += agent.act(argument, true, random).action;
  const double seconds_per_step = secondsSince(start) / acting_steps;

  for (int h = 0; h < 50; ++h) agent.update(buffer, random);  // warm-up
  // The cores are shared: time rounds and keep the fastest, the one least
  // disturbed by other work.
  const int rounds = 10;
  const int epochs_per_round = std::max(1, epochs / rounds);
  double best_round = 1e300, total = 0;
  for (int round = 0; round < rounds; ++round) {
    start = Clock::now();
    for (int h = 0; h < epochs_per_round; ++h)
      sink += static_cast<float>(agent.update(buffer, random).critic_loss);
    const double seconds = secondsSince(start);
    best_round = std::min(best_round, seconds);
    total += seconds;
  }
  const double ours = epochs_per_round / best_round;
  const double mean_rate = rounds * epochs_per_round / total;
  const double gflops = flopsPerEpoch(agent) * ours / 1e9;

  std::printf("PPO epoch: batch %d, networks %s and %s\n", parameters.batch_size,
              agent.policy().meanNetwork().shape().describe().c_str(),
              agent.critic().shape().describe().c_str());
  std::printf("matrix products per epoch: %.1f MFLOP\n", flopsPerEpoch(agent) / 1e6);
  std::printf("ours:    %.1f epochs/s (best of %d rounds of %d epochs; mean %.1f)\n", ours, rounds,
              epochs_per_round, mean_rate);
  const double torch = torchEpochsPerSecond(torch_script, std::max(200, epochs / 5), dimension);
  if (torch > 0) {
    std::printf("PyTorch: %.1f epochs/s\n", torch);
    std::printf("ratio:   %.2f x PyTorch\n", ours / torch);
  } else {
    std::printf("PyTorch: not available\n");
  }
  std::printf("ours:    %.1f GFLOP/s = %.0f%% of one core's FP32 peak (%.0f GFLOP/s)\n", gflops,
              100 * gflops / kCorePeakGflops, kCorePeakGflops);
  std::printf("acting:  %.2f us per step (actor forward, one sample)\n", seconds_per_step * 1e6);
  const double run_seconds = kRunEpochs / ours + kRunSteps * seconds_per_step;
  std::printf("one full run (%.0f epochs + %.0f steps): %.0f s = %.1f min\n", kRunEpochs, kRunSteps,
              run_seconds, run_seconds / 60);
  return sink == 12345.0f ? 1 : 0;  // keeps the timed work observable
}
