<!-- The diagnostic aggregator over the graph's /diagnostics
     (config/diagnostics.yaml), for `rosdiagnostic` and rqt_robot_monitor. -->
<launch>
  <node name="diagnostic_aggregator" pkg="diagnostic_aggregator" type="aggregator_node"
        output="log">
    <rosparam command="load" file="$(find ppo_tracking)/config/diagnostics.yaml"/>
  </node>
</launch>
