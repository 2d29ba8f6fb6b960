# The pneumatic platform's pure agent started by imitation, fine-tuned by PPO (agents/imitation.py):
# `stewart-gym train StewartPneumatic-v0 --algo PPO --imitate smc ...`. Valve commands within
# 0.4 of the range about null (smc opens the valves to 0.13-0.32 on the circle); the posture
# recipe otherwise: PPO's clipped updates (clip 0.1) at a slow rate (3e-5) about the cloned
# mean, exploration of 0.05 of the span (log_std_init -3) and imitation_cost 5 toward smc.

stewart_gym/StewartPneumatic-v0:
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
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 0.4
        leak_time: 2.0
        randomize_task: true
        teacher: 'smc'
        imitation_cost: 5.0
