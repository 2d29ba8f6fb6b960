# The motion-cueing env's pure agent started by imitation, fine-tuned by PPO (agents/imitation.py):
# `stewart-gym train StewartMotionCueing-v0 --algo PPO --imitate fuzzy_washout ...`. The action is
# the platform's pose over the whole workspace box (action_scale 1: the washouts use all of it on
# the lane change and the slalom). The network sees what the env and the interface give (the
# vehicle's signals, both perceived signals, the platform's state, the last command, the sensation
# error's leaky integral), not the washout's own filter states. The posture recipe otherwise: PPO's
# clipped updates (clip 0.1) about the cloned mean, exploration of 0.05 of the span (log_std_init
# -3). Looser than bc_ppo, where RL kept nothing better than the clone: imitation_cost 1 toward
# fuzzy_washout and a rate of 1e-4.

stewart_gym/StewartMotionCueing-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 3e5
  policy_kwargs: "dict(net_arch=[256, 256], log_std_init=-3.0)"
  learning_rate: !!float 1e-4
  n_steps: 2000
  batch_size: 100
  n_epochs: 5
  gamma: 0.98
  gae_lambda: 0.95
  clip_range: 0.1
  ent_coef: 0.0
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 1.0
        leak_time: 2.0
        randomize_task: true
        teacher: 'fuzzy_washout'
        imitation_cost: 1.0
