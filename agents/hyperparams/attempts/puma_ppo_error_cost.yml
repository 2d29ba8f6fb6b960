# A recipe that was tried; rl-zoo3 format. error_cost adds a training-only slope on the scaled
# joint errors, where the env's kernels are flat at the 0.87 rad start.

stewart_gym/Puma560Tracking-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 4e5
  policy_kwargs: "dict(net_arch=[64, 64], log_std_init=-1.5)"
  learning_rate: !!float 3e-4
  n_steps: 2048
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  normalize: "{'norm_obs': True, 'norm_reward': True}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 1.0
        leak_time: 2.0
        randomize_task: true
        error_cost: 0.08
