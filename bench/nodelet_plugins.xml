<!-- The graph benchmarks of bench/ros_*.cpp as nodelets (ros_bench.launch
     nodelets:=true), so the bench drives the graph from inside its manager. -->
<library path="lib/libppo_tracking_bench_nodelets">
  <class name="ppo_tracking/ros_lockstep" type="ppo_tracking::bench::LockstepBenchNodelet"
         base_class_type="nodelet::Nodelet">
    <description>Lock-step round trips and inference latency.</description>
  </class>
  <class name="ppo_tracking/ros_realtime" type="ppo_tracking::bench::RealtimeBenchNodelet"
         base_class_type="nodelet::Nodelet">
    <description>The real-time plant at 100 Hz: missed deadlines, jitter, reaction time.</description>
  </class>
</library>
