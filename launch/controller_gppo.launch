<!-- GPPO-N: the PPO policy on the global argument
     [w_out, w_in, r_k, ..., r_k+N], centred by the operating point.
     The layout's name comes from experiment.launch (argument), the node
     from policy.launch. -->
<launch>
  <include file="$(find ppo_tracking)/launch/policy.launch" pass_all_args="true"/>
</launch>
