# The servo platform's pure agent started by imitation (agents/imitation.py): `stewart-gym train
# StewartServo-v0 --algo TD3 --imitate servo_ik ...` (agents/pretrain.py has the full command). A
# slow actor (1e-4) and exploration of 0.11 degrees (0.005 of the 22.5 degree span), so that RL
# fine-tunes the cloned behaviour instead of shaking it off. imitation_cost 20 toward the teacher in
# the training reward (a degree away from servo_ik's angle targets costs 0.04 a step), which holds
# the cloned actor near the teacher until the task's reward pays for moving away.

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
