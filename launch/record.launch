<!-- Records every topic of the graph to one bag (its folder is created first). -->
<launch>
  <arg name="bag" doc="bag file to write"/>
  <node name="record" pkg="ppo_tracking" type="record_bag" args="--all --output-name=$(arg bag)"/>
</launch>
