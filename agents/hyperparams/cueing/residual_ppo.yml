# The motion-cueing agent: PPO correcting optimal_washout's pose command by up to ±10 % of the
# workspace box per axis, trained on every maneuver of the registry (one an episode, the random
# drive seeded), on the noticed sensation error of the env's reward. Exploration 0.05 of the span
# (log_std_init -3), gamma 0.98 (a 0.5 s horizon: the otolith's fast dynamics).
stewart_gym/StewartMotionCueing-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 5e5
  policy_kwargs: "dict(net_arch=[64, 64], log_std_init=-3.0)"
  learning_rate: !!float 3e-4
  n_steps: 2000
  batch_size: 100
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'optimal_washout'
        action_scale: 0.1
        leak_time: 2.0
        randomize_task: true
