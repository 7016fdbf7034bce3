<!-- Records every topic of the graph to one bag. -->
<launch>
  <arg name="bag" doc="bag file to write"/>
  <node name="record" pkg="rosbag" type="record" args="--all --output-name=$(arg bag)"/>
</launch>
