# A recipe that was tried; rl-zoo3 format. The td3 recipe at full torque scale (u = ±1 about g(q)).

stewart_gym/Puma560Tracking-v0:
  # pure TD3 at full torque scale with the error_cost slope (an attempt; agents/pretrain.py)
  policy: 'MlpPolicy'
  n_timesteps: !!float 2e5
  policy_kwargs: "dict(net_arch=[64, 64])"
  learning_rate: !!float 3e-4
  buffer_size: 300000
  batch_size: 256
  learning_starts: 2000
  train_freq: 1
  gradient_steps: 1
  gamma: 0.98
  noise_type: 'normal'
  noise_std: 0.1
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 1.0
        leak_time: 2.0
        randomize_task: true
        error_cost: 0.08

