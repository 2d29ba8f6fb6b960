# rl-zoo3 format: python -m rl_zoo3.train --algo ppo_lstm --env ENV_ID --gym-packages stewart_gym \
#     --conf-file agents/hyperparams/residual_recurrentppo.yml
# sb3-contrib's RecurrentPPO (pip install 'stewart-gym[contrib]'). PPO with an LSTM policy (rl-zoo3's
# ppo_lstm: a shared LSTM of 64 and one layer of 64 per head, ortho_init off), for observation modes
# that lack velocities. `stewart-gym train --algo RecurrentPPO` reads the same entries (residual
# agents: the prior is a paper baseline). The learning interface and the budgets are the
# residual_ppo.yml entries'; see README "Training speed".

stewart_gym/StewartPosture-v0:
  policy: 'MlpLstmPolicy'
  n_timesteps: !!float 2e5
  policy_kwargs: "dict(net_arch=dict(pi=[64], vf=[64]), lstm_hidden_size=64, enable_critic_lstm=True, ortho_init=False, log_std_init=-1.0)"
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
        prior: 'fl_lqr'
        action_scale: 0.01
        leak_time: 2.0
        randomize_task: true

stewart_gym/StewartServo-v0:
  policy: 'MlpLstmPolicy'
  n_timesteps: !!float 2e5
  policy_kwargs: "dict(net_arch=dict(pi=[64], vf=[64]), lstm_hidden_size=64, enable_critic_lstm=True, ortho_init=False, log_std_init=-1.0)"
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
        prior: 'fl_lqr'
        action_scale: 0.02
        leak_time: 2.0
        randomize_task: true

stewart_gym/Puma560Tracking-v0:
  policy: 'MlpLstmPolicy'
  n_timesteps: !!float 2e5
  policy_kwargs: "dict(net_arch=dict(pi=[64], vf=[64]), lstm_hidden_size=64, enable_critic_lstm=True, ortho_init=False, log_std_init=-1.0)"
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
        prior: 'computed_torque'
        action_scale: 0.05
        leak_time: 2.0
        randomize_task: true

stewart_gym/StewartVibration-v0:
  policy: 'MlpLstmPolicy'
  n_timesteps: !!float 2e5
  policy_kwargs: "dict(net_arch=dict(pi=[64], vf=[64]), lstm_hidden_size=64, enable_critic_lstm=True, ortho_init=False, log_std_init=-1.0)"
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
        prior: 'iff'
        action_scale: 0.01
        leak_time: 0.16
        randomize_task: false

# Pneumatic: valve commands about null (the trapped air holds the platform); no task space.
stewart_gym/StewartPneumatic-v0:
  policy: 'MlpLstmPolicy'
  n_timesteps: !!float 2e5
  policy_kwargs: "dict(net_arch=dict(pi=[64], vf=[64]), lstm_hidden_size=64, enable_critic_lstm=True, ortho_init=False, log_std_init=-1.0)"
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
        prior: 'smc'
        action_scale: 0.05
        leak_time: 2.0
        randomize_task: false

# Hydraulic: the pneumatic entry's settings (valve commands about null, the trapped oil holds
# the platform; no task space), residuals on backstepping.
stewart_gym/StewartHydraulic-v0:
  policy: 'MlpLstmPolicy'
  n_timesteps: !!float 2e5
  policy_kwargs: "dict(net_arch=dict(pi=[64], vf=[64]), lstm_hidden_size=64, enable_critic_lstm=True, ortho_init=False, log_std_init=-1.0)"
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
        prior: 'backstepping'
        action_scale: 0.05
        leak_time: 2.0
        randomize_task: false


# Motion cueing: the pneumatic entry's settings; the action is the platform's pose in the
# workspace box (pure agents about the neutral pose, residuals on optimal_washout).
stewart_gym/StewartMotionCueing-v0:
  policy: 'MlpLstmPolicy'
  n_timesteps: !!float 2e5
  policy_kwargs: "dict(net_arch=dict(pi=[64], vf=[64]), lstm_hidden_size=64, enable_critic_lstm=True, ortho_init=False, log_std_init=-1.0)"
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
        prior: 'optimal_washout'
        action_scale: 0.05
        leak_time: 2.0
        randomize_task: false

# Electric legs: the hydraulic entry's settings (a normalised command about the holding one), residuals on
# joint_pid, its best baseline.
stewart_gym/StewartElectric-v0:
  policy: 'MlpLstmPolicy'
  n_timesteps: !!float 2e5
  policy_kwargs: "dict(net_arch=dict(pi=[64], vf=[64]), lstm_hidden_size=64, enable_critic_lstm=True, ortho_init=False, log_std_init=-1.0)"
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
        prior: 'joint_pid'
        action_scale: 0.01
        leak_time: 2.0
        randomize_task: false
