"""The speed a floatenv environment could reach with no Python at all: its control step's
physics alone (``mj_step(m, d, substeps)`` with the native force terms), against Hopper-v5's
whole environment step in the same run (README, "Where the physics steps put the ceiling").

    python scripts/physics_ceiling.py [ENV_ID ...]   # default the v0 ballast envs; ≈ 30 s

Prints, per environment, the control step's physics [ms], one ``mj_forward`` [µs] and the
ceiling as a ratio of Hopper-v5's steps per second; rounds alternate between the models so a
loaded machine slows them alike (medians of 3).
"""

from __future__ import annotations

import sys
import time

import gymnasium as gym
import mujoco
import numpy as np

import floatenv  # noqa: F401

ENVS = ("floatenv/SparBallast-v0", "floatenv/SemiBallast-v0")
ROUNDS = 3
SECONDS = 2.0  # per model and round


def rate(step, seconds: float = SECONDS) -> float:
    """Calls of ``step`` per second over ``seconds``."""
    n, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        step()
        n += 1
    return n / (time.perf_counter() - start)


def main() -> None:
    ids = sys.argv[1:] or list(ENVS)
    hopper = gym.make("Hopper-v5")
    hopper.reset(seed=0)

    def hopper_step() -> None:
        _, _, term, trunc, _ = hopper.step(hopper.action_space.sample())
        if term or trunc:
            hopper.reset()

    envs = {}
    for env_id in ids:
        env = gym.make(env_id).unwrapped
        env.reset(seed=0)
        envs[env_id] = env
    rows: dict[str, list] = {k: [] for k in ("Hopper-v5", *ids)}
    forward: dict[str, list] = {k: [] for k in ids}
    for _ in range(ROUNDS):
        rows["Hopper-v5"].append(rate(hopper_step))
        for env_id, env in envs.items():
            m, d = env.sim.model, env.sim.data
            rows[env_id].append(rate(lambda m=m, d=d, n=env.substeps: mujoco.mj_step(m, d, n)))
            forward[env_id].append(rate(lambda m=m, d=d: mujoco.mj_forward(m, d), 0.5))
    h = float(np.median(rows["Hopper-v5"]))
    print(f"Hopper-v5: {h:.0f} env steps/s ({1e3 / h:.3f} ms)")
    for env_id, env in envs.items():
        r = float(np.median(rows[env_id]))
        f = float(np.median(forward[env_id]))
        print(f"{env_id}: physics of a control step ({env.substeps} RK4 steps) {1e3 / r:.3f} ms, "
              f"mj_forward {1e6 / f:.1f} µs; ceiling {r:.0f} steps/s = {r / h:.3f}× Hopper-v5 "
              f"(one env), {2 * r / h:.2f}× on 2 threads")


if __name__ == "__main__":
    main()
