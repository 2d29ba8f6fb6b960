# mytoy's own training entries (rl-zoo3 format), passed with `stewart-gym train --hyperparams`.
mytoy/StewartLagLeg-v0:
  policy: 'MlpPolicy'
  n_steps: 128
  batch_size: 64
  n_epochs: 1
  policy_kwargs: "dict(net_arch=[16, 16])"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'leg_pd'
        action_scale: 0.02
