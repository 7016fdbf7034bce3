# Private parameters of the trainer (launch/mode_train.launch).
start_timeout: 60.0    # s to wait for the reset and set_policy services
episode_timeout: 10.0  # s an episode may take from its reset to its last transition
