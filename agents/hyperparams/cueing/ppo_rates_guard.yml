# The pure motion-cueing agent on Scheidel et al.'s action (IEEE T-VT 2024: the rates of change of
# the platform command, action="rates"), PPO from scratch, with the env's stroke guard (the
# command stops short of the stroke ends) and the 1 rad/s leak to neutral
# (rates_return_bandwidth): no episode can end at a stroke limit, so exploration can be wide,
# 0.18 of the span (log_std_init -1 at half the rates' span), where ppo_rates (0.068, before the
# guard) learned to keep still. Four episodes a rollout (n_steps 8000) against the spread of the
# maneuvers' returns; gamma 0.99 (a 1 s horizon).
stewart_gym/StewartMotionCueing-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 8e5
  policy_kwargs: "dict(net_arch=[64, 64], log_std_init=-1.0)"
  learning_rate: !!float 3e-4
  n_steps: 8000
  batch_size: 400
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  normalize: "{'norm_obs': True, 'norm_reward': True}"
  env_kwargs:
    action: 'rates'
    rates_return_bandwidth: 1.0
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 0.5
        leak_time: 2.0
        randomize_task: true
