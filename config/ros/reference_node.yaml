# Private parameters of the reference node (launch/reference.launch).
expected_subscribers: 2 # subscribers of reference_horizon: the controller and the driver
