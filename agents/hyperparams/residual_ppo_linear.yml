# The isolator's residual on iff (agents/pretrain.py: StewartVibration-v0/residual_ppo): PPO with a
# linear policy on the learning features (no hidden layer; the value function keeps [64, 64]),
# trained on `uncertainty` with the reward's angular term weighted 0 (reward_weights, training and
# selection only), so that it learns on the linear payload acceleration the table scores. Fourteen
# SAC/TD3/PPO residuals with hidden layers, on the full reward or on the linear one, fell below iff
# (agents/pretrain.py has each).

stewart_gym/StewartVibration-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1.5e5
  policy_kwargs: "dict(net_arch=dict(pi=[], vf=[64, 64]), log_std_init=-1.0)"
  learning_rate: !!float 3e-4
  n_steps: 2000
  batch_size: 500
  n_epochs: 10
  gamma: 0.9
  gae_lambda: 0.9
  clip_range: 0.2
  ent_coef: 0.0
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'iff'
        action_scale: 0.01
        leak_time: 0.16
        randomize_task: false
        reward_weights: {reward_angular: 0.0}

# Pneumatic (agents/pretrain.py: StewartPneumatic-v0/residual_ppo): the isolator's linear PPO on
# smc, trained on `uncertainty`, where smc's model error leaves a steady offset that the error
# integrals can learn to cancel. The correction spans the whole valve range: smc's stiff
# sliding loop (60 rad/s inside its layer) moves its steady error by only about 12 mm per unit
# valve command, so spans of 2 % and 30 % could not move the offset
# (docs/attempts/StewartPneumatic-v0/residual_ppo_2pc, _30pc); exploration 0.05 of the span.
stewart_gym/StewartPneumatic-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1.5e5
  policy_kwargs: "dict(net_arch=dict(pi=[], vf=[64, 64]), log_std_init=-3.0)"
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
        action_scale: 1.0
        leak_time: 2.0
        randomize_task: false

# Hydraulic: the pneumatic entry's settings (valve commands about null, the trapped oil holds
# the platform; no task space), residuals on backstepping.
stewart_gym/StewartHydraulic-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1.5e5
  policy_kwargs: "dict(net_arch=dict(pi=[], vf=[64, 64]), log_std_init=-3.0)"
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
        prior: 'backstepping'
        action_scale: 1.0
        leak_time: 2.0
        randomize_task: false


# Motion cueing: the pneumatic entry's settings; the action is the platform's pose in the
# workspace box (pure agents about the neutral pose, residuals on optimal_washout).
stewart_gym/StewartMotionCueing-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1.5e5
  policy_kwargs: "dict(net_arch=dict(pi=[], vf=[64, 64]), log_std_init=-3.0)"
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
        prior: 'optimal_washout'
        action_scale: 1.0
        leak_time: 2.0
        randomize_task: false

# Electric legs: the hydraulic entry's settings (a normalised command about the holding one), residuals on
# joint_pid, its best baseline.
stewart_gym/StewartElectric-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1.5e5
  policy_kwargs: "dict(net_arch=dict(pi=[], vf=[64, 64]), log_std_init=-3.0)"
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
        prior: 'joint_pid'
        action_scale: 1.0
        leak_time: 2.0
        randomize_task: false
