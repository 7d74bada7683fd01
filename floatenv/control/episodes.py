"""Running episodes and summarising them with 95 % confidence intervals.

Episode cost = −Σ rewards / (steps of a full episode): the mean cost per control step, with
the terminal penalty of an early end included.  Confidence intervals are Student-t intervals
of the mean over episodes, mean ± t₀.₉₇₅(n−1) s / √n.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np

from floatenv.envs.base import EVAL_SEED_BASE, PlatformEnv

#: evaluation episode k of ``--seed S`` uses reset(seed=EVAL_SEED_BASE + S + k)
__all__ = ["EVAL_SEED_BASE", "evaluation_seeds", "run_episode", "summarise"]


def evaluation_seeds(seed: int, episodes: int) -> list[int]:
    """Episode seeds of an evaluation: ``EVAL_SEED_BASE + seed + k`` (disjoint from training,
    which draws its episodes below ``EVAL_SEED_BASE``)."""
    if not (isinstance(seed, (int, np.integer)) and 0 <= seed < EVAL_SEED_BASE):
        raise ValueError(f"--seed must be an integer in [0, {EVAL_SEED_BASE}), got {seed!r}")
    if not (isinstance(episodes, (int, np.integer)) and 1 <= episodes <= 100_000):
        raise ValueError(f"--episodes must be an integer in [1, 100000], got {episodes!r}")
    return [EVAL_SEED_BASE + int(seed) + k for k in range(int(episodes))]


def run_episode(env: PlatformEnv, act: Callable, seed: int, options: dict | None = None,
                on_reset: Callable | None = None) -> dict:
    """One episode with ``act(obs, info) -> action``; returns its metrics (SI units)."""
    obs, info = env.reset(seed=seed, options=options)
    if on_reset is not None:
        on_reset(obs, info)
    total = 0.0
    steps = 0
    reason = None
    while True:
        obs, reward, terminated, truncated, info = env.step(act(obs, info))
        total += reward
        steps += 1
        if terminated:
            reason = info.get("reason")
        if terminated or truncated:
            break
    out = {"seed": int(seed), "cost": float(-total / env.n_steps), "steps": steps,
           "terminated": reason}
    out.update(env.episode_metrics())
    out["sea_state"] = env.episode.describe()
    return out


def _ci(values: np.ndarray) -> tuple[float, list[float]]:
    from scipy import stats

    mean = float(np.mean(values))
    if len(values) < 2:
        return mean, [mean, mean]
    half = float(stats.t.ppf(0.975, len(values) - 1) * np.std(values, ddof=1)
                 / np.sqrt(len(values)))
    return mean, [mean - half, mean + half]


def summarise(env_id: str, policy: str, seed: int, episodes: Sequence[dict]) -> dict:
    """The evaluation record: ``env_id, policy, episodes, seed, cost_mean, cost_ci95,
    heave_rms_m, pitch_rms_rad, energy_J`` (means, each with a ``*_ci95``) and the
    per-episode list."""
    cost, cost_ci = _ci(np.array([e["cost"] for e in episodes]))
    out = {"env_id": env_id, "policy": policy, "episodes": len(episodes), "seed": int(seed),
           "cost_mean": cost, "cost_ci95": cost_ci}
    for key in ("heave_rms_m", "pitch_rms_rad", "tilt_rms_rad", "energy_J",
                "max_tension_ratio"):
        mean, ci = _ci(np.array([e[key] for e in episodes]))
        out[key] = mean
        out[f"{key}_ci95"] = ci
    out["terminated_episodes"] = sum(1 for e in episodes if e["terminated"])
    out["per_episode"] = list(episodes)
    return out


def merge_records(first: dict, second: dict) -> dict:
    """One record of a controller from two records of it on disjoint blocks of held-out
    episodes (e.g. ``--seed 0 --episodes 50`` and ``--seed 50 --episodes 50``: the record of
    ``--seed 0 --episodes 100``); the other keys are the first record's.  ValueError if the
    environments or controllers differ or the blocks share an episode."""
    for key in ("env_id", "policy"):
        if first.get(key) != second.get(key):
            raise ValueError(f"records differ in {key}: {first.get(key)!r} and "
                             f"{second.get(key)!r}")
    seeds = {e["seed"] for e in first["per_episode"]}
    if seeds & {e["seed"] for e in second["per_episode"]}:
        raise ValueError("records share episodes (the same seeds): nothing to merge")
    episodes = sorted(first["per_episode"] + second["per_episode"], key=lambda e: e["seed"])
    out = dict(first)
    out.update(summarise(first["env_id"], first["policy"], min(first["seed"], second["seed"]),
                         episodes))
    return out
