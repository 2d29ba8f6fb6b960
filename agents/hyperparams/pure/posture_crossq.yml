# The shipped pure CrossQ agent of the posture platform (agents/pretrain.py: its recipe and budget); rl-zoo3 format.
# CrossQ (sb3-contrib) for pure RL on the posture platform, the pure ppo agent's interface (a
# platform wrench of +-600 N, +-100 N m about the holding forces), CrossQ's own update ratio of one
# gradient step per env step and its zoo learning rate, within 25 minutes of one core.

stewart_gym/StewartPosture-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 2e5
  policy_kwargs: "dict(net_arch=dict(pi=[64, 64], qf=[256, 256]), log_std_init=-2)"
  learning_rate: !!float 1e-3
  policy_delay: 3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 5000
  train_freq: 1
  gradient_steps: 1
  gamma: 0.99
  ent_coef: 'auto_0.05'
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 1.0
        leak_time: 2.0
        randomize_task: true
        task_space: true
