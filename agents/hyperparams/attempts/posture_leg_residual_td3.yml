# The output-feedback residual: StewartPosture-v0 with observation="leg_lengths" (the six LVDT
# leg lengths and rates only, seed 001's sensor set), a bounded correction to joint_pid, the
# conventional controller on the same sensors. rl-zoo3 format, read by
# `python -m agents.pretrain StewartPosture-v0/leg_residual_td3` (not shipped: see its recipe).
# The correction spans 5 % of the leg-force range (200 N per leg), about twice what a 10 % payload
# error takes to hold; the learner sees the leg-length errors against the reference's inverse
# kinematics and their leaky integrals (stewart_gym.tasks.pose_learning). Trained on uncertainty
# (a first run on nominal, disturbance and uncertainty mixed with randomized tasks stayed at
# joint_pid's return minus 1 %).

stewart_gym/StewartPosture-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1.5e5
  policy_kwargs: "dict(net_arch=[64, 64])"
  learning_rate: !!float 1e-3
  buffer_size: 200000
  batch_size: 256
  learning_starts: 2000
  train_freq: 1
  gradient_steps: 1
  gamma: 0.98
  noise_type: 'normal'
  noise_std: 0.05
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_kwargs:
    observation: 'leg_lengths'
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'joint_pid'
        action_scale: 0.05
        leak_time: 2.0
        randomize_task: false
        task_space: false
        correction_cost: 0.5
