# A recipe that was tried; rl-zoo3 format. The isolator residual on pid_force (more room above it than above iff), correction_cost 1.

stewart_gym/StewartVibration-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1e5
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
        prior: 'pid_force'
        action_scale: 0.01
        leak_time: 0.16
        randomize_task: false
        correction_cost: 1.0
