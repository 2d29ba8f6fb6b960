# A recipe that was tried; rl-zoo3 format. The PUMA 560's pure agent cloned from computed_torque
# (--imitate computed_torque --imitation-steps 30000), then TD3 at 1e-4, no imitation cost.

stewart_gym/Puma560Tracking-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1e5
  policy_kwargs: "dict(net_arch=[256, 256])"
  learning_rate: !!float 1e-4
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  train_freq: 1
  gradient_steps: 1
  gamma: 0.98
  noise_type: 'normal'
  noise_std: 0.02
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 0.5
        leak_time: 2.0
        randomize_task: true
