<!-- RPPO-N: the PPO policy on the residual argument
     [w_out, r_k - w_in, ..., r_k+N - w_in].
     The layout's name comes from experiment.launch (argument), the node
     from policy.launch. -->
<launch>
  <include file="$(find ppo_tracking)/launch/policy.launch" pass_all_args="true"/>
</launch>
