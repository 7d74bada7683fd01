"""The results tables (floatenv.control.results) from the shipped records and from records
built here: the targets' verdicts and the still-water at-rest check."""

from __future__ import annotations

import math
from pathlib import Path

from floatenv.control.results import at_rest, v1_section, v1_targets

AGENTS = Path(__file__).resolve().parents[1] / "agents"


def _record(costs: list[float], heave: float = 0.2, pitch: float = 0.01) -> dict:
    return {"cost_mean": sum(costs) / len(costs), "heave_rms_m": heave, "pitch_rms_rad": pitch,
            "per_episode": [{"seed": k, "cost": c} for k, c in enumerate(costs)]}


def test_at_rest_thresholds():
    rest = {"terminated": None, "max_heave_m": 0.009, "max_tilt_rad": math.radians(0.09)}
    assert at_rest(rest)
    assert not at_rest({**rest, "max_tilt_rad": math.radians(0.11)})
    assert not at_rest({**rest, "max_heave_m": 0.011})
    assert not at_rest({**rest, "terminated": "inclination"})


def test_v1_targets_verdicts():
    bf = _record([1.0, 1.1, 0.9, 1.2])
    fb = _record([0.30, 0.33, 0.27, 0.36])
    ot = _record([0.20, 0.22, 0.18, 0.24])
    better = _record([0.29, 0.32, 0.26, 0.35])  # 3.3 % below feedback on every episode
    text = v1_targets({"PPO": better, "best-fixed": bf, "feedback": fb, "oracle-tracking": ot},
                      "PPO")
    assert "target ≤ −15 %: met" in text and "not worse: met" in text
    assert "(target ≥ 70 %: met)" in text
    worse = _record([0.31, 0.34, 0.28, 0.37])
    text = v1_targets({"PPO": worse, "best-fixed": bf, "feedback": fb}, "PPO")
    assert "not worse: not met" in text


def test_shipped_v1_section_states_the_still_water_verdict():
    lines = v1_section(AGENTS / "SemiBallast-v1", "floatenv/SemiBallast-v1")
    still = [line for line in lines if line.startswith("Still water")]
    assert len(still) == 1 and ("at rest (heave < 1 cm, inclination < 0.1°): " in still[0])


def test_every_evaluation_record_names_its_shipped_policy():
    """An evaluation record's ``policy`` is the repository path of the policy it scored (so a
    reader can re-run it), not where the run happened to be when it was evaluated."""
    import json

    records = sorted(AGENTS.rglob("evaluation*.json"))
    assert records
    root = AGENTS.parent
    for path in records:
        policy = json.loads(path.read_text())["policy"]
        assert not Path(policy).is_absolute(), f"{path}: {policy}"
        assert (root / policy).is_file(), f"{path}: {policy}"
