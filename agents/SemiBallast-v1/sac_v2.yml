# SAC on floatenv/SemiBallast-v1, second protocol (TRAINING.md, 'Protocol 2'):
# sac.yml with the residual shaped — residual_projection no-circulation (the
# residual cannot circulate water around the ring of pumps, floatenv/control/prior.py)
# and residual_scale 0.5 (the residual spans ±50 % of full pump rate around feedback)
# — and 120 k steps.  Every other setting, and why, as in sac.yml:
floatenv/SemiBallast-v1:
  algorithm: sac
  prior: feedback
  n_timesteps: 120000
  residual_scale: 0.5
  residual_projection: no-circulation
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
