# PPO on floatenv/SemiBallast-v1, fourth protocol (TRAINING.md, 'Protocol 4'):
# ppo_v3.yml with residual_penalty: 0.05 — in training, the reward of every control step
# loses 0.05 × mean((a − a_fb)²), the mean square of the command's deviation from the tuned
# feedback's (floatenv/control/prior.py).  Protocol 3's raw residual, 0.40 RMS, is ≈ 0.2 RMS
# of full rate after the 0.5 scale: it would pay ≈ 0.002 a step, 2 % of feedback's cost, more
# than the 1.5 % it cost; a residual must earn more than its penalty to stay.
# Validation and evaluation score the cost without it.
# Every other setting as in ppo_v3.yml:
floatenv/SemiBallast-v1:
  algorithm: ppo
  prior: feedback
  n_timesteps: 250000
  residual_scale: 0.5
  residual_projection: no-circulation
  residual_observation: slow
  residual_penalty: 0.05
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
