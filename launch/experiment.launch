<!-- Controller-in-the-loop simulation of one experiment:
       roslaunch ppo_tracking experiment.launch controller:=pi
     plant + reference + controller_<controller>.launch + mode_<mode>.launch.
     A new controller (cppo, gppo, rppo) plugs in as launch/controller_<name>.launch,
     a new mode (train) as launch/mode_<name>.launch. -->
<launch>
  <arg name="experiment" default="smooth" doc="smooth | discontinuities | offsets"/>
  <arg name="controller" default="pi" doc="pi | oracle"/>
  <arg name="horizon" default="1" doc="N future reference values of the oracle (PI sees none)"/>
  <arg name="mode" default="evaluate" doc="evaluate"/>
  <arg name="realtime" default="false" doc="plant on a 100 Hz wall timer instead of lock-step"/>
  <arg name="reference_set" default="test" doc="training | evaluation | test"/>
  <arg name="first_reference" default="0" doc="index of the first reference (its seed is the set's)"/>
  <arg name="episodes" default="100" doc="how many references of the set to play"/>
  <arg name="record" default="false" doc="rosbag record -a to bag"/>
  <arg name="gains_file" default="$(find ppo_tracking)/results/pi_gains/$(arg experiment).yaml"
       doc="PI gains of fit_pi_gains (controller:=pi)"/>
  <arg name="fit_if_missing" default="true" doc="fit the PI gains when gains_file is missing"/>
  <arg name="results" default="$(find ppo_tracking)/results/$(arg experiment)"/>
  <arg name="output" default="$(arg results)/ros_$(arg controller).json" doc="results JSON"/>
  <arg name="bag" default="$(arg results)/ros_$(arg controller).bag"/>

  <!-- Controllers without preview see r_k only. -->
  <arg name="reference_horizon" value="$(eval 0 if arg('controller') in ['pi', 'cppo'] else arg('horizon'))"/>
  <!-- Peers each lock-step publisher waits for: the reference node, the
       controller and the driver on shaft_speeds, the plant and the driver on
       clutch_torque, and the recorder on both. -->
  <arg name="speed_subscribers" value="$(eval 4 if arg('record') else 3)"/>
  <arg name="torque_subscribers" value="$(eval 3 if arg('record') else 2)"/>

  <param name="use_sim_time" value="$(eval not arg('realtime'))"/>

  <include file="$(find ppo_tracking)/launch/plant.launch">
    <arg name="experiment" value="$(arg experiment)"/>
    <arg name="realtime" value="$(arg realtime)"/>
    <arg name="expected_subscribers" value="$(arg speed_subscribers)"/>
  </include>
  <include file="$(find ppo_tracking)/launch/reference.launch">
    <arg name="experiment" value="$(arg experiment)"/>
    <arg name="horizon" value="$(arg reference_horizon)"/>
  </include>
  <include file="$(find ppo_tracking)/launch/controller_$(arg controller).launch" pass_all_args="true"/>
  <include file="$(find ppo_tracking)/launch/mode_$(arg mode).launch" pass_all_args="true"/>
  <include if="$(arg record)" file="$(find ppo_tracking)/launch/record.launch">
    <arg name="bag" value="$(arg bag)"/>
  </include>
</launch>
