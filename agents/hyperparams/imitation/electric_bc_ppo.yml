# The electric platform's pure agent started by imitation, fine-tuned by PPO (agents/imitation.py):
# `stewart-gym train StewartElectric-v0 --algo PPO --imitate fl_lqr --protocol benchmark ...`. The
# posture entry's settings on voltages: armature voltages within a quarter of the bus (±12 V) about
# the holding ones, PPO's clipped updates (clip 0.1) at a slow rate about the cloned mean,
# exploration of 0.05 of the span and imitation_cost 5 toward the drive cascade in the reward.

stewart_gym/StewartElectric-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 1.2e5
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
        action_scale: 0.25
        leak_time: 2.0
        randomize_task: true
        teacher: 'fl_lqr'
        imitation_cost: 5.0
