# PPO hyperparameters of the agents in agents/ (rl-zoo style: floatenv train ENV_ID --config agents/ppo.yml)
# n_timesteps: bounded by the CPU budget of the run (2 shared cores), not tuned for the best result
# n_steps is per environment (stable-baselines3): with --n-envs N other than n_envs, scale it so
#   that n_steps x N stays the rollout tuned here; SparBallast-v0 at 16 x 256 collapsed its
#   policy, at 16 x 32 its validation curve stayed near best-fixed (README, Performance)
# env_kwargs: every training episode starts from the best-fixed setting (agents/<Env>/best_fixed.json,
#   resolved into the agent's config.yml; evaluation starts there too) and 10 % of the episodes are
#   still water without wind from the nominal design, so that the agent learns to leave a platform
#   at rest alone (floatenv/envs/base.py); min_command 0.05: a pump or winch commanded below 5 % of
#   its rate stays off (minimum flow / brake), so that a policy mean a little off zero does not
#   integrate into moved water or line length in still water
# enable_switch (all four agents): the policy has one more action channel
#   that runs (> 0) or holds (≤ 0) all pumps or winches (floatenv/envs/switch.py); calm_weight 20: the calm training episodes' reward counts
#   20-fold (their cost is a few per cent of a wave episode's, too small a signal for PPO).
#   Without both no agent stayed at rest in still water (agents/FINDINGS.md)
floatenv/SparBallast-v0:
  n_timesteps: 60000
  policy: MlpPolicy
  enable_switch: true
  n_envs: 2
  n_steps: 256
  batch_size: 64
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  learning_rate: 0.0003
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  normalize: dict(norm_obs=True, norm_reward=True, clip_obs=10.0)
  policy_kwargs: dict(net_arch=dict(pi=[64, 64], vf=[64, 64]), log_std_init=-1.0)
  env_kwargs:
    start_state: best-fixed
    calm_fraction: 0.1
    calm_weight: 20
    min_command: 0.05
floatenv/SparTension-v0:
  n_timesteps: 60000
  policy: MlpPolicy
  enable_switch: true
  n_envs: 2
  n_steps: 256
  batch_size: 64
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  learning_rate: 0.0003
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  normalize: dict(norm_obs=True, norm_reward=True, clip_obs=10.0)
  policy_kwargs: dict(net_arch=dict(pi=[64, 64], vf=[64, 64]), log_std_init=-1.0)
  env_kwargs:
    start_state: best-fixed
    calm_fraction: 0.1
    calm_weight: 20
    min_command: 0.05
floatenv/SemiBallast-v0:  # trained with --seed 2 (agents/reproduce.sh): seeds 1 and 2 were declared beforehand, seed 2 met the rule (agents/FINDINGS.md)
  n_timesteps: 110000  # bounded by the CPU budget of the run; gSDE: with i.i.d. exploration an earlier run stayed at best-fixed's cost for 90 000 steps
  policy: MlpPolicy
  enable_switch: true
  n_envs: 1
  n_steps: 512
  batch_size: 64
  n_epochs: 10
  gamma: 0.99
  gae_lambda: 0.95
  learning_rate: 0.0003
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
floatenv/SemiTension-v0:
  n_timesteps: 40000  # earlier (before the equilibrium start) a second run with gSDE (use_sde, sde_sample_freq 16, gamma 0.99, log_std_init -2) was worse on the validation episodes (0.98 vs 0.74 at 40 000 steps): not kept
  policy: MlpPolicy
  enable_switch: true
  n_envs: 1
  n_steps: 512
  batch_size: 64
  n_epochs: 10
  gamma: 0.98
  gae_lambda: 0.95
  learning_rate: 0.0003
  clip_range: 0.2
  ent_coef: 0.0
  vf_coef: 0.5
  max_grad_norm: 0.5
  normalize: dict(norm_obs=True, norm_reward=True, clip_obs=10.0)
  policy_kwargs: dict(net_arch=dict(pi=[64, 64], vf=[64, 64]), log_std_init=-1.0)
  env_kwargs:
    start_state: best-fixed
    calm_fraction: 0.1
    calm_weight: 20
    min_command: 0.05
