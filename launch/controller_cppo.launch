<!-- CPPO: the PPO baseline that sees the current reference only,
     [w_out, w_in, r_k - w_in] (experiment.launch sends it N = 0).
     The layout's name comes from experiment.launch (argument), the node
     from policy.launch. -->
<launch>
  <include file="$(find ppo_tracking)/launch/policy.launch" pass_all_args="true"/>
</launch>
