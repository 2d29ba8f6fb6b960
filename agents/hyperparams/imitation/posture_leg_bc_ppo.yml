# The force platform's pure agent on its leg sensors only (observation="leg_lengths": the six leg
# lengths and rates, seed 001's LVDT set), started by imitation of fl_lqr on the same sensors
# (fl_lqr computes the pose by forward kinematics), fine-tuned by PPO: the posture_bc_ppo.yml
# recipe with the sensor-only mode. Leg forces within a
# quarter of the range about the holding forces; PPO's clipped updates (clip 0.1) at a slow rate
# (3e-5) about the cloned mean, exploration of 0.05 of the span (log_std_init -3) and
# imitation_cost 5 toward fl_lqr in the training reward.

stewart_gym/StewartPosture-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 2e5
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
  env_kwargs:
    observation: 'leg_lengths'
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 0.25
        leak_time: 2.0
        randomize_task: true
        teacher: 'fl_lqr'
        imitation_cost: 5.0
