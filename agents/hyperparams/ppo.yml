# rl-zoo3 format: python -m rl_zoo3.train --algo ppo --env ENV_ID --gym-packages stewart_gym \
#     --conf-file agents/hyperparams/ppo.yml
# `stewart-gym train` reads the same entries (pure-RL agents: the prior is the holding effort). Budgets measured on one core of the 2-core
# dev machine; see README "Training budgets".

stewart_gym/StewartPosture-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1e6
  policy_kwargs: "dict(net_arch=[64, 64], log_std_init=-2.0)"
  learning_rate: !!float 3e-4
  n_steps: 2048
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  normalize: "{'norm_obs': True, 'norm_reward': True}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 1.0
        leak_time: 2.0
        randomize_task: true
        task_space: true

stewart_gym/StewartServo-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1e6
  policy_kwargs: "dict(net_arch=[64, 64], log_std_init=-2.0)"
  learning_rate: !!float 3e-4
  n_steps: 2048
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  normalize: "{'norm_obs': True, 'norm_reward': True}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 1.0
        leak_time: 2.0
        randomize_task: true
        task_space: true

stewart_gym/Puma560Tracking-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 3e5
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
        prior: 'hold'
        action_scale: 0.3
        leak_time: 2.0
        randomize_task: true

stewart_gym/StewartVibration-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 3e5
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
        prior: 'hold'
        action_scale: 0.05
        leak_time: 0.16
        randomize_task: false

# Pneumatic: valve commands about null (the trapped air holds the platform); no task space.
stewart_gym/StewartPneumatic-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1e6
  policy_kwargs: "dict(net_arch=[64, 64], log_std_init=-2.0)"
  learning_rate: !!float 3e-4
  n_steps: 2048
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  normalize: "{'norm_obs': True, 'norm_reward': True}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 0.3
        leak_time: 2.0
        randomize_task: true

# Hydraulic: the pneumatic entry's settings (valve commands about null, the trapped oil holds
# the platform; no task space), residuals on backstepping.
stewart_gym/StewartHydraulic-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1e6
  policy_kwargs: "dict(net_arch=[64, 64], log_std_init=-2.0)"
  learning_rate: !!float 3e-4
  n_steps: 2048
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  normalize: "{'norm_obs': True, 'norm_reward': True}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 0.3
        leak_time: 2.0
        randomize_task: true


# Motion cueing: the pneumatic entry's settings; the action is the platform's pose in the
# workspace box (pure agents about the neutral pose, residuals on optimal_washout).
stewart_gym/StewartMotionCueing-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1e6
  policy_kwargs: "dict(net_arch=[64, 64], log_std_init=-2.0)"
  learning_rate: !!float 3e-4
  n_steps: 2048
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  normalize: "{'norm_obs': True, 'norm_reward': True}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 0.5
        leak_time: 2.0
        randomize_task: true

# Electric legs: the hydraulic entry's settings (a normalised command about the holding one).
stewart_gym/StewartElectric-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1e6
  policy_kwargs: "dict(net_arch=[64, 64], log_std_init=-2.0)"
  learning_rate: !!float 3e-4
  n_steps: 2048
  batch_size: 256
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  normalize: "{'norm_obs': True, 'norm_reward': True}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 0.3
        leak_time: 2.0
        randomize_task: true
