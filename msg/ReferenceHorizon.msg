# The reference values a controller sees at step k: r_k .. r_k+N (values
# past the episode's end repeat the last value). Published by the reference
# node for each ShaftSpeeds of the plant, with the same episode and step.
std_msgs/Header header  # stamp copied from the ShaftSpeeds it answers
uint32 episode
uint32 step             # k
float64[] values        # N + 1 values, r_k first, rad/s
string reference_class  # smooth | offsets | discontinuities | csv
