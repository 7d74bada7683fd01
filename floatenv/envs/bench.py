"""``floatenv bench-env``: control steps per second of an environment against Gymnasium's
``Hopper-v5`` stepped in the same run (alternating blocks, medians), so the ratio is
meaningful on a busy machine.  With ``num_envs > 1`` the environment is the batched
:class:`~floatenv.envs.vector.PlatformVectorEnv` and its rate counts the steps of all
sub-environments; the reference stays one Hopper-v5."""

from __future__ import annotations

import time

import numpy as np


def _rate(env, seconds: float, rng: np.random.Generator, state: dict) -> float:
    n = 0
    start = time.perf_counter()
    while time.perf_counter() - start < seconds:
        action = rng.uniform(-1, 1, env.action_space.shape).astype(np.float32)
        _, _, terminated, truncated, _ = env.step(action)
        n += 1
        if terminated or truncated:
            state["resets"] += 1
            env.reset()
    return n / (time.perf_counter() - start)


def _vector_rate(venv, seconds: float, rng: np.random.Generator, state: dict) -> float:
    """Sub-environment steps per second of a vector env (autoreset inside its steps)."""
    n = 0
    start = time.perf_counter()
    while time.perf_counter() - start < seconds:
        actions = rng.uniform(-1, 1, venv.action_space.shape).astype(np.float32)
        _, _, terminated, truncated, _ = venv.step(actions)
        n += venv.num_envs
        state["resets"] += int(np.count_nonzero(terminated | truncated))
    return n / (time.perf_counter() - start)


def bench_env(env_id: str, seconds: float = 6.0, rounds: int = 3,
              env_kwargs: dict | None = None, num_envs: int = 1,
              threads: int | None = None, workers: int = 1) -> dict:
    """Steps per second (random actions in [−1, 1], resets included) of ``env_id`` — one
    environment, or ``num_envs`` of them in the vector env on ``threads`` threads (split over
    ``workers`` processes, :mod:`floatenv.envs.shards`) — and of one ``Hopper-v5``;
    ``ratio`` = env / reference."""
    import gymnasium as gym

    from floatenv.envs import check_env_id
    from floatenv.envs.vector import vector_env

    check_env_id(env_id)
    if not (np.isfinite(seconds) and seconds > 0):
        raise ValueError(f"--seconds must be > 0, got {seconds}")
    vector = num_envs != 1 or threads is not None or workers != 1
    if vector:
        env = vector_env(env_id, num_envs, threads, "next_step", workers, **(env_kwargs or {}))
        rate = _vector_rate
    else:
        env = gym.make(env_id, **(env_kwargs or {}))
        rate = _rate
    ref = gym.make("Hopper-v5")
    rng = np.random.default_rng(0)
    env.reset(seed=0)
    ref.reset(seed=0)
    ours, theirs = [], []
    state = {"resets": 0}
    block = seconds / (2 * rounds)
    try:
        for _ in range(rounds):
            ours.append(rate(env, block, rng, state))
            theirs.append(_rate(ref, block, rng, {"resets": 0}))
    finally:
        base = env.template if vector else env.unwrapped
        info = {"control_dt_s": base.control_dt, "physics_dt_s": base.dt,
                "substeps": base.substeps, "model": base.scenario.model,
                "num_envs": num_envs, "threads": env.threads if vector else 1,
                "workers": workers,
                "backend": base.sim.backend, "resets": state["resets"],
                "hydrodynamics": base.sim.built.params.get("hydrodynamics", "strip")}
        env.close()
        ref.close()
    e, r = float(np.median(ours)), float(np.median(theirs))
    return {"env_id": env_id, "env_steps_per_s": e, "reference": "Hopper-v5",
            "reference_steps_per_s": r, "ratio": e / r,
            "physics_steps_per_s": e * info["substeps"],
            "simulated_seconds_per_s": e * info["control_dt_s"], "rounds": rounds,
            "seconds": seconds, **info}
