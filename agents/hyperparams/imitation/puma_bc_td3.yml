# The PUMA 560's pure agent started by imitation (agents/imitation.py): `stewart-gym train
# Puma560Tracking-v0 --algo TD3 --imitate computed_torque ...` (agents/pretrain.py has the full
# command). The `td3` recipe's interface (half the torque range about g(q)), a slow actor (1e-4) and
# exploration of 0.02 of that span. imitation_cost 5 toward the teacher in the training reward (5 %
# of the torque range away from computed_torque costs 0.05 a step), which holds the cloned actor
# near the teacher until the task's reward pays for moving away.

stewart_gym/Puma560Tracking-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1e5
  policy_kwargs: "dict(net_arch=[256, 256])"
  learning_rate: !!float 1e-4
  buffer_size: 300000
  batch_size: 256
  learning_starts: 1000
  train_freq: 1
  gradient_steps: 1
  gamma: 0.98
  noise_type: 'normal'
  noise_std: 0.02
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 0.5
        leak_time: 2.0
        randomize_task: true
        teacher: 'computed_torque'
        imitation_cost: 5.0
