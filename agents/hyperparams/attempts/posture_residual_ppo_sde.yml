# A recipe that was tried and not shipped (agents/pretrain.py says what it reached); rl-zoo3 format.

stewart_gym/StewartPosture-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 3e5
  policy_kwargs: "dict(net_arch=[64, 64], log_std_init=-3.0)"
  learning_rate: !!float 3e-4
  n_steps: 2048
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  use_sde: true
  sde_sample_freq: 100
  normalize: "{'norm_obs': True, 'norm_reward': True}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'fl_lqr'
        action_scale: 0.25
        leak_time: 2.0
        randomize_task: false
        task_space: true
