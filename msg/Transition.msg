# One step of experience for the trainer, published by the PPO policy node
# once the state that step k led to has arrived (the ShaftSpeeds and the
# ReferenceHorizon of step k + 1, the episode's final state included). The
# reward r_k is the trainer's, from those two messages (trackingReward).
std_msgs/Header header       # stamp copied from the ShaftSpeeds of step k + 1
uint32 episode
uint32 step                  # k
float32[] argument           # s_k: the policy's argument (ArgumentLayout) at step k
float32 action               # u_k as drawn (the mean when not exploring); T_cap = max(0, u_k)
float32 log_probability      # log pi(u_k | s_k)
float32[] next_argument      # s_k+1
bool episode_end             # s_k+1 is the episode's final state
bool exploring               # u_k was sampled
uint32 policy_version        # of the weights that acted
uint64[4] exploration_state  # Random::State of the policy's stream after drawing u_k
