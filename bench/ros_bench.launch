<!-- The graph benchmarks: plant, reference node, the PPO policy node (a
     full-size untrained RPPO-N policy the bench node loads) and the bench
     node as the episode driver; the launch ends with the bench.
       roslaunch ppo_tracking ros_bench.launch bench:=lockstep
       roslaunch ppo_tracking ros_bench.launch bench:=realtime -->
<launch>
  <arg name="bench" doc="lockstep (round trips, inference latency) | realtime (100 Hz for 60 s)"/>
  <arg name="experiment" default="smooth"/>
  <arg name="horizon" default="3" doc="N of the RPPO-N policy"/>
  <arg name="episodes" default="$(eval 60 if arg('bench') == 'realtime' else 200)"/>
  <arg name="realtime" value="$(eval arg('bench') == 'realtime')"/>
  <arg name="sim_time" default="$(eval not arg('realtime'))"
       doc="/use_sim_time: true as in lock-step evaluation, false as in training"/>

  <param name="use_sim_time" value="$(arg sim_time)"/>
  <include file="$(find ppo_tracking)/launch/plant.launch">
    <arg name="experiment" value="$(arg experiment)"/>
    <arg name="realtime" value="$(arg realtime)"/>
    <arg name="expected_subscribers" value="3"/>
  </include>
  <include file="$(find ppo_tracking)/launch/reference.launch">
    <arg name="experiment" value="$(arg experiment)"/>
    <arg name="horizon" value="$(arg horizon)"/>
  </include>
  <include file="$(find ppo_tracking)/launch/policy.launch">
    <arg name="argument" value="RPPO$(arg horizon)"/>
    <arg name="torque_subscribers" value="2"/>
  </include>
  <node name="ros_$(arg bench)" pkg="ppo_tracking" type="ros_$(arg bench)" output="screen"
        required="true">
    <param name="experiment" value="$(arg experiment)"/>
    <param name="argument" value="RPPO$(arg horizon)"/>
    <param name="episodes" value="$(arg episodes)"/>
    <param name="ppo_config" value="$(find ppo_tracking)/config/ppo.yaml"/>
  </node>
</launch>
