"""The declared shipping rule of trained runs (floatenv.control.runs)."""

from __future__ import annotations

import json

import pytest

from floatenv.control.runs import ship


def _run(root, name, algorithm, seed, curve):
    d = root / name
    d.mkdir()
    points = [{"timesteps": n, "cost": c, "file": f"{algorithm}_{n}_steps.zip"}
              for n, c in curve[:-1]]
    points.append({"timesteps": curve[-1][0], "cost": curve[-1][1], "file": "policy.zip"})
    (d / "validation_curve.json").write_text(json.dumps(
        {"policy": points, "reference": {"feedback": 0.14}}))
    (d / "training.json").write_text(json.dumps(
        {"algorithm": algorithm, "seed": seed, "env_steps_per_s": 70.0, "policy": "policy.zip",
         "tensorboard": "tb"}))
    (d / "policy.zip").write_bytes(name.encode())


def test_the_lowest_final_cost_ships_and_flatness_is_measured(tmp_path):
    runs, agent = tmp_path / "runs", tmp_path / "agent"
    runs.mkdir()
    # seed 1 has the best checkpoint (0.05) but not the best final policy: seed 2 ships
    _run(runs, "ppo_s1", "ppo", 1, [(100, 0.2), (250, 0.05), (300, 0.13)])
    _run(runs, "ppo_s2", "ppo", 2, [(100, 0.2), (200, 0.121), (300, 0.12)])
    _run(runs, "sac_s0", "sac", 0, [(100, 0.3), (200, 0.2)])
    record = ship(runs, agent)
    by_name = {r["run"]: r for r in record["runs"]}
    assert by_name["ppo_s2"].get("ships") and not by_name["ppo_s1"].get("ships")
    assert by_name["ppo_s2"]["flat"].startswith("yes")  # 0.121 vs 0.12: within 2 %
    assert by_name["ppo_s1"]["flat"].startswith("no")
    assert (agent / "policy.zip").read_bytes() == b"ppo_s2"
    assert (agent / "sac" / "policy.zip").read_bytes() == b"sac_s0"
    assert json.loads((agent / "runs.json").read_text())["runs"]
    # training.json names the run's files relative to its folder; the logs stay behind
    shipped = json.loads((agent / "training.json").read_text())
    assert shipped["policy"] == "policy.zip" and shipped["tensorboard"] is None


def test_no_runs_is_an_error(tmp_path):
    with pytest.raises(ValueError, match="no training run"):
        ship(tmp_path, tmp_path / "agent")


def test_merged_records_are_the_record_of_both_blocks():
    from floatenv.control.episodes import merge_records, summarise

    def ep(seed, cost):
        return {"seed": seed, "cost": cost, "heave_rms_m": 0.1, "pitch_rms_rad": 0.01,
                "tilt_rms_rad": 0.01, "energy_J": 1.0, "max_tension_ratio": 0.2,
                "terminated": None}

    a = dict(summarise("floatenv/X-v1", "feedback", 0, [ep(0, 1.0), ep(1, 2.0)]), extra=1)
    b = summarise("floatenv/X-v1", "feedback", 2, [ep(2, 3.0), ep(3, 4.0)])
    m = merge_records(a, b)
    whole = summarise("floatenv/X-v1", "feedback", 0, [ep(k, k + 1.0) for k in range(4)])
    assert m["cost_mean"] == whole["cost_mean"] and m["cost_ci95"] == whole["cost_ci95"]
    assert m["episodes"] == 4 and m["extra"] == 1
    with pytest.raises(ValueError, match="share episodes"):
        merge_records(a, a)
    with pytest.raises(ValueError, match="differ in policy"):
        merge_records(a, dict(b, policy="passive"))
