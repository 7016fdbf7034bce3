# Private parameters of the episode driver (launch/mode_evaluate.launch).
start_timeout: 60.0    # s to wait for the reset services (the PI node may be fitting its gains)
episode_timeout: 10.0  # s an episode may take from its reset to its last step
