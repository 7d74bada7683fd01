"""Does the pumps' dead band explain the SemiBallast-v1 agent's gap to tuned feedback?

The agent was trained with ``min_command: 0.05`` (pumps off below 5 % of full rate) and is
evaluated with it; the feedback baseline runs without it.  This runs both with and without the
dead band on the first N held-out episodes (seeds 1e9 + k) and prints each mean cost and its
paired difference from feedback without the dead band (agents/FINDINGS.md, protocol 2).

    python scripts/semi_v1_deadband.py [N]   # N = 20: about 6 minutes on one core
"""

from __future__ import annotations

import sys

import gymnasium as gym
import numpy as np

import floatenv  # noqa: F401
from floatenv.control.baselines import make_baseline
from floatenv.envs.base import EVAL_SEED_BASE
from floatenv.training import evaluate

ENV = "floatenv/SemiBallast-v1"
POLICY = "agents/SemiBallast-v1/policy.zip"
DEAD_BANDS = (0.0, 0.05)


def feedback_costs(min_command: float, n: int) -> list[float]:
    env = gym.make(ENV).unwrapped
    try:
        env.set_min_command(min_command)
        baseline = make_baseline("feedback", env, ENV)
        return [baseline.run(EVAL_SEED_BASE + k)["cost"] for k in range(n)]
    finally:
        env.close()


def main(n: int = 20) -> None:
    costs = {}
    for mc in DEAD_BANDS:
        costs[f"feedback, min_command {mc}"] = feedback_costs(mc, n)
        record = evaluate(ENV, POLICY, n, 0, env_kwargs={"min_command": mc})
        costs[f"PPO, min_command {mc}"] = [e["cost"] for e in record["per_episode"]]
    base = np.array(costs[f"feedback, min_command {DEAD_BANDS[0]}"])
    for name, c in costs.items():
        print(f"{name}: mean cost {np.mean(c):.4f}, "
              f"{100 * np.mean(np.array(c) / base - 1):+.2f} % against feedback without it")


if __name__ == "__main__":
    main(int(sys.argv[1]) if len(sys.argv) > 1 else 20)
