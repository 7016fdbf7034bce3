<!-- The deployed policy: the C export of a committed policy (CMake's
     PPO_TRACKING_DEPLOYED_POLICY, by default smooth_RPPO1_run_00) compiled
     into the node; it acts as ppo_policy with those weights would. The
     reference node must send its horizon (RPPO1: horizon 1). -->
<launch>
  <arg name="torque_subscribers" default="1" doc="clutch_torque subscribers the first torque waits for"/>
  <node name="deployed_policy" pkg="ppo_tracking" type="deployed_policy" output="screen"
        required="true">
    <rosparam file="$(find ppo_tracking)/config/ros/controller_node.yaml" command="load"/>
    <param name="expected_subscribers" value="$(arg torque_subscribers)"/>
  </node>
</launch>
