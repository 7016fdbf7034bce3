// The real-time plant (100 Hz wall timer) with a full-size untrained PPO
// policy for ~episodes seconds: missed deadlines, the jitter of the plant's
// ticks and the reaction time (ShaftSpeeds stamp to the ClutchTorque
// answering it, as seen here) against the period. Start with
//   roslaunch ppo_tracking ros_bench.launch bench:=realtime
#include <cmath>

#include "ppo_tracking/GetStatistics.h"
#include "ros_bench.hpp"

using namespace ppo_tracking;

namespace {

std::uint64_t missedDeadlines() {
  GetStatistics call;
  if (!ros::service::call("/plant/get_statistics", call))
    throw std::runtime_error("call of /plant/get_statistics failed");
  return call.response.missed_deadlines;
}

void printMicroseconds(const char* what, const std::vector<double>& seconds) {
  double max = 0.0;
  for (const double s : seconds) max = std::max(max, s);
  std::printf("%s over %zu steps: median %.1f us, p99 %.1f us, max %.1f us\n", what, seconds.size(),
              1e6 * bench::quantile(seconds, 0.5), 1e6 * bench::quantile(seconds, 0.99), 1e6 * max);
}

}  // namespace

struct RealtimeBench {
  static constexpr const char* kName = "ros_realtime";
  static constexpr int kEpisodes = 60;

  static void measure(bench::BenchDriver& driver) {
    const double period = driver.experiment().plant().drive_train.time_step;
    const std::uint64_t missed_before = missedDeadlines();
    const long steps = driver.playEpisodes();
    const std::uint64_t missed = missedDeadlines() - missed_before;

    std::vector<double> tick_jitter;  // |interval between the plant's ticks - period|
    std::vector<double> reaction;     // ShaftSpeeds stamp -> its ClutchTorque here
    const auto speeds = driver.clock().speeds();
    const auto torques = driver.clock().torques();
    for (auto it = speeds.begin(); it != speeds.end(); ++it) {
      const auto [episode, step] = it->first;
      if (episode < bench::BenchDriver::kFirstEpisode) continue;
      const auto next = std::next(it);
      if (next != speeds.end() && next->first == bench::StepClock::Key{episode, step + 1})
        tick_jitter.push_back(std::abs(next->second.stamp - it->second.stamp - period));
      const auto torque = torques.find(it->first);
      if (torque != torques.end()) reaction.push_back(torque->second - it->second.stamp);
    }
    std::printf(
        "real-time plant at %.0f Hz, %s on %s: %ld steps in %d episodes (%.0f s), %lu missed "
        "deadlines\n",
        1.0 / period, driver.argument().c_str(), driver.experiment().name().c_str(), steps,
        driver.episodes(), steps * period, static_cast<unsigned long>(missed));
    printMicroseconds("plant tick jitter |dt - period|", tick_jitter);
    printMicroseconds("reaction time (ShaftSpeeds stamp to ClutchTorque)", reaction);
    bench::printLatency(driver.argument(), bench::policyLatency(false));
  }
};

PPO_TRACKING_BENCH(RealtimeBench)
