# Weights for the PPO policy node and how to act with them, from the
# trainer; they apply from the next episode on (ppo_policy/set_policy).
uint8[] weights              # a weights file's content (weights_file.hpp): layout, actor, log std, critic
uint64 in_process_ticket     # not 0: the weights were left in the policy's process instead (weights empty)
bool exploring               # sample u ~ pi(. | s) (training) or act with the mean (evaluation)
uint64[4] exploration_state  # Random::State of the stream exploring draws from
uint32 version               # policy updates (epochs) behind these weights
