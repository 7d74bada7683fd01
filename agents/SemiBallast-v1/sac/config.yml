floatenv/SemiBallast-v1:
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
  use_sde: false
  sde_sample_freq: -1
  normalize: dict(norm_obs=True, norm_reward=True, clip_obs=10.0)
  policy_kwargs: dict(net_arch=[256, 256])
  enable_switch: false
  prior: feedback
  residual_scale: 0.5
  residual_projection: no-circulation
  algorithm: sac
  n_timesteps: 120000
  env_kwargs:
    start_state:
    - -0.45897839367950133
    - -0.08204321264099723
    - -0.45897839367950133
    calm_fraction: 0.1
    calm_weight: 20
    min_command: 0.05
