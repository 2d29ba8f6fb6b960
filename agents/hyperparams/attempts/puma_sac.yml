# A recipe that was tried and not shipped (agents/pretrain.py says what it reached); rl-zoo3 format.

stewart_gym/Puma560Tracking-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1e5
  policy_kwargs: "dict(net_arch=[64, 64], log_std_init=-1.5)"
  learning_rate: !!float 7.3e-4
  buffer_size: 200000
  batch_size: 256
  learning_starts: 20000
  train_freq: 2
  gradient_steps: 1
  gamma: 0.98
  tau: 0.02
  ent_coef: 'auto_0.05'
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 0.5
        leak_time: 2.0
        randomize_task: true
