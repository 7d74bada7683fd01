floatenv/SemiBallast-v1:
  policy: MlpPolicy
  n_envs: 4
  n_steps: 256
  batch_size: 128
  n_epochs: 5
  gamma: 0.995
  gae_lambda: 0.95
  learning_rate: 0.0001
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  use_sde: true
  sde_sample_freq: 16
  normalize: dict(norm_obs=True, norm_reward=True, clip_obs=10.0)
  policy_kwargs: dict(net_arch=dict(pi=[64, 64], vf=[64, 64]), log_std_init=-2.0)
  enable_switch: false
  prior: feedback
  residual_scale: 0.5
  residual_projection: no-circulation
  residual_observation: slow
  residual_penalty: 0.0
  reward_baseline: feedback
  algorithm: ppo
  n_timesteps: 150000
  env_kwargs:
    start_state:
    - -0.45897839367950133
    - -0.08204321264099723
    - -0.45897839367950133
    calm_fraction: 0.1
    calm_weight: 20
    min_command: 0.05
