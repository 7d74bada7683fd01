"""PPO and SAC training and evaluation of the floatenv environments (stable-baselines3).

``train`` runs PPO (or SAC: ``algorithm: sac`` in the config, with SAC's own hyperparameters —
``buffer_size``, ``learning_starts``, ``tau``, ``train_freq``, ``gradient_steps``, ``ent_coef``
"auto" — and SB3's defaults for the rest) on ``n_envs`` copies of an environment (a batched
vector environment, :mod:`floatenv.envs.vector`: their physics on ``threads`` MuJoCo threads)
under ``VecMonitor``
and ``VecNormalize`` (observations and rewards), with throughput on the progress bar, TensorBoard
logs (``tb/``), checkpoints with their normalisation statistics (``checkpoints/``), resume from
the newest checkpoint, a progress bar, and hyperparameters from an rl-zoo-style YAML
(``config.yml``: ``{ENV_ID: {n_timesteps, policy, n_envs, n_steps, ..., policy_kwargs}}``).
The output directory then holds ``policy.zip`` (loadable by ``stable_baselines3.PPO.load``),
``vecnormalize.pkl``, ``config.yml``, ``monitor.csv``, ``training_curve.png`` and the
validation curve ``validation_curve.{json,png}``: every checkpoint evaluated on the same
validation episodes (seeds ``EVAL_SEED_BASE + VALIDATION_SEED + k``: outside the training
range and away from the reported evaluation episodes of ``--seed 0``) beside passive,
best-fixed and feedback on those episodes — the episode-to-episode spread of the sea and wind
hides any learning in the raw training curve.

Environment copy i is seeded with ``seed + i`` (``VecEnv.seed``); its later episodes draw their
seeds below ``EVAL_SEED_BASE`` (:mod:`floatenv.envs.base`), so evaluation episodes
(``EVAL_SEED_BASE + seed + k``) are never trained on.

``env_kwargs: {start_state: best-fixed}`` in the config starts every training episode from the
saved best-fixed setting (``agents/<Env>/best_fixed.json``, optimised first if missing); the
resolved state is written into ``config.yml`` and stored with the policy, and
:func:`evaluate` starts the evaluation episodes from it too, so the agent adapts around the
best static design and is compared with it from the same start.  ``min_command`` (the
actuators' dead band) travels with the policy the same way.  ``enable_switch: true`` trains
a policy with one more action channel that runs or holds all actuators
(:mod:`floatenv.envs.switch`); it is stored with the policy, and :class:`LoadedPolicy` maps its
actions back to the environment's.  ``calm_fraction`` and ``calm_weight`` shape the training
episodes only (``TRAINING_ONLY``): validation and evaluation never use them.  ``prior:
feedback`` trains a residual policy on the tuned trim controller
(:mod:`floatenv.control.prior`: the actuators get clip(feedback + action, −1, 1)); the
controller's settings are stored with the policy, and :class:`LoadedPolicy` adds them back.
"""

from __future__ import annotations

import ast
import json
import math
import pickle
import re
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np

from floatenv.checks import reject_unknown
from floatenv.control.prior import (
    BASELINES,
    OBSERVATIONS,
    PRIORS,
    PROJECTIONS,
    RESIDUAL_PENALTY_RANGE,
    RESIDUAL_SCALE_RANGE,
    FeedbackPrior,
    check_environment,
    feedback_settings,
    observation_index,
)
from floatenv.envs import check_env_id
from floatenv.envs.base import EVAL_SEED_BASE
from floatenv.envs.switch import switched

#: default PPO hyperparameters (rl-zoo style keys)
DEFAULT_HYPERPARAMS: dict[str, Any] = {
    "policy": "MlpPolicy",
    "n_envs": 2,
    "n_steps": 256,  # per environment copy: 2 × 256 = 512 control steps per update
    "batch_size": 64,
    "n_epochs": 10,
    "gamma": 0.98,  # horizon ≈ 50 control steps ≈ 100 s at full scale
    "gae_lambda": 0.95,
    "learning_rate": 3.0e-4,
    "clip_range": 0.2,
    "ent_coef": 0.0,
    "vf_coef": 0.5,
    "max_grad_norm": 0.5,
    # state-dependent exploration (gSDE): noise held for sde_sample_freq steps, so that
    # exploration moves water or line length persistently (i.i.d. noise only jitters it)
    "use_sde": False,
    "sde_sample_freq": -1,
    "normalize": "dict(norm_obs=True, norm_reward=True, clip_obs=10.0)",
    # small initial exploration noise (σ ≈ 0.37): random actuation costs energy
    "policy_kwargs": "dict(net_arch=dict(pi=[64, 64], vf=[64, 64]), log_std_init=-1.0)",
    # floatenv's own: one more action channel that runs or holds all actuators
    # (floatenv.envs.switch), so that a policy can be exactly idle
    "enable_switch": False,
    # floatenv's own: "feedback" trains a residual on the tuned trim controller
    # (floatenv.control.prior)
    "prior": "none",
    # the residual's scale (share of full rate), projection and observation
    # (floatenv.control.prior)
    "residual_scale": 1.0,
    "residual_projection": "none",
    "residual_observation": "full",
    # training only: the reward loses residual_penalty × mean((a − a_fb)²), the squared
    # deviation of the command from the feedback's (floatenv.control.prior)
    "residual_penalty": 0.0,
    # training only: "feedback" — the reward is the agent's minus that of a twin run by the
    # feedback alone on the same episode (floatenv.control.prior)
    "reward_baseline": "none",
    "algorithm": "ppo",
}
#: default SAC hyperparameters (stable-baselines3's, except the ones floatenv shares with PPO)
DEFAULT_SAC_HYPERPARAMS: dict[str, Any] = {
    "policy": "MlpPolicy", "n_envs": 2, "learning_rate": 3.0e-4, "buffer_size": 1_000_000,
    "learning_starts": 100, "batch_size": 256, "tau": 0.005, "gamma": 0.99, "train_freq": 1,
    "gradient_steps": 1, "ent_coef": "auto", "use_sde": False, "sde_sample_freq": -1,
    "normalize": DEFAULT_HYPERPARAMS["normalize"], "policy_kwargs": "dict(net_arch=[256, 256])",
    "enable_switch": False, "prior": "none", "residual_scale": 1.0,
    "residual_projection": "none", "residual_observation": "full", "residual_penalty": 0.0,
    "reward_baseline": "none", "algorithm": "sac",
}
#: the hyperparameters each algorithm takes, besides the shared ones (COMMON_KEYS)
ALGORITHM_KEYS: dict[str, tuple[str, ...]] = {
    "ppo": ("n_steps", "batch_size", "n_epochs", "gamma", "gae_lambda", "learning_rate",
            "clip_range", "ent_coef", "vf_coef", "max_grad_norm", "use_sde", "sde_sample_freq",
            "policy_kwargs"),
    "sac": ("learning_rate", "buffer_size", "learning_starts", "batch_size", "tau", "gamma",
            "train_freq", "gradient_steps", "ent_coef", "use_sde", "sde_sample_freq",
            "policy_kwargs"),
}
COMMON_KEYS = ("algorithm", "prior", "residual_scale", "residual_projection",
               "residual_observation", "residual_penalty", "reward_baseline", "policy",
               "n_envs", "n_timesteps", "normalize", "enable_switch", "env_kwargs")
DEFAULTS = {"ppo": DEFAULT_HYPERPARAMS, "sac": DEFAULT_SAC_HYPERPARAMS}
#: validation episodes are evaluation_seeds(VALIDATION_SEED, n)
VALIDATION_SEED = 500_000_000
POLICY_FILE = "policy.zip"
VECNORM_FILE = "vecnormalize.pkl"
CONFIG_FILE = "config.yml"
RUN_FILES = ("policy", "vecnormalize", "config", "training_curve", "tensorboard")
"""The entries of training.json that name a file or folder of the run (relative to it)."""

#: env_kwargs that shape the training episodes only; validation and evaluation leave them out
TRAINING_ONLY = ("calm_fraction", "calm_weight")


def _literal(value: Any, where: str = "config") -> Any:
    """rl-zoo writes ``policy_kwargs`` as ``"dict(...)"`` strings: parse those (``dict`` of
    numbers, strings, booleans, lists and nested ``dict(...)``; nothing is evaluated);
    ValueError names ``where``."""
    if not (isinstance(value, str) and value.strip().startswith("dict(")):
        return value
    try:
        tree = ast.parse(value.strip(), mode="eval")
    except SyntaxError as err:
        raise ValueError(f"{where} = {value!r} is not a valid dict(...) ({err.msg})") from None
    return _literal_node(tree.body, where, value)


def _literal_node(node: ast.AST, where: str, text: str) -> Any:
    if isinstance(node, ast.Call) and isinstance(node.func, ast.Name) and node.func.id == "dict" \
            and not node.args and all(kw.arg is not None for kw in node.keywords):
        return {kw.arg: _literal_node(kw.value, where, text) for kw in node.keywords}
    if isinstance(node, (ast.List, ast.Tuple)):
        return [_literal_node(e, where, text) for e in node.elts]
    try:
        return ast.literal_eval(node)
    except (ValueError, TypeError, SyntaxError):
        raise ValueError(f"{where} = {text!r}: only dict(...) of numbers, strings, booleans and "
                         f"lists is allowed, got {ast.unparse(node)!r}") from None


#: the hyperparameters' rules: (kind, low, high), kind one of int, float, bool, str, dict
HYPERPARAM_RULES: dict[str, tuple[str, float, float]] = {
    "n_timesteps": ("int", 1, 1e12), "n_envs": ("int", 1, 64), "n_steps": ("int", 2, 1e7),
    "batch_size": ("int", 2, 1e9), "n_epochs": ("int", 1, 10_000), "gamma": ("float", 0.0, 1.0),
    "gae_lambda": ("float", 0.0, 1.0), "learning_rate": ("float", 1e-12, 1.0),
    "clip_range": ("float", 1e-6, 10.0), "ent_coef": ("float", 0.0, 100.0),
    "vf_coef": ("float", 0.0, 100.0), "max_grad_norm": ("float", 1e-9, 1e9),
    "use_sde": ("bool", 0, 0), "sde_sample_freq": ("int", -1, 1e9),
    "enable_switch": ("bool", 0, 0), "policy": ("str", 0, 0), "normalize": ("dict", 0, 0),
    "policy_kwargs": ("dict", 0, 0), "env_kwargs": ("dict", 0, 0),
    "algorithm": ("str", 0, 0), "prior": ("str", 0, 0),
    "residual_scale": ("float", *RESIDUAL_SCALE_RANGE), "residual_projection": ("str", 0, 0),
    "residual_observation": ("str", 0, 0), "residual_penalty": ("float", *RESIDUAL_PENALTY_RANGE),
    "reward_baseline": ("str", 0, 0),
    "buffer_size": ("int", 1, 1e9), "learning_starts": ("int", 0, 1e12),
    "tau": ("float", 0.0, 1.0), "train_freq": ("int", 1, 1e9),
    "gradient_steps": ("int", -1, 1e6),
}
POLICIES = ("MlpPolicy",)
#: the values of the string hyperparameters
CHOICES: dict[str, tuple[str, ...]] = {"policy": POLICIES, "algorithm": tuple(ALGORITHM_KEYS),
                                       "prior": PRIORS, "residual_projection": PROJECTIONS,
                                       "residual_observation": OBSERVATIONS,
                                       "reward_baseline": BASELINES}
NORMALIZE_KEYS = ("norm_obs", "norm_reward", "clip_obs", "clip_reward", "epsilon")
POLICY_KWARGS = ("net_arch", "log_std_init", "ortho_init", "full_std", "squash_output",
                 "use_expln", "share_features_extractor", "clip_mean")


def _check_value(where: str, key: str, value: Any) -> Any:
    kind, low, high = HYPERPARAM_RULES[key]
    name = f"{where} {key}"
    if kind == "bool":
        if not isinstance(value, bool):
            raise ValueError(f"{name} must be true or false, got {value!r}")
        return value
    if kind == "str":
        if value not in CHOICES[key]:
            raise ValueError(f"{name} must be one of {', '.join(CHOICES[key])}, got {value!r}")
        return value
    if key == "ent_coef" and isinstance(value, str):  # SAC's automatic entropy coefficient
        if not re.fullmatch(r"auto(_\d+(\.\d*)?(e-?\d+)?)?", value):
            raise ValueError(f"{name} must be a number in [0, 100], 'auto' or 'auto_<initial>' "
                             f"(SAC), got {value!r}")
        return value
    if kind == "dict":
        value = _literal(value, name)
        if value is None and key == "env_kwargs":
            return {}
        if not isinstance(value, dict):
            raise ValueError(f"{name} must be a mapping or dict(...), got {value!r}")
        return value
    if isinstance(value, bool) or not isinstance(value, (int, float)) \
            or (kind == "int" and not float(value).is_integer()):
        raise ValueError(f"{name} must be {'an integer' if kind == 'int' else 'a number'} in "
                         f"[{low:g}, {high:g}], got {value!r}")
    if not (math.isfinite(value) and low <= value <= high) or (key == "gamma" and value == 0):
        interval = "(0, 1]" if key == "gamma" else f"[{low:g}, {high:g}]"
        raise ValueError(f"{name} must be in {interval}, got {value!r}")
    return int(value) if kind == "int" else float(value)


def check_hyperparams(params: dict[str, Any], env_id: str, where: str = "config",
                      algorithm: str | None = None) -> dict:
    """Validate the hyperparameters of ``algorithm`` (default: ``params["algorithm"]`` or PPO):
    types, ranges, the keys of ``normalize``, ``policy_kwargs`` and ``env_kwargs``;
    ValueError names the key and its allowed range."""
    reject_unknown(where, params, HYPERPARAM_RULES)
    algorithm = algorithm or _check_value(where, "algorithm", params.get("algorithm", "ppo"))
    allowed = COMMON_KEYS + ALGORITHM_KEYS[algorithm]
    foreign = set(params) - set(allowed)
    if foreign:
        raise ValueError(f"{where} key(s) {', '.join(sorted(foreign))} are not hyperparameters "
                         f"of algorithm {algorithm}; it takes: {', '.join(allowed)}")
    out = {key: _check_value(where, key, value) for key, value in params.items()}
    if algorithm == "ppo" and isinstance(out.get("ent_coef"), str):
        raise ValueError(f"{where} ent_coef must be a number in [0, 100] for PPO ('auto' is "
                         f"SAC's), got {out['ent_coef']!r}")
    if out.get("prior", "none") != "none" and out.get("enable_switch"):
        raise ValueError(f"{where} prior {out['prior']} and enable_switch: a residual on the "
                         "feedback controller has no enable channel; set enable_switch false")
    shaped = [k for k in ("residual_scale", "residual_projection", "residual_observation",
                          "residual_penalty", "reward_baseline")
              if k in out and out[k] != DEFAULTS[algorithm][k]]
    if shaped and out.get("prior", "none") == "none":
        raise ValueError(f"{where} {', '.join(shaped)}: only a residual policy has a residual "
                         "to shape; set prior feedback or leave them out")
    for key, allowed in (("normalize", NORMALIZE_KEYS), ("policy_kwargs", POLICY_KWARGS)):
        reject_unknown(f"{where} {key}", out.get(key) or {}, allowed)
    _check_env_kwargs(out.get("env_kwargs") or {}, env_id, f"{where} env_kwargs")
    return out


def _check_env_kwargs(kwargs: dict, env_id: str, where: str) -> None:
    """The names of ``env_kwargs`` against the environment's constructor (the environment
    checks their values)."""
    import importlib
    import inspect

    from floatenv.envs import ENV_IDS

    module, _, cls = ENV_IDS[env_id].partition(":")
    params = inspect.signature(getattr(importlib.import_module(module), cls)).parameters
    allowed = [p for p in params if p not in ("self", "render_mode", "width", "height")]
    reject_unknown(where, kwargs, allowed)


def load_config(path: str | Path | None, env_id: str) -> dict[str, Any]:
    """Hyperparameters of ``env_id``: the defaults updated by the YAML file's entry, checked
    (:func:`check_hyperparams`); ValueError names ``--config``, the file and the key for a
    missing or unreadable file, malformed YAML, a missing entry, or an unknown or
    out-of-range key."""
    import yaml

    if path is None:
        return dict(DEFAULT_HYPERPARAMS)
    where = f"--config {path}:"
    try:
        text = Path(path).read_text()
    except FileNotFoundError:
        raise ValueError(f"{where} no such file") from None
    except IsADirectoryError:
        raise ValueError(f"{where} is a directory, not a YAML file") from None
    except (OSError, UnicodeDecodeError) as err:
        raise ValueError(f"{where} cannot be read ({err})") from None
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as err:
        raise ValueError(f"{where} not valid YAML ({' '.join(str(err).split())})") from None
    data = {} if data is None else data
    if not isinstance(data, dict):
        raise ValueError(f"{where} expected a mapping {{ENV_ID: {{key: value}}}} at the top "
                         f"level, got {type(data).__name__}")
    if env_id not in data:
        raise ValueError(f"{where} no entry for {env_id} (entries: "
                         f"{', '.join(map(str, data)) or 'none'})")
    entry = data[env_id] if data[env_id] is not None else {}
    if not isinstance(entry, dict):
        raise ValueError(f"{where} the entry {env_id} must be a mapping of hyperparameters, "
                         f"got {entry!r}")
    checked = check_hyperparams(entry, env_id, f"{where} {env_id}:")
    params = dict(DEFAULTS[checked.get("algorithm", "ppo")])
    # dict(...) strings stay as written (rl-zoo style), the rest as checked
    params.update({k: entry[k] if HYPERPARAM_RULES[k][0] == "dict" and entry[k] is not None
                   else v for k, v in checked.items()})
    return params


def _plain(value: Any) -> Any:
    """YAML-safe copy: dataclasses (e.g. a Scenario in env_kwargs) become mappings."""
    import dataclasses

    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return _plain(dataclasses.asdict(value))
    if isinstance(value, dict):
        return {str(k): _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    if isinstance(value, (np.floating, np.integer)):
        return value.item()
    return value


def make_vec_env(env_id: str, n_envs: int, seed: int, env_kwargs: dict | None = None,
                 enable_switch: bool = False, threads: int | None = None,
                 prior: dict | None = None, workers: int = 1):
    """``n_envs`` seeded copies stepped together on MuJoCo's thread pool
    (:class:`floatenv.envs.vector.PlatformVectorEnv`, ``threads`` threads; ``workers`` > 1:
    split over that many processes, :mod:`floatenv.envs.shards`, the same results) behind the
    stable-baselines3 VecEnv interface; ``enable_switch``: with the enable channel of
    :mod:`floatenv.envs.switch`; ``prior``: the actions are residuals on the feedback
    controller of these settings (:mod:`floatenv.control.prior`)."""
    from floatenv.envs.vector import SB3VecEnv, vector_env

    threads = min(n_envs, 2) if threads is None else threads
    vector = vector_env(env_id, n_envs, threads, "same_step", workers,
                        **dict(env_kwargs or {}))
    venv = SB3VecEnv(vector, enable_switch, prior)
    venv.seed(seed)
    return venv


def _note_rollout(params: dict, n_envs: int, log) -> None:
    """A PPO config's ``n_steps`` is per environment (stable-baselines3), so another number of
    environments than the config's changes the rollout, hence the update: say so (16 × 256
    instead of 2 × 256 collapsed the SparBallast-v0 policy; README, Performance)."""
    tuned = int(params.get("n_envs", n_envs))
    if params["algorithm"] != "ppo" or tuned == n_envs or "n_steps" not in params:
        return
    steps = int(params["n_steps"])
    log(f"note: n_steps {steps} is per environment: {n_envs} environments make rollouts of "
        f"{steps * n_envs} steps, the config's {tuned} made {steps * tuned}; n_steps "
        f"{max(steps * tuned // n_envs, 1)} keeps them (a config or override)")


def _check_train_args(env_id: str, timesteps: int, n_envs: int, seed: int) -> None:
    check_env_id(env_id)
    if not (isinstance(timesteps, (int, np.integer)) and timesteps >= 1):
        raise ValueError(f"--timesteps must be an integer ≥ 1, got {timesteps!r}")
    if not (isinstance(n_envs, (int, np.integer)) and 1 <= n_envs <= 64):
        raise ValueError(f"--n-envs must be an integer in [1, 64], got {n_envs!r}")
    if not (isinstance(seed, (int, np.integer)) and 0 <= seed < EVAL_SEED_BASE - 1000):
        raise ValueError(f"--seed must be in [0, {EVAL_SEED_BASE - 1000}) (evaluation seeds "
                         f"start at {EVAL_SEED_BASE}), got {seed!r}")


def latest_checkpoint(out: Path) -> tuple[Path, Path, int] | None:
    """Newest ``checkpoints/ppo_<N>_steps.zip`` with its VecNormalize file, or None."""
    found = _checkpoints(Path(out))
    return found[-1] if found else None


def train(env_id: str, timesteps: int, n_envs: int, out: str | Path, seed: int = 0,
          config: str | Path | None = None, resume: bool = False, env_kwargs: dict | None = None,
          progress_bar: bool = True, checkpoint_every: int = 10_000,
          overrides: dict | None = None, validation_episodes: int = 10, log=print,
          threads: int | None = None, workers: int = 1) -> dict:
    """Train PPO or SAC; returns a summary (paths, timesteps, seconds). See the module
    docstring."""
    import yaml
    from stable_baselines3.common.callbacks import CheckpointCallback
    from stable_baselines3.common.vec_env import VecMonitor, VecNormalize

    _check_train_args(env_id, timesteps, n_envs, seed)
    if not (isinstance(validation_episodes, (int, np.integer)) and validation_episodes >= 0):
        raise ValueError(f"--validation-episodes must be an integer ≥ 0, got "
                         f"{validation_episodes!r}")
    if not (isinstance(checkpoint_every, (int, np.integer)) and checkpoint_every >= 1):
        raise ValueError(f"--checkpoint-every must be an integer ≥ 1 timesteps, got "
                         f"{checkpoint_every!r}")
    if threads is not None and not (isinstance(threads, (int, np.integer))
                                    and 1 <= threads <= 64):
        raise ValueError(f"--threads must be an integer in [1, 64], got {threads!r}")
    if isinstance(workers, bool) or not (isinstance(workers, (int, np.integer))
                                         and 1 <= workers <= n_envs):
        raise ValueError(f"--workers must be an integer in [1, {n_envs}] (at most one process "
                         f"per environment copy), got {workers!r}")
    # everything the user gave is checked before anything is written
    params = load_config(config, env_id)
    if overrides:
        if overrides.get("algorithm", params["algorithm"]) != params["algorithm"]:
            raise ValueError(f"overrides: algorithm {overrides['algorithm']!r} differs from the "
                             f"config's {params['algorithm']!r}; set it in the config file, "
                             f"whose defaults follow the algorithm")
        check_hyperparams(overrides, env_id, "overrides:", params["algorithm"])
        params.update(overrides)
    algorithm = params["algorithm"]
    algo = algorithm_class(algorithm)
    _check_env_kwargs(env_kwargs or {}, env_id, "env_kwargs")
    _one_thread()
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    _note_rollout(params, int(n_envs), log)
    params["n_envs"] = int(n_envs)
    params["n_timesteps"] = int(timesteps)
    kwargs = dict(_literal(params.get("env_kwargs")) or {})
    kwargs.update(env_kwargs or {})
    if isinstance(kwargs.get("start_state"), str):
        kwargs["start_state"] = resolve_start_state(env_id, kwargs)
    if kwargs:
        params["env_kwargs"] = kwargs
    (out / CONFIG_FILE).write_text(yaml.safe_dump({env_id: _plain(params)}, sort_keys=False))

    switch = bool(params["enable_switch"])
    prior = _prior_record(env_id, kwargs, params)
    venv = VecMonitor(make_vec_env(env_id, n_envs, seed, kwargs, switch, threads, prior,
                                   workers), filename=str(out / "monitor.csv"))
    norm = dict(_literal(params["normalize"]))
    start = time.time()
    done = 0
    checkpoint = latest_checkpoint(out) if resume else None
    if resume and checkpoint is None and (out / POLICY_FILE).exists():
        checkpoint = (out / POLICY_FILE, out / VECNORM_FILE, -1)
    tb = str(out / "tb") if _has_tensorboard() else None
    if checkpoint is not None:
        venv = VecNormalize.load(str(checkpoint[1]), venv)
        venv.training = True
        model = algo.load(str(checkpoint[0]), env=venv, device="cpu", tensorboard_log=tb)
        done = int(model.num_timesteps)
        log(f"resuming from {checkpoint[0]} at {done} timesteps")
    else:
        venv = VecNormalize(venv, gamma=params["gamma"], **norm)
        algo_kwargs = {k: _literal(params[k]) for k in ALGORITHM_KEYS[algorithm]}
        model = algo(params["policy"], venv, seed=seed, device="cpu", verbose=0,
                     tensorboard_log=tb, **algo_kwargs)
    model.floatenv_env_id = env_id
    model.floatenv_env_kwargs = kwargs
    model.floatenv_enable_switch = switch
    model.floatenv_prior = prior
    remaining = int(timesteps) - done
    callback = CheckpointCallback(save_freq=max(checkpoint_every // n_envs, 1),
                                  save_path=str(out / "checkpoints"), name_prefix=algorithm,
                                  save_vecnormalize=True)
    try:
        if remaining > 0:
            model.learn(remaining, callback=callback, progress_bar=progress_bar,
                        reset_num_timesteps=checkpoint is None, tb_log_name=algorithm)
        model.save(str(out / POLICY_FILE))
        venv.save(str(out / VECNORM_FILE))
    finally:
        venv.close()
    seconds = time.time() - start
    curve = plot_training_curve(out, env_id, algorithm)
    if validation_episodes > 0:
        validation_curve(out, env_id, validation_episodes, kwargs, log=log)
    summary = {"env_id": env_id, "policy": str(out / POLICY_FILE),
               "vecnormalize": str(out / VECNORM_FILE), "config": str(out / CONFIG_FILE),
               "timesteps": int(model.num_timesteps), "n_envs": n_envs, "seed": seed,
               "seconds": seconds, "env_steps_per_s": int(model.num_timesteps - done) / seconds,
               "threads": threads, "workers": workers,
               "training_curve": str(curve) if curve else None,
               "tensorboard": tb, "algorithm": algorithm, "prior": prior}
    # the file names its files relative to its own directory, so a run moved (or shipped in
    # agents/) still points at them; the returned summary keeps the full paths
    stored = {k: (str(Path(v).relative_to(out)) if k in RUN_FILES and v else v)
              for k, v in summary.items()}
    (out / "training.json").write_text(json.dumps(stored, indent=2) + "\n")
    return summary


def algorithm_class(name: str):
    """The stable-baselines3 class of ``name`` (``"ppo"`` or ``"sac"``)."""
    from stable_baselines3 import PPO, SAC

    return {"ppo": PPO, "sac": SAC}[name]


def _prior_record(env_id: str, env_kwargs: dict, params: dict) -> dict | None:
    """The prior stored with a policy: ``{"kind": "feedback", "tau": s, "ballast_scale": -,
    "residual_scale": -, "residual_projection": ...}`` (the settings at training time, so a
    later re-tuning does not change the agent), or None."""
    prior = params["prior"]
    if prior == "none":
        return None
    import gymnasium as gym

    kwargs = {k: v for k, v in env_kwargs.items() if k not in TRAINING_ONLY}
    env = gym.make(env_id, disable_env_checker=True, **kwargs).unwrapped
    try:
        check_environment(env)  # before tuning: the winch environments have no trim controller
        return {"kind": prior, **feedback_settings(env, env_id),
                "residual_scale": float(params.get("residual_scale", 1.0)),
                "residual_projection": params.get("residual_projection", "none"),
                "residual_observation": params.get("residual_observation", "full"),
                "residual_penalty": float(params.get("residual_penalty", 0.0)),
                "reward_baseline": params.get("reward_baseline", "none")}
    finally:
        env.close()


def resolve_start_state(env_id: str, env_kwargs: dict) -> list[float]:
    """``start_state: "best-fixed"`` → the saved (or newly optimised) best-fixed actuator
    state of ``env_id`` for the model of ``env_kwargs``."""
    import gymnasium as gym

    from floatenv.control.baselines import load_or_optimise_fixed

    name = env_kwargs["start_state"]
    if name != "best-fixed":
        raise ValueError(f"env_kwargs.start_state must be a list of actuator values or "
                         f"'best-fixed', got {name!r}")
    others = {k: v for k, v in env_kwargs.items() if k not in ("start_state", *TRAINING_ONLY)}
    env = gym.make(env_id, **others).unwrapped
    try:
        return [float(x) for x in load_or_optimise_fixed(env, env_id)["actuator_state"]]
    finally:
        env.close()


def _one_thread() -> None:
    """One torch thread: the networks are tiny, and idle OpenMP threads spinning between
    environment steps cost more CPU than the updates (measured: 4× the environments')."""
    import torch

    torch.set_num_threads(1)


def _has_tensorboard() -> bool:
    try:
        import tensorboard  # noqa: F401
    except ImportError:
        print("floatenv: tensorboard is not installed; no TensorBoard logs", file=sys.stderr)
        return False
    return True


def plot_training_curve(out: Path, env_id: str, algorithm: str = "ppo") -> Path | None:
    """``training_curve.png``: episode cost (−return / steps of a full episode) against
    timesteps from ``monitor.csv``, with a running mean over 10 episodes."""
    path = Path(out) / "monitor.csv"
    if not path.exists():
        return None
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = np.genfromtxt(path, delimiter=",", skip_header=2, ndmin=2)
    if rows.size == 0 or rows.shape[1] < 2:
        return None
    ret, length = rows[:, 0], rows[:, 1]
    steps = np.cumsum(length)
    full = max(length.max(), 1)
    cost = -ret / full
    fig, ax = plt.subplots(figsize=(6, 3.5))
    ax.plot(steps, cost, ".", ms=3, alpha=0.5, label="episode")
    if len(cost) >= 10:
        run = np.convolve(cost, np.ones(10) / 10, mode="valid")
        ax.plot(steps[9:], run, "-", label="running mean (10)")
    ax.set_xlabel("timesteps (control steps)")
    ax.set_ylabel("episode cost per step [-]")
    ax.set_title(f"{algorithm.upper()} on {env_id}")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    png = Path(out) / "training_curve.png"
    fig.savefig(png, dpi=110)
    plt.close(fig)
    return png


def validation_curve(out: str | Path, env_id: str, episodes: int = 10,
                     env_kwargs: dict | None = None, log=print) -> dict:
    """Evaluate every checkpoint of ``out`` and the final policy on ``episodes`` validation
    episodes, with passive, best-fixed and feedback on the same episodes; writes
    ``validation_curve.json`` and ``validation_curve.png`` (mean cost per control step).
    ``env_kwargs``: those of the training (default: stored with the final policy); the
    references run in that environment too (its ``min_command`` included, unlike the held-out
    baseline records of ``floatenv baseline``)."""
    import gymnasium as gym

    from floatenv.control.baselines import load_fixed, make_baseline
    from floatenv.control.episodes import evaluation_seeds, run_episode

    out = Path(out)
    seeds = evaluation_seeds(VALIDATION_SEED, episodes)
    points = [(n, path, stats) for path, stats, n in _checkpoints(out)]
    if (out / POLICY_FILE).exists():
        points.append((-1, out / POLICY_FILE, out / VECNORM_FILE))
    if env_kwargs is None and (out / POLICY_FILE).exists():
        env_kwargs = getattr(load_model(out / POLICY_FILE),
                             "floatenv_env_kwargs", None)
    kwargs = {k: v for k, v in (env_kwargs or {}).items() if k not in TRAINING_ONLY}
    env = gym.make(env_id, **kwargs).unwrapped
    record: dict[str, Any] = {"env_id": env_id, "seeds": seeds, "policy": [], "reference": {}}
    try:
        # best-fixed only from a saved record (never optimised here)
        kinds = ["passive", "feedback"] + (["best-fixed"] if load_fixed(env, env_id) else [])
        for kind in kinds:
            baseline = make_baseline(kind, env, env_id)
            record["reference"][kind] = float(np.mean([baseline.run(s)["cost"]
                                                       for s in seeds]))
        for n, path, stats in points:
            act = LoadedPolicy(path, env_id, env, stats=stats)
            model_steps = int(act.model.num_timesteps) if n < 0 else n
            cost = float(np.mean([run_episode(env, act, s)["cost"] for s in seeds]))
            record["policy"].append({"timesteps": model_steps, "cost": cost,
                                     "file": path.name})
            log(f"validation curve {env_id}: {model_steps} steps, cost {cost:.4g}")
            record["algorithm"] = type(act.model).__name__.lower()
    finally:
        env.close()
    record["policy"].sort(key=lambda r: r["timesteps"])
    (out / "validation_curve.json").write_text(json.dumps(record, indent=2) + "\n")
    _plot_validation(out, record)
    return record


def _checkpoints(out: Path) -> list[tuple[Path, Path, int]]:
    found = []
    for path in (out / "checkpoints").glob("*_steps.zip"):
        match = re.fullmatch(r"(ppo|sac)_(\d+)_steps\.zip", path.name)
        stats = out / "checkpoints" / f"{match.group(1)}_vecnormalize_{match.group(2)}" \
            f"_steps.pkl" if match else None
        if stats is not None and stats.exists():
            found.append((path, stats, int(match.group(2))))
    return sorted(found, key=lambda c: c[2])


def _plot_validation(out: Path, record: dict) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6, 3.5))
    steps = [r["timesteps"] for r in record["policy"]]
    label = f"{record.get('algorithm', 'ppo').upper()} checkpoints"
    ax.plot(steps, [r["cost"] for r in record["policy"]], "o-", label=label)
    styles = {"passive": (":", "0.4"), "best-fixed": ("--", "C3"), "feedback": ("-.", "C2")}
    for kind, cost in record["reference"].items():
        ls, color = styles.get(kind, ("-", "0.6"))
        ax.axhline(cost, ls=ls, color=color, label=kind)
    ax.set_xlabel("timesteps (control steps)")
    ax.set_ylabel("mean cost per step [-]")
    ax.set_title(f"{record['env_id']}: {len(record['seeds'])} validation episodes")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "validation_curve.png", dpi=110)
    plt.close(fig)


# ------------------------------------------------------------------------------ evaluation
def load_model(path: str | Path):
    """A saved PPO or SAC model (the class read from the file's own record)."""
    import zipfile

    with zipfile.ZipFile(path) as archive:
        data = json.loads(archive.read("data"))
    module = str(data.get("policy_class", {}).get("__module__", ""))
    return algorithm_class("sac" if ".sac." in module else "ppo").load(str(path), device="cpu")


class LoadedPolicy:
    """A trained policy with its observation normalisation, checked against ``env_id``."""

    def __init__(self, path: str | Path, env_id: str, env, stats: Path | None = None) -> None:
        _one_thread()
        path = Path(path)
        if path.is_dir():
            path = path / POLICY_FILE
        if not path.exists():
            raise ValueError(f"--policy {path}: no such file")
        try:
            self.model = load_model(path)
        except Exception as err:  # zip/pickle errors of a file that is not a policy
            raise ValueError(f"--policy {path}: not a stable-baselines3 PPO or SAC policy "
                             f"({err})") from err
        trained = getattr(self.model, "floatenv_env_id", None)
        if trained is not None and trained != env_id:
            raise ValueError(f"--policy {path} was trained on {trained}, not on {env_id}")
        #: whether the policy's last action channel runs or holds the actuators
        self.enable_switch = bool(getattr(self.model, "floatenv_enable_switch", False))
        record = getattr(self.model, "floatenv_prior", None)
        #: the observation entries the policy sees (None: all; floatenv.control.prior)
        self.obs_index = observation_index(env, (record or {}).get("residual_observation",
                                                                   "full"))
        observed = env.observation_space.shape if self.obs_index is None \
            else (len(self.obs_index),)
        space = self.model.observation_space
        actions = (env.action_space.shape[0] + self.enable_switch,)
        if space.shape != observed or self.model.action_space.shape != actions:
            raise ValueError(f"--policy {path}: observation/action shapes {space.shape}/"
                             f"{self.model.action_space.shape} do not match {env_id}'s "
                             f"{observed}/{actions}")
        stats = Path(stats) if stats is not None else path.with_name(VECNORM_FILE)
        self.norm = None
        if stats.exists():
            with open(stats, "rb") as fh:
                self.norm = pickle.load(fh)
            self.norm.training = False
        self.path = path
        self.enabled = True
        trained_kwargs = getattr(self.model, "floatenv_env_kwargs", None) or {}
        #: the actuator state its training episodes started from (None: the nominal design)
        self.start_state = trained_kwargs.get("start_state")
        #: the smallest |action| that ran an actuator in training (0: every command runs it)
        self.min_command = float(trained_kwargs.get("min_command", 0.0))
        #: the controller the policy's actions are residuals on (floatenv.control.prior)
        self.prior = FeedbackPrior(env, record) if record else None

    def run_episodes_as_trained(self, env, env_kwargs: dict | None = None) -> None:
        """Give ``env`` the actuator settings the policy was trained with — start state and
        ``min_command`` — except those that ``env_kwargs`` set."""
        given = env_kwargs or {}
        if self.start_state is not None and "start_state" not in given:
            env.set_start_state(self.start_state)
        if "min_command" not in given:
            env.set_min_command(self.min_command)

    def __call__(self, obs, info=None) -> np.ndarray:
        """The environment's action for ``obs`` (deterministic); with an enable switch,
        ``self.enabled`` says whether it ran the actuators."""
        x = obs if self.obs_index is None else obs[self.obs_index]
        x = self.norm.normalize_obs(x) if self.norm is not None else x
        action, _ = self.model.predict(x, deterministic=True)
        action = np.clip(action, -1.0, 1.0).astype(np.float32)
        if self.prior is not None:
            return self.prior.command(action)
        if not self.enable_switch:
            return action
        self.enabled = bool(action[-1] > 0.0)
        return switched(action)


def evaluate(env_id: str, policy: str | Path, episodes: int, seed: int,
             env_kwargs: dict | None = None, progress=None) -> dict:
    """Evaluate a trained policy on held-out episodes; returns the evaluation record."""
    import gymnasium as gym

    from floatenv.control.episodes import evaluation_seeds, run_episode, summarise

    check_env_id(env_id)
    seeds = evaluation_seeds(seed, episodes)
    env = gym.make(env_id, **(env_kwargs or {})).unwrapped
    try:
        act = LoadedPolicy(policy, env_id, env)
        act.run_episodes_as_trained(env, env_kwargs)
        records = []
        for k, s in enumerate(seeds):
            records.append(run_episode(env, act, s))
            if progress:
                progress(k + 1, len(seeds))
    finally:
        env.close()
    out = summarise(env_id, str(act.path), seed, records)
    start = env.start_state
    out["start_state"] = None if start is None else start.tolist()
    out["min_command"] = env.min_command
    out["enable_switch"] = act.enable_switch
    return out


def evaluate_baseline(env_id: str, kind: str, episodes: int, seed: int,
                      env_kwargs: dict | None = None, fixed_path: str | Path | None = None,
                      progress=None, log=None) -> dict:
    """Evaluate a baseline (:mod:`floatenv.control.baselines`) on held-out episodes."""
    import gymnasium as gym

    from floatenv.control.baselines import BASELINES, make_baseline
    from floatenv.control.episodes import evaluation_seeds, summarise

    check_env_id(env_id)
    if kind not in BASELINES:
        raise ValueError(f"--kind must be one of {', '.join(BASELINES)}, got {kind!r}")
    seeds = evaluation_seeds(seed, episodes)
    env = gym.make(env_id, **(env_kwargs or {})).unwrapped
    try:
        baseline = make_baseline(kind, env, env_id, fixed_path, log=log)
        records = []
        for k, s in enumerate(seeds):
            records.append(baseline.run(s))
            if progress:
                progress(k + 1, len(seeds))
    finally:
        env.close()
    out = summarise(env_id, kind, seed, records)
    if kind == "feedback":
        start = baseline.start_state
        out["start_state"] = None if start is None else start.tolist()
    if kind in ("best-fixed", "oracle-static", "oracle-tracking"):
        out["best_fixed"] = {k: v for k, v in baseline.fixed_record().items() if k != "how"}
    return out
