"""Pick the shipped run of a set of training runs by the rule declared before them, and copy it.

``python -m floatenv.control.runs RUNS_DIR AGENT_DIR`` reads every run in ``RUNS_DIR`` (a
``floatenv train`` output directory with ``validation_curve.json``), and applies the rule of
``AGENT_DIR/TRAINING.md``:

* the PPO run whose **final** policy has the lowest mean validation cost ships (its files go to
  ``AGENT_DIR``); the best SAC run goes to ``AGENT_DIR/sac/``;
* a run's validation curve is **flat** over the last 30 % of its steps when every checkpoint
  there is within 2 % of the final policy's validation cost.

``AGENT_DIR/runs.json`` records every run (steps, final cost, flat or not, throughput, which
ships), and :mod:`floatenv.control.results` tabulates it.
"""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path

from floatenv.training import RUN_FILES

#: a checkpoint in the last FLAT_SHARE of the steps is "flat" within FLAT_TOLERANCE (relative)
FLAT_SHARE, FLAT_TOLERANCE = 0.30, 0.02
#: the files of a run that an agent directory keeps
KEEP = ("policy.zip", "vecnormalize.pkl", "config.yml", "training.json", "monitor.csv",
        "validation_curve.json", "validation_curve.png", "training_curve.png")


def summary(run: Path) -> dict:
    """Steps, algorithm, final validation cost and flatness of one run directory."""
    curve = json.loads((run / "validation_curve.json").read_text())
    training = json.loads((run / "training.json").read_text())
    points = sorted(curve["policy"], key=lambda p: p["timesteps"])
    final = next(p for p in points if p["file"] == "policy.zip")
    steps = int(final["timesteps"])
    late = [p for p in points if p["timesteps"] >= (1.0 - FLAT_SHARE) * steps]
    spread = max(abs(p["cost"] / final["cost"] - 1.0) for p in late)
    return {"run": run.name, "algorithm": training.get("algorithm", "ppo"),
            "seed": training["seed"], "timesteps": steps, "final_cost": final["cost"],
            "flat": f"{'yes' if spread <= FLAT_TOLERANCE else 'no'} "
                    f"({len(late)} points within {100 * spread:.1f} %)",
            "env_steps_per_s": training["env_steps_per_s"],
            "reference": curve["reference"], "curve": [(p["timesteps"], p["cost"])
                                                       for p in points]}


def choose(runs: list[dict], algorithm: str) -> dict | None:
    """The run of ``algorithm`` with the lowest final validation cost (None if there is none)."""
    candidates = [r for r in runs if r["algorithm"] == algorithm]
    return min(candidates, key=lambda r: r["final_cost"]) if candidates else None


def ship(runs_dir: Path, agent_dir: Path) -> dict:
    """Apply the rule (module docstring): copy the chosen runs and write ``runs.json``."""
    runs = [summary(p.parent) for p in sorted(runs_dir.glob("*/validation_curve.json"))]
    if not runs:
        raise ValueError(f"{runs_dir}: no training run with a validation curve")
    for algorithm, target in (("ppo", agent_dir), ("sac", agent_dir / "sac")):
        chosen = choose(runs, algorithm)
        if chosen is None:
            continue
        chosen["ships"] = True
        target.mkdir(parents=True, exist_ok=True)
        for name in KEEP:
            source = runs_dir / chosen["run"] / name
            if source.exists():
                shutil.copy2(source, target / name)
        _drop_missing_files(target / "training.json")
    record = {"rule": "final policy with the lowest validation cost, per algorithm "
                      "(TRAINING.md)", "flat": f"every checkpoint in the last "
              f"{100 * FLAT_SHARE:.0f} % within {100 * FLAT_TOLERANCE:.0f} % of the final",
              "runs": runs}
    (agent_dir / "runs.json").write_text(json.dumps(record, indent=2) + "\n")
    return record


def _drop_missing_files(path: Path) -> None:
    """training.json names the run's files relative to its folder: those the agent directory
    does not keep (the TensorBoard logs) become null."""
    if not path.exists():
        return
    record = json.loads(path.read_text())
    for key, value in record.items():
        if key in RUN_FILES and value and not (path.parent / value).exists():
            record[key] = None
    path.write_text(json.dumps(record, indent=2) + "\n")


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 2:
        print("usage: python -m floatenv.control.runs RUNS_DIR AGENT_DIR", file=sys.stderr)
        return 2
    record = ship(Path(argv[0]), Path(argv[1]))
    for r in record["runs"]:
        print(f"{r['run']}: {r['timesteps']} steps, final validation cost {r['final_cost']:.4f}, "
              f"flat {r['flat']}{', ships' if r.get('ships') else ''}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
