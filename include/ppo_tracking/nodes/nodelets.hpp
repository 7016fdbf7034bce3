#pragma once

#include <nodelet/nodelet.h>
#include <ros/callback_queue.h>
#include <ros/console.h>
#include <ros/init.h>
#include <ros/node_handle.h>
#include <ros/spinner.h>

#include <exception>
#include <memory>
#include <thread>

namespace ppo_tracking::nodes {

// A node class as a nodelet, built from the same class as its executable (as
// robot_localization builds ekf_localization_node and its nodelet from one
// RosFilter). The node's handles serve their callbacks from a queue of the
// nodelet's own with one thread: they never run concurrently, as under the
// executable's ros::spin(), and a message from another nodelet wakes that
// one thread. Through the manager's queues it would wake two, the manager's
// dispatcher and then a worker: a lock-step step took 1.3-1.5x as long
// (bench/README.md).
// A constructor that throws (a missing parameter) shuts the manager down
// with ROS_FATAL, as the executable exits: rethrowing would fail the load,
// but libnodeletlib 1.10 frees a nodelet that throws from onInit before its
// callback queue (nodelet_core #122, fixed in 1.11).
template <typename Node>
class SpinningNodelet : public nodelet::Nodelet {
 protected:
  void onInit() override {
    ros::NodeHandle handle = getNodeHandle();
    ros::NodeHandle private_handle = getPrivateNodeHandle();
    handle.setCallbackQueue(&queue_);
    private_handle.setCallbackQueue(&queue_);
    try {
      node_ = std::make_unique<Node>(handle, private_handle);
    } catch (const std::exception& e) {
      ROS_FATAL("%s: %s", getName().c_str(), e.what());
      ros::requestShutdown();
      return;
    }
    spinner_.start();
  }

  ros::CallbackQueue queue_;
  std::unique_ptr<Node> node_;
  ros::AsyncSpinner spinner_{1, &queue_};  // last: stops before the node goes
};

// A node whose job is one blocking run() (the trainer, the evaluator): run()
// goes to its own thread, and when it returns the manager shuts down, as the
// executable exits (the launch files make the manager required). The
// destructor stops a run still going (Node::stop) and joins the thread, so
// no callback outlives the node.
template <typename Node>
class RunningNodelet : public SpinningNodelet<Node> {
 public:
  ~RunningNodelet() override {
    if (this->node_) this->node_->stop();
    if (thread_.joinable()) thread_.join();
  }

 private:
  void onInit() override {
    SpinningNodelet<Node>::onInit();
    if (!this->node_) return;
    thread_ = std::thread([this] {
      const int code = this->node_->run();
      ROS_INFO("%s finished (exit code %d): shutting the manager down", this->getName().c_str(),
               code);
      ros::requestShutdown();
    });
  }

  std::thread thread_;
};

}  // namespace ppo_tracking::nodes
