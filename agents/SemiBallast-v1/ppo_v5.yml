# PPO on floatenv/SemiBallast-v1, fifth protocol (TRAINING.md, 'Protocol 5'):
# ppo_v3.yml with reward_baseline: feedback — in training, each environment has a twin run by
# the tuned feedback alone on the same episode, and the reward of each step is the agent's
# minus the twin's (floatenv/control/prior.py).  The spread of the returns across sea states
# and loading cancels; the optimal policy does not change.  Validation and evaluation score
# the environment's cost.  150 000 steps (the twins double the simulation per step); every
# other setting as in ppo_v3.yml:
floatenv/SemiBallast-v1:
  algorithm: ppo
  prior: feedback
  n_timesteps: 150000
  residual_scale: 0.5
  residual_projection: no-circulation
  residual_observation: slow
  reward_baseline: feedback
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
