<!-- The reference node: r_k .. r_k+N for every plant step. -->
<launch>
  <arg name="experiment" doc="smooth | discontinuities | offsets (config/experiments/)"/>
  <arg name="horizon" doc="N: the controller sees r_k .. r_k+N (0 for PI)"/>

  <node name="reference" pkg="ppo_tracking" type="reference" output="screen" required="true">
    <rosparam file="$(find ppo_tracking)/config/ros/reference_node.yaml" command="load"/>
    <param name="experiment" value="$(arg experiment)"/>
    <param name="horizon" value="$(arg horizon)"/>
  </node>
</launch>
