# StewartPneumatic-v0's second linear-PPO residual on smc, 30 % span (not shipped: agents/pretrain.py;
# it was agents/pretrain.py: StewartPneumatic-v0/residual_ppo): the isolator's linear PPO on
# smc, trained on `uncertainty`, where smc's model error leaves a steady offset that the error
# integrals can learn to cancel. The correction spans 30 % of the valve range: smc's stiff
# sliding loop (60 rad/s inside its layer) moves its steady error by only about 12 mm per unit
# valve command, so the 2 % span first tried could not move the offset
# (docs/attempts/StewartPneumatic-v0/residual_ppo_2pc); exploration 0.05 of the span.
stewart_gym/StewartPneumatic-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1.5e5
  policy_kwargs: "dict(net_arch=dict(pi=[], vf=[64, 64]), log_std_init=-3.0)"
  learning_rate: !!float 3e-4
  n_steps: 2000
  batch_size: 500
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.0
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'smc'
        action_scale: 0.3
        leak_time: 2.0
        randomize_task: false
