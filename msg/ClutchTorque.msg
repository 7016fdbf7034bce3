# A controller's input for step k: the requested clutch capacity torque.
std_msgs/Header header  # stamp copied from the ShaftSpeeds it answers
uint32 episode
uint32 step             # k: the plant applies it to step k only
float64 capacity_torque # T_cap, Nm; finite and >= 0, or the plant rejects it
bool exploring          # true when a stochastic policy sampled the action
float64 sampled_action  # the actor's sample u (may be < 0); T_cap for deterministic controllers
float64 log_probability # log pi(u | s) of the sample; 0 for deterministic controllers
uint32 policy_version   # number of policy updates behind the action; 0 for PI and oracle
string controller       # controller name: PI, oracle1, ...
