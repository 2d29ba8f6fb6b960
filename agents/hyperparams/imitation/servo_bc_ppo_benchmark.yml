# The servo platform's five-seed pure agent on the benchmark protocol's training distribution:
# the one-seed recipe (servo_bc_ppo.yml) with the posture clone's wider network, 256 x 256 (the
# 64 x 64 clone of servo_ik tracked at ten times its teacher's error on drawn tasks).

stewart_gym/StewartServo-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 3e5
  policy_kwargs: "dict(net_arch=[256, 256], log_std_init=-3.0)"
  learning_rate: !!float 3e-5
  n_steps: 2048
  batch_size: 128
  n_epochs: 5
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.1
  ent_coef: 0.0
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
