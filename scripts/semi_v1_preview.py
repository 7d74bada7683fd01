"""How much of oracle-tracking's gain over tuned feedback on SemiBallast-v1 is preview?

Oracle-tracking pumps towards the trim of the loading averaged over the next ``lead`` seconds
(:class:`floatenv.control.baselines.ScheduleTracking`; the shipped records use 60 s).  With a
lead of one control step it knows only the current step's wind force and direction, which the
observation carries too: a causal feed-forward a policy could learn.  This runs the oracle
with several leads on the first N held-out episodes (seeds 1e9 + k) and prints each mean cost
and its paired change against the tuned feedback controller's record on the same episodes
(agents/FINDINGS.md).

    python scripts/semi_v1_preview.py [N]   # N = 20: about 5 minutes on one core
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
from scipy import stats

import floatenv  # noqa: F401
from floatenv.control.baselines import ScheduleTracking

ENV = "floatenv/SemiBallast-v1"
FEEDBACK = "agents/SemiBallast-v1/baseline_feedback.json"
LEADS = (2.0, 10.0, 30.0, 60.0)  # s (2 s: one control step)


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 20
    feedback = json.loads(Path(FEEDBACK).read_text())["per_episode"][:n]
    base = np.array([e["cost"] for e in feedback])
    env = gym.make(ENV).unwrapped
    print(f"tuned feedback on {n} held-out episodes: {base.mean():.4f}")
    for lead in LEADS:
        oracle = ScheduleTracking(env, ENV, lead=lead)
        cost = np.array([oracle.run(e["seed"])["cost"] for e in feedback])
        d = cost - base
        half = stats.t.ppf(0.975, n - 1) * d.std(ddof=1) / np.sqrt(n) / base.mean()
        print(f"oracle-tracking, lead {lead:g} s: {cost.mean():.4f}, "
              f"{100 * d.mean() / base.mean():+.1f} % [±{100 * half:.1f}] against feedback",
              flush=True)


if __name__ == "__main__":
    main()
