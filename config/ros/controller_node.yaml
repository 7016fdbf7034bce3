# Private parameters shared by the controller nodes (launch/controller_*.launch).
input_timeout: 1.0   # s an input waits for its partner (speeds or horizon) before it is dropped
peer_timeout: 30.0   # s the first torque waits for the plant to subscribe
