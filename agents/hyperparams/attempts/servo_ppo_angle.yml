# A recipe that was tried and not shipped (agents/pretrain.py says what it reached); rl-zoo3 format.

stewart_gym/StewartServo-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1e6
  policy_kwargs: "dict(net_arch=[64, 64], log_std_init=-2.0)"
  learning_rate: !!float 3e-4
  n_steps: 2048
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  env_kwargs: "{'action_mode': 'angle'}"
  normalize: "{'norm_obs': True, 'norm_reward': True}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 0.3
        leak_time: 2.0
        randomize_task: true
