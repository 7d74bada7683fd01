# PPO on floatenv/SemiBallast-v1, third protocol (TRAINING.md, 'Protocol 3'):
# ppo_v2.yml with residual_observation: slow — the residual sees only the slow part of the
# observation (filtered inclination, sea-state and wind estimates, tanks, loading), not the
# motions, velocities or wave probe (floatenv/control/prior.py).  Every other setting as in
# ppo_v2.yml:
floatenv/SemiBallast-v1:
  algorithm: ppo
  prior: feedback
  n_timesteps: 250000
  residual_scale: 0.5
  residual_projection: no-circulation
  residual_observation: slow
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
  env_kwargs:
    start_state: best-fixed
    calm_fraction: 0.1
    calm_weight: 20
    min_command: 0.05
