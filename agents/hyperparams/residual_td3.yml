# rl-zoo3 format: python -m rl_zoo3.train --algo td3 --env ENV_ID --gym-packages stewart_gym \
#     --conf-file agents/hyperparams/residual_td3.yml
# `stewart-gym train --algo TD3 --residual BASELINE` reads the same entries: those of the shipped
# residual_td3 agents (see agents/pretrain.py). The small exploration noise (5 % of the
# correction's span) and the critic-only warm-up keep the first episodes near the paper
# controller's precision. Posture: the correction spans a quarter of the task-space wrench unit
# (150 N, 25 N m), about what a 10 % payload error takes to hold. Servo: 1 % of the angle range
# (0.75 deg) on servo_ik's targets, and correction_cost 1 (the training reward pays mean(a^2) for
# the correction): without it the same recipe fell below servo_ik at the first actor updates and
# stayed there (docs/attempts/StewartServo-v0/residual_td3_on_servo_ik).

stewart_gym/StewartPosture-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1e5
  policy_kwargs: "dict(net_arch=[64, 64])"
  learning_rate: !!float 1e-3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 2000
  train_freq: 1
  gradient_steps: 1
  gamma: 0.98
  noise_type: 'normal'
  noise_std: 0.05
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'fl_lqr'
        action_scale: 0.25
        leak_time: 2.0
        randomize_task: false
        task_space: true

stewart_gym/StewartServo-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1e5
  policy_kwargs: "dict(net_arch=[64, 64])"
  learning_rate: !!float 1e-3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 2000
  train_freq: 1
  gradient_steps: 1
  gamma: 0.98
  noise_type: 'normal'
  noise_std: 0.05
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'servo_ik'
        action_scale: 0.01
        leak_time: 2.0
        randomize_task: false
        correction_cost: 1.0

# Pneumatic: the correction spans 5 % of the valve's range on smc's commands (smc opens the
# valves to 0.13-0.32 on the circle), correction_cost 1 as the servo residual.
stewart_gym/StewartPneumatic-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1e5
  policy_kwargs: "dict(net_arch=[64, 64])"
  learning_rate: !!float 1e-3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 2000
  train_freq: 1
  gradient_steps: 1
  gamma: 0.98
  noise_type: 'normal'
  noise_std: 0.05
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'smc'
        action_scale: 0.05
        leak_time: 2.0
        randomize_task: false
        correction_cost: 1.0

# Hydraulic: the pneumatic entry's settings (valve commands about null, the trapped oil holds
# the platform; no task space), residuals on backstepping.
stewart_gym/StewartHydraulic-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1e5
  policy_kwargs: "dict(net_arch=[64, 64])"
  learning_rate: !!float 1e-3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 2000
  train_freq: 1
  gradient_steps: 1
  gamma: 0.98
  noise_type: 'normal'
  noise_std: 0.05
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'backstepping'
        action_scale: 0.05
        leak_time: 2.0
        randomize_task: false
        correction_cost: 1.0


# Motion cueing: the pneumatic entry's settings; the action is the platform's pose in the
# workspace box (pure agents about the neutral pose, residuals on optimal_washout).
stewart_gym/StewartMotionCueing-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1e5
  policy_kwargs: "dict(net_arch=[64, 64])"
  learning_rate: !!float 1e-3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 2000
  train_freq: 1
  gradient_steps: 1
  gamma: 0.98
  noise_type: 'normal'
  noise_std: 0.05
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'optimal_washout'
        action_scale: 0.05
        leak_time: 2.0
        randomize_task: false
        correction_cost: 1.0

# Electric legs: the hydraulic entry's settings (a normalised command about the holding one), residuals on
# joint_pid, its best baseline.
stewart_gym/StewartElectric-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1e5
  policy_kwargs: "dict(net_arch=[64, 64])"
  learning_rate: !!float 1e-3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 2000
  train_freq: 1
  gradient_steps: 1
  gamma: 0.98
  noise_type: 'normal'
  noise_std: 0.05
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'joint_pid'
        action_scale: 0.05
        leak_time: 2.0
        randomize_task: false
        correction_cost: 1.0
