// Lock-step round trips through the graph (plant -> reference -> policy ->
// plant: shared pointers in one nodelet manager, or TCP with TCP_NODELAY
// between processes) with a full-size untrained PPO policy, and the policy
// node's inference latency. Start with
//   roslaunch ppo_tracking ros_bench.launch bench:=lockstep [nodelets:=false]
#include <chrono>

#include "ros_bench.hpp"

using namespace ppo_tracking;

struct LockstepBench {
  static constexpr const char* kName = "ros_lockstep";
  static constexpr int kEpisodes = 200;

  static void measure(bench::BenchDriver& driver) {
    const auto start = std::chrono::steady_clock::now();
    const long steps = driver.playEpisodes();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    // The loop alone: from each episode's step 0 to its final state, as seen here.
    double loop_seconds = 0.0;
    const auto speeds = driver.clock().speeds();
    const auto steps_per_episode = static_cast<std::uint32_t>(steps / driver.episodes());
    for (int m = 0; m < driver.episodes(); ++m) {
      const std::uint32_t episode = bench::BenchDriver::kFirstEpisode + m;
      const auto first = speeds.find({episode, 0});
      const auto last = speeds.find({episode, steps_per_episode});
      if (first != speeds.end() && last != speeds.end())
        loop_seconds += last->second.arrival - first->second.arrival;
    }
    std::printf(
        "lock-step through the graph, %s on %s: %ld steps in %d episodes, %.3f s: %.0f round "
        "trips/s with the resets (%.1f us per step), %.0f round trips/s within episodes "
        "(%.1f us per step)\n",
        driver.argument().c_str(), driver.experiment().name().c_str(), steps, driver.episodes(),
        seconds, steps / seconds, 1e6 * seconds / steps, steps / loop_seconds,
        1e6 * loop_seconds / steps);
    bench::printLatency(driver.argument(), bench::policyLatency(false));
  }
};

PPO_TRACKING_BENCH(LockstepBench)
