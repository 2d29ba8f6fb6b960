# The pure motion-cueing agent on Scheidel et al.'s action (IEEE T-VT 2024: the rates of change of
# the platform command, action="rates"), by SAC: off-policy learning on the per-step reward of
# the noticed sensation error, where PPO on the same action (cueing/ppo_rates.yml) stayed at the
# still platform's return through 225k steps. Trained from scratch on every maneuver of the
# registry (one an episode, the random drive seeded). The command's integrators leak back to
# neutral at 1 rad/s (rates_return_bandwidth, a washout's return stage), and the env's stroke guard
# stops the command short of the stroke ends (a first run without it ended every episode at a
# stroke limit through 37k steps: a held bias of 0.04 of the span saturates the box). Half the rates' span (jerk to 5 m/s³, angular
# acceleration to 0.5 rad/s²); gamma 0.995 (a 2 s horizon: a tilt held below the canal threshold
# pays for seconds);
# [64, 64] networks trained every second step (about 130 steps/s on one core).
stewart_gym/StewartMotionCueing-v0:
  policy: 'MlpPolicy'
  n_timesteps: !!float 3e5
  policy_kwargs: "dict(net_arch=[64, 64], log_std_init=-2)"
  learning_rate: !!float 7.3e-4
  buffer_size: 300000
  batch_size: 256
  learning_starts: 2000
  train_freq: 2
  gradient_steps: 1
  gamma: 0.995
  tau: 0.02
  ent_coef: 'auto_0.05'
  normalize: "{'norm_obs': True, 'norm_reward': False}"
  env_kwargs:
    action: 'rates'
    rates_return_bandwidth: 1.0
  env_wrapper:
    - agents.wrappers.LearningWrapper:
        prior: 'hold'
        action_scale: 0.5
        leak_time: 2.0
        randomize_task: true
