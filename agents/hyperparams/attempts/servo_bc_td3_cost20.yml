# A recipe that was tried; rl-zoo3 format. As servo_bc_td3.yml, with imitation_cost 20 toward
# servo_ik in the training reward.

stewart_gym/StewartServo-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1e5
  policy_kwargs: "dict(net_arch=[64, 64])"
  learning_rate: !!float 1e-4
  buffer_size: 200000
  batch_size: 256
  learning_starts: 1000
  train_freq: 1
  gradient_steps: 1
  gamma: 0.98
  noise_type: 'normal'
  noise_std: 0.005
  env_kwargs: "{'action_mode': 'angle'}"
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 0.3
        leak_time: 2.0
        randomize_task: true
        teacher: 'servo_ik'
        imitation_cost: 20.0
