# Tried: PPO alone as a correction on pd_gravity (a quarter of the torque range about its torque),
# on the benchmark protocol's training distribution. It gained 1 of the evaluation's 678 in 30k
# steps; the shipped residual starts from computed_torque's difference instead
# (agents/hyperparams/puma/residual_ppo_pd_gravity.yml).

stewart_gym/Puma560Tracking-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 2e5
  policy_kwargs: "dict(net_arch=[128, 128], log_std_init=-1.0)"
  learning_rate: !!float 3e-4
  n_steps: 1024
  batch_size: 128
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.2
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'pd_gravity'
        action_scale: 0.25
        leak_time: 2.0
        randomize_task: true
