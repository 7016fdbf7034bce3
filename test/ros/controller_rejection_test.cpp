// The controller side of the loop, on the PI node: inputs are paired by
// (episode, step), not by arrival order; a horizon of the wrong length, a
// stale step and invalid gains are rejected and counted; an input whose
// partner never comes times out; and no rejected input reaches the
// controller (its torques equal a headless PI that never saw them).
#include <gtest/gtest.h>
#include <ros/ros.h>

#include <limits>
#include <memory>

#include "graph_probe.hpp"
#include "ppo_tracking/ClutchTorque.h"
#include "ppo_tracking/ReferenceHorizon.h"
#include "ppo_tracking/SetPiGains.h"
#include "ppo_tracking/ShaftSpeeds.h"
#include "ppo_tracking/control/pi_controller.hpp"
#include "ppo_tracking/nodes/parameter_reader.hpp"
#include "ppo_tracking/nodes/peer_connections.hpp"

namespace ppo_tracking {
namespace {

constexpr char kStatistics[] = "/pi_controller/get_statistics";
constexpr double kTimeout = 2.0;  // s
constexpr double kInputTorque = 20.0;
constexpr double kTimeStep = 0.01;

struct Step {
  double w_in;
  double w_out;
  double reference;
};
constexpr Step kSteps[] = {{209.3, 10.0, 209.1}, {209.2, 10.01, 209.4}, {209.6, 10.02, 209.5}};

class ControllerRejection : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    handle_ = std::make_unique<ros::NodeHandle>();
    torques_ = std::make_unique<test::MessageLog<ClutchTorque>>(*handle_, "clutch_torque");
    speeds_ = handle_->advertise<ShaftSpeeds>("shaft_speeds", 100);
    horizons_ = handle_->advertise<ReferenceHorizon>("reference_horizon", 100);
    for (const ros::Publisher* publisher : {&speeds_, &horizons_})
      ASSERT_TRUE(nodes::waitForSubscribers(*publisher, 1, ros::WallDuration(10.0)));
    ASSERT_TRUE(nodes::waitForPublishers(torques_->subscriber(), 1, ros::WallDuration(10.0)));
  }
  static void TearDownTestSuite() {
    torques_.reset();
    speeds_.shutdown();
    horizons_.shutdown();
    handle_.reset();
  }

  void SetUp() override {
    episode_ = ++last_episode_;
    const nodes::ParameterReader parameters(ros::NodeHandle("~"));
    headless_.emplace(loadPiGains(parameters.text("gains_file")), kInputTorque, kTimeStep);
  }

  void sendSpeeds(std::uint32_t step) const {
    ShaftSpeeds speeds;
    speeds.episode = episode_;
    speeds.step = step;
    speeds.w_in = kSteps[step].w_in;
    speeds.w_out = kSteps[step].w_out;
    speeds_.publish(speeds);
  }

  void sendHorizon(std::uint32_t step, std::size_t values = 1) const {
    ReferenceHorizon horizon;
    horizon.episode = episode_;
    horizon.step = step;
    horizon.values.assign(values, kSteps[step].reference);
    horizons_.publish(horizon);
  }

  // The torque of `step` must come exactly once and equal the headless PI's.
  void expectTorque(std::uint32_t step) {
    const std::optional<ClutchTorque> torque = torques_->waitFor(episode_, step, kTimeout);
    ASSERT_TRUE(torque) << "no ClutchTorque of step " << step;
    const double reference = kSteps[step].reference;
    const Horizon horizon{&reference, 1};
    const double expected =
        headless_->capacityTorque({kSteps[step].w_in, kSteps[step].w_out, kInputTorque}, horizon);
    EXPECT_EQ(torque->capacity_torque, expected);
    EXPECT_EQ(torque->controller, "PI");
    ros::WallDuration(0.1).sleep();
    EXPECT_EQ(torques_->count(episode_, step), 1u) << "step " << step << " acted on twice";
  }

  void expectNoTorque(std::uint32_t step) {
    EXPECT_FALSE(torques_->waitFor(episode_, step, 0.2)) << "acted on step " << step;
  }

  static std::uint64_t count(const std::string& reason) {
    return test::rejections(test::statistics(kStatistics), reason);
  }

  static inline std::unique_ptr<ros::NodeHandle> handle_;
  static inline std::unique_ptr<test::MessageLog<ClutchTorque>> torques_;
  static inline ros::Publisher speeds_;
  static inline ros::Publisher horizons_;
  static inline std::uint32_t last_episode_ = 0;
  std::uint32_t episode_ = 0;
  std::optional<PiController> headless_;
};

TEST_F(ControllerRejection, PairsByStepIndexNotArrivalOrder) {
  sendSpeeds(0);
  sendHorizon(1);  // the horizon of the next step comes first
  expectNoTorque(0);
  sendHorizon(0);
  expectTorque(0);
  sendSpeeds(1);
  expectTorque(1);
}

TEST_F(ControllerRejection, WrongHorizonLength) {
  const std::uint64_t before = count("wrong horizon length");
  sendSpeeds(0);
  sendHorizon(0, 3);
  EXPECT_TRUE(test::waitForRejections(kStatistics, "wrong horizon length", before + 1));
  expectNoTorque(0);
  sendHorizon(0);
  expectTorque(0);
}

TEST_F(ControllerRejection, StaleStep) {
  sendSpeeds(0);
  sendHorizon(0);
  expectTorque(0);
  const std::uint64_t before = count("stale step");
  sendSpeeds(0);
  EXPECT_TRUE(test::waitForRejections(kStatistics, "stale step", before + 1));
  sendSpeeds(1);
  sendHorizon(1);
  expectTorque(1);
}

TEST_F(ControllerRejection, MissingPartnerTimesOut) {
  const std::uint64_t before = test::statistics(kStatistics).timeouts;
  sendSpeeds(0);
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(kTimeout);
  while (test::statistics(kStatistics).timeouts == before && ros::WallTime::now() < deadline)
    ros::WallDuration(0.02).sleep();
  EXPECT_EQ(test::statistics(kStatistics).timeouts, before + 1);
  sendHorizon(0);  // too late: its speeds were dropped
  expectNoTorque(0);
  sendSpeeds(1);  // the node keeps running
  sendHorizon(1);
  expectTorque(1);
}

TEST_F(ControllerRejection, InvalidGainsAreRejectedAndValidOnesApplyNextEpisode) {
  SetPiGains invalid;
  invalid.request.proportional = std::numeric_limits<double>::quiet_NaN();
  invalid.request.integral = 5.0;
  const std::uint64_t before = count("invalid gains");
  ASSERT_TRUE(ros::service::call("/pi_controller/set_pi_gains", invalid));
  EXPECT_FALSE(invalid.response.ok);
  EXPECT_EQ(count("invalid gains"), before + 1);

  SetPiGains valid;
  valid.request.proportional = 15.0;
  valid.request.integral = 3.0;
  ASSERT_TRUE(ros::service::call("/pi_controller/set_pi_gains", valid));
  EXPECT_TRUE(valid.response.ok) << valid.response.message;
  headless_.emplace(PiGains{15.0, 3.0}, kInputTorque, kTimeStep);
  sendSpeeds(0);  // new gains only from the next episode: this one is new
  sendHorizon(0);
  expectTorque(0);

  const PiGains file_gains =
      loadPiGains(nodes::ParameterReader(ros::NodeHandle("~")).text("gains_file"));
  SetPiGains restore;
  restore.request.proportional = file_gains.proportional;
  restore.request.integral = file_gains.integral;
  ASSERT_TRUE(ros::service::call("/pi_controller/set_pi_gains", restore));
}

}  // namespace
}  // namespace ppo_tracking

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "controller_rejection_test");
  ros::NodeHandle handle;  // keeps roscpp alive across the test cases
  ros::AsyncSpinner spinner(1);
  spinner.start();
  return RUN_ALL_TESTS();
}
