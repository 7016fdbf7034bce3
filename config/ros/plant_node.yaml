# Private parameters of the plant node (launch/plant.launch; args override).
peer_timeout: 30.0   # s a reset waits for the speeds subscribers and a torque publisher
step_timeout: 1.0    # s without a valid torque before the lock-step plant warns
