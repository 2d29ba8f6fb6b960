# StewartPneumatic-v0's first linear-PPO residual on smc (not shipped: agents/pretrain.py).
stewart_gym/StewartPneumatic-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1.5e5
  policy_kwargs: "dict(net_arch=dict(pi=[], vf=[64, 64]), log_std_init=-1.0)"
  learning_rate: !!float 3e-4
  n_steps: 2000
  batch_size: 500
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'smc'
        action_scale: 0.02
        leak_time: 2.0
        randomize_task: false
