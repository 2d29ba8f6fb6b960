# The force platform's residual agent on its leg sensors only (observation="leg_lengths"): PPO
# correcting smc_observer (seed 001 §3, the sliding mode on the §3.1 observer's states) by up to
# ±5 % of the force range per leg (200 N), trained on the four scenarios mixed. smc_observer's
# weak case is `disturbance`: its observer has no disturbance model, so a load biases the
# estimate (10.7 mm RMSE against fl_lqr's 3.11 mm); the learner sees the leg lengths and rates,
# their errors against the reference and their integrals.
stewart_gym/StewartPosture-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 4e5
  policy_kwargs: "dict(net_arch=[64, 64], log_std_init=-1.0)"
  learning_rate: !!float 3e-4
  n_steps: 1024
  batch_size: 64
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.2
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_kwargs:
    observation: 'leg_lengths'
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'smc_observer'
        action_scale: 0.05
        leak_time: 2.0
        randomize_task: false
