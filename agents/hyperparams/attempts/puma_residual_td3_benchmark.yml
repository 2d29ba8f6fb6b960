# The PUMA residual on computed_torque, trained on the benchmark protocol's training distribution
# (the four scenarios mixed, tasks drawn): the residual_td3 settings of the servo and pneumatic
# entries (exploration 5 % of the span, correction_cost 1), the correction 5 % of each joint's
# torque limit, about what the 20 % payload error of the uncertainty scenario takes to hold.
stewart_gym/Puma560Tracking-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 6e4
  policy_kwargs: "dict(net_arch=[64, 64])"
  learning_rate: !!float 1e-3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 2000
  train_freq: 1
  gradient_steps: 1
  gamma: 0.98
  noise_type: 'normal'
  noise_std: 0.05
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'computed_torque'
        action_scale: 0.05
        leak_time: 2.0
        randomize_task: false
        correction_cost: 1.0
