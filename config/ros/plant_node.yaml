# Private parameters of the plant node (launch/plant.launch; args override).
step_timeout: 1.0    # s without a valid torque before the lock-step plant warns
max_capacity_torque: 10000.0  # Nm: a larger T_cap is rejected (500 T_in; the paper's controllers send ~20 Nm)
