# Private parameters of the reference node (launch/reference.launch).
peer_timeout: 30.0      # s a reset waits for the horizon subscribers and the plant
expected_subscribers: 2 # subscribers of reference_horizon: the controller and the driver
