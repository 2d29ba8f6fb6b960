# The pure motion-cueing agent, after Scheidel et al. (IEEE T-VT 2024): PPO acting on the rates of
# change of the platform command (action="rates": the jerk of the commanded translation and the
# angular acceleration of the commanded rotation), trained from scratch on every maneuver of the
# registry (one an episode, the random drive seeded) on the env's reward: the noticed specific-force
# and angular-velocity errors, workspace use and command rate, termination at the stroke limits.
# The integrators leak back to neutral at 1 rad/s (rates_return_bandwidth, the classical washout's
# return stage): on pure integrators white exploration noise drifts the command as t^2.5 and every
# evaluation episode of a first run ended at a stroke limit through 60k steps; with the leak, random
# actions of 0.37 of the span live the whole 20 s. gamma 0.99: a 1 s horizon.
# Half the rates' span (jerk to 5 m/s³, angular acceleration to 0.5 rad/s²), exploration 0.068 of the whole span.
stewart_gym/StewartMotionCueing-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 7e5
  policy_kwargs: "dict(net_arch=[64, 64], log_std_init=-2.0)"
  learning_rate: !!float 3e-4
  n_steps: 4000
  batch_size: 200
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
