"""At which periods does a SemiBallast-v1 residual agent pump?

Runs the policy on the first two held-out episodes (seeds 1e9, 1e9 + 1) and prints, for the
policy's raw residual and for the pump command it yields (feedback + residual), the RMS and the
share of the power at periods below 30 s (wave frequency, which a trim system cannot follow)
and at 30–120 s (agents/SemiBallast-v1/TRAINING.md, protocol 3).

    python scripts/semi_v1_residual_spectrum.py [POLICY]   # default: the shipped agent; ≈ 20 s
"""

from __future__ import annotations

import sys

import gymnasium as gym
import numpy as np

import floatenv  # noqa: F401
from floatenv.envs.base import EVAL_SEED_BASE
from floatenv.training import LoadedPolicy

ENV = "floatenv/SemiBallast-v1"
WAVE_PERIOD = 30.0  # s
SLOW_PERIOD = 120.0  # s


def series(policy: str) -> tuple[np.ndarray, np.ndarray, float]:
    """(residual, command) per control step over the two episodes, and the control step [s]."""
    env = gym.make(ENV).unwrapped
    act = LoadedPolicy(policy, ENV, env)
    act.run_episodes_as_trained(env)
    residual, command = [], []
    for seed in (EVAL_SEED_BASE, EVAL_SEED_BASE + 1):
        obs, _ = env.reset(seed=seed)
        done = False
        while not done:
            x = obs if act.obs_index is None else obs[act.obs_index]
            raw, _ = act.model.predict(act.norm.normalize_obs(x), deterministic=True)
            raw = np.clip(raw, -1.0, 1.0).astype(np.float32)
            cmd = act.prior.command(raw)
            residual.append(raw)
            command.append(cmd)
            obs, _, terminated, truncated, _ = env.step(cmd)
            done = terminated or truncated
    return np.array(residual), np.array(command), env.control_dt


def main() -> None:
    policy = sys.argv[1] if len(sys.argv) > 1 else "agents/SemiBallast-v1/policy.zip"
    residual, command, dt = series(policy)
    for name, x in (("residual", residual), ("command", command)):
        x = x - x.mean(axis=0)
        f = np.fft.rfftfreq(len(x), dt)
        power = (np.abs(np.fft.rfft(x, axis=0)) ** 2).sum(axis=1)
        wave = power[f > 1 / WAVE_PERIOD].sum() / power.sum()
        slow = power[(f > 1 / SLOW_PERIOD) & (f <= 1 / WAVE_PERIOD)].sum() / power.sum()
        print(f"{name}: RMS {np.sqrt((x ** 2).mean()):.3f} of full range; power at periods "
              f"< {WAVE_PERIOD:g} s {100 * wave:.0f} %, {WAVE_PERIOD:g}–{SLOW_PERIOD:g} s "
              f"{100 * slow:.0f} %")


if __name__ == "__main__":
    main()
