# A recipe that was tried; rl-zoo3 format. Angle mode with wide exploration noise (0.3 of the
# span), so that the critic sees the actions the actor will try; error_cost 0.08.

stewart_gym/StewartServo-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1e5
  policy_kwargs: "dict(net_arch=[64, 64])"
  learning_rate: !!float 3e-4
  buffer_size: 200000
  batch_size: 256
  learning_starts: 2000
  train_freq: 1
  gradient_steps: 1
  gamma: 0.98
  noise_type: 'normal'
  noise_std: 0.3
  env_kwargs: "{'action_mode': 'angle'}"
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 0.3
        leak_time: 2.0
        randomize_task: true
        error_cost: 0.08
