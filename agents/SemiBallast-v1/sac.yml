# SAC (stable-baselines3) on floatenv/SemiBallast-v1, the second algorithm of issue 15: the
# same residual on the tuned trim controller, environment settings and evaluation as ppo.yml;
# one seed (0).  SB3's defaults except: gamma 0.995 (as PPO), a 200 k buffer, 2 000 random
# warm-up steps, one gradient step per vector step of 4 environments.
floatenv/SemiBallast-v1:
  algorithm: sac
  prior: feedback
  n_timesteps: 200000
  policy: MlpPolicy
  n_envs: 4
  learning_rate: 0.0003
  buffer_size: 200000
  learning_starts: 2000
  batch_size: 256
  tau: 0.005
  gamma: 0.995
  train_freq: 1
  gradient_steps: 1
  ent_coef: auto
  normalize: dict(norm_obs=True, norm_reward=True, clip_obs=10.0)
  policy_kwargs: dict(net_arch=[256, 256])
  env_kwargs:
    start_state: best-fixed
    calm_fraction: 0.1
    calm_weight: 20
    min_command: 0.05
