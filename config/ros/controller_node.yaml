# Private parameters shared by the controller nodes (launch/controller_*.launch).
input_timeout: 1.0   # s an input waits for its partner (speeds or horizon) before it is dropped
peer_timeout: 30.0   # s the first torque waits for the plant to subscribe
# Physical range of the inputs a controller acts on: a non-finite value or one
# outside the range is rejected (counted as `non-finite input` or `input out
# of range` in ~get_statistics) and never reaches the controller. The paper's
# speeds are about 209 rad/s (2000 rpm) and its torques about 20 Nm; the
# bounds lie far beyond anything the plant reaches with T_cap <= the plant's
# max_capacity_torque.
max_speed: 10000.0   # rad/s: |w_in|, |w_out| and every reference value
max_torque: 10000.0  # Nm: |lagged_torque| (the plant's max_capacity_torque)
