# rl-zoo3 format: python -m rl_zoo3.train --algo crossq --env ENV_ID --gym-packages stewart_gym \
#     --conf-file agents/hyperparams/crossq.yml
# sb3-contrib's CrossQ (pip install 'stewart-gym[contrib]'). SAC without target networks, batch
# renormalisation in the critic (rl-zoo3: learning rate 1e-3, policy_delay 3, a critic wider than the
# actor; 256 here, not the zoo's 1024-2048, for one core). `stewart-gym train --algo CrossQ` reads the
# same entries (pure-RL agents: the prior is the holding effort). The learning interface and the
# budgets are the sac.yml entries'; see README "Training speed".

stewart_gym/StewartPosture-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 6e4
  policy_kwargs: "dict(net_arch=dict(pi=[64, 64], qf=[256, 256]), log_std_init=-2)"
  learning_rate: !!float 1e-3
  policy_delay: 3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 256
  train_freq: 2
  gradient_steps: 1
  gamma: 0.98
  ent_coef: 'auto_0.05'
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 1.0
        leak_time: 2.0
        randomize_task: true
        task_space: true

stewart_gym/StewartServo-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 6e4
  policy_kwargs: "dict(net_arch=dict(pi=[64, 64], qf=[256, 256]), log_std_init=-2)"
  learning_rate: !!float 1e-3
  policy_delay: 3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 256
  train_freq: 2
  gradient_steps: 1
  gamma: 0.98
  ent_coef: 'auto_0.05'
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 1.0
        leak_time: 2.0
        randomize_task: true
        task_space: true

stewart_gym/Puma560Tracking-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 6e4
  policy_kwargs: "dict(net_arch=dict(pi=[64, 64], qf=[256, 256]), log_std_init=-2)"
  learning_rate: !!float 1e-3
  policy_delay: 3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 256
  train_freq: 2
  gradient_steps: 1
  gamma: 0.98
  ent_coef: 'auto_0.05'
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 0.3
        leak_time: 2.0
        randomize_task: true

stewart_gym/StewartVibration-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 6e4
  policy_kwargs: "dict(net_arch=dict(pi=[64, 64], qf=[256, 256]), log_std_init=-2)"
  learning_rate: !!float 1e-3
  policy_delay: 3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 256
  train_freq: 2
  gradient_steps: 1
  gamma: 0.98
  ent_coef: 'auto_0.05'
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
  n_timesteps: !!float 6e4
  policy_kwargs: "dict(net_arch=dict(pi=[64, 64], qf=[256, 256]), log_std_init=-2)"
  learning_rate: !!float 1e-3
  policy_delay: 3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 256
  train_freq: 2
  gradient_steps: 1
  gamma: 0.98
  ent_coef: 'auto_0.05'
  normalize: "{'norm_obs': True, 'norm_reward': False}"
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
  n_timesteps: !!float 6e4
  policy_kwargs: "dict(net_arch=dict(pi=[64, 64], qf=[256, 256]), log_std_init=-2)"
  learning_rate: !!float 1e-3
  policy_delay: 3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 256
  train_freq: 2
  gradient_steps: 1
  gamma: 0.98
  ent_coef: 'auto_0.05'
  normalize: "{'norm_obs': True, 'norm_reward': False}"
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
  n_timesteps: !!float 6e4
  policy_kwargs: "dict(net_arch=dict(pi=[64, 64], qf=[256, 256]), log_std_init=-2)"
  learning_rate: !!float 1e-3
  policy_delay: 3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 256
  train_freq: 2
  gradient_steps: 1
  gamma: 0.98
  ent_coef: 'auto_0.05'
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 0.5
        leak_time: 2.0
        randomize_task: true

# Electric legs: the hydraulic entry's settings (a normalised command about the holding one).
stewart_gym/StewartElectric-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 6e4
  policy_kwargs: "dict(net_arch=dict(pi=[64, 64], qf=[256, 256]), log_std_init=-2)"
  learning_rate: !!float 1e-3
  policy_delay: 3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 256
  train_freq: 2
  gradient_steps: 1
  gamma: 0.98
  ent_coef: 'auto_0.05'
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 0.3
        leak_time: 2.0
        randomize_task: true
