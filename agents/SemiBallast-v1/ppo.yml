# PPO on floatenv/SemiBallast-v1 as a residual on the tuned trim controller (issue 15 step 4).
#
# Declared before the runs (agents/SemiBallast-v1/TRAINING.md): seeds 0, 1 and 2 with this
# file; the seed whose *final* policy has the lowest mean cost on the 10 validation episodes
# (floatenv train's validation curve, seeds 1.5e9 + k) ships, and is then evaluated once on the
# 100 held-out episodes (seeds 1e9 + k) and on a second block of 50 (1.3e9 + k).
#
# prior: feedback — the policy's action is added to the tuned feedback controller's command
#   (floatenv/control/prior.py).  Why: the pure PPO trial (ppo_trial/) diverged from
#   best-fixed 0.62 to 2.90 by 140 k steps, and tuned feedback already takes 97 % of
#   oracle-tracking's gain; a residual starts at feedback's cost and learns what it misses.
# gamma 0.995: a 400 s horizon at the 2 s control step (the pumps need ≈ 6 min to cancel the
#   rated heel); learning_rate 1e-4 and log_std_init -2 (σ ≈ 0.14 of full pump rate): fine
#   tuning around a good controller; gSDE holds the exploration noise for 16 steps (32 s) so
#   that it moves water persistently.
# env_kwargs as the v0 agents (agents/ppo.yml): start from best-fixed, 10 % calm episodes
#   weighted 20-fold, pumps off below 5 % of their rate.
floatenv/SemiBallast-v1:
  algorithm: ppo
  prior: feedback
  n_timesteps: 300000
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
