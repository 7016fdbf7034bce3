<!-- The model-based preview oracle: knows the plant, sees N future reference values. -->
<launch>
  <arg name="experiment" doc="smooth | discontinuities | offsets (config/experiments/)"/>
  <arg name="horizon" doc="N future reference values the oracle plans over"/>
  <arg name="torque_subscribers" default="1" doc="clutch_torque subscribers the first torque waits for"/>

  <node name="oracle" pkg="ppo_tracking" type="oracle" output="screen" required="true">
    <rosparam file="$(find ppo_tracking)/config/ros/controller_node.yaml" command="load"/>
    <param name="experiment" value="$(arg experiment)"/>
    <param name="horizon" value="$(arg horizon)"/>
    <param name="expected_subscribers" value="$(arg torque_subscribers)"/>
  </node>
</launch>
