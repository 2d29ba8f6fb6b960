# The servo residual of the benchmark protocol (agents/pretrain.py: StewartServo-v0/residual_ppo,
# not shipped): residual_ppo.yml's servo entry on servo_ik, a 1 % span.
stewart_gym/StewartServo-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 6e4
  policy_kwargs: "dict(net_arch=[64, 64], log_std_init=-1.0)"
  learning_rate: !!float 3e-4
  n_steps: 1024
  batch_size: 64
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.2
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'servo_ik'
        action_scale: 0.01
        leak_time: 2.0
        randomize_task: true
