# The PUMA 560's residual agent: a correction on pd_gravity (PD plus gravity compensation, no
# inertia or friction model), started by cloning computed_torque's difference from pd_gravity
# (agents/imitation.py), then PPO: `stewart-gym train Puma560Tracking-v0 --algo PPO --residual
# pd_gravity --imitate computed_torque --protocol benchmark ...`.
# Why this form: every residual on computed_torque lost its nominal tracking (2-3 mrad) to the
# policy's own drift, and every pure network fell (agents/pretrain.py); pd_gravity lags the drawn
# trajectories by about 180 mrad for want of the feed-forward M(q) q̈_d + C(q, q̇) q̇ and the
# friction, and PPO alone on it gained 1 of the evaluation's 678 in 30k steps. Under a cloned
# correction pd_gravity's feedback keeps the arm, so the clone's error is corrected, not
# integrated. Half the torque range about pd_gravity's torque (the feed-forward reaches 30 N m on
# the drawn sines); PPO's clipped updates (clip 0.1) at a slow rate (3e-5) about the cloned mean,
# exploration of 0.05 of the span (log_std_init -3) and imitation_cost 5 toward computed_torque.

stewart_gym/Puma560Tracking-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1e5
  policy_kwargs: "dict(net_arch=[256, 256], log_std_init=-3.0)"
  learning_rate: !!float 3e-5
  n_steps: 2048
  batch_size: 128
  n_epochs: 5
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.1
  ent_coef: 0.0
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'pd_gravity'
        action_scale: 0.5
        leak_time: 2.0
        randomize_task: true
        teacher: 'computed_torque'
        imitation_cost: 5.0
