"""Every benchmark of the README's Performance section in one run: ``floatenv bench`` of the
bundled models on both backends (bare MuJoCo in the same run), and ``floatenv bench-env`` of
the environments and of the vector env against Hopper-v5.

    python scripts/benchmarks.py [--seconds S] [--out reports/bench/bench.json]

Writes the JSON records and prints the markdown tables.  Speeds on a shared machine vary; the
ratios (same run) are the comparison.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from pathlib import Path

MODEL_CASES: list[tuple[str, dict, str]] = [
    ("spar_heaveplate", {}, "jonswap"),
    ("spar_heaveplate", {}, "still"),
    ("spar_heaveplate", {"hydrostatics": "nonlinear"}, "jonswap"),
    ("spar_heaveplate", {"hydrodynamics": "potential"}, "jonswap"),
    ("swath_usv", {}, "jonswap"),
    ("oc3_hywind", {}, "jonswap"),
    ("oc3_hywind", {"radiation": "convolution"}, "jonswap"),
    ("deepcwind_spar", {}, "jonswap"),
    ("otec_spar", {}, "jonswap"),
    ("semisub_1500m", {}, "jonswap"),
    ("oc4_semi", {}, "jonswap"),
]
#: (env id, sub-environments, threads, model params, worker processes)
ENV_CASES: list[tuple[str, int, int | None, dict, int]] = [
    ("floatenv/SparBallast-v0", 1, None, {}, 1),
    ("floatenv/SparBallast-v0", 1, None, {"hydrodynamics": "potential"}, 1),
    ("floatenv/SparTension-v0", 1, None, {}, 1),
    ("floatenv/SemiBallast-v0", 1, None, {}, 1),
    ("floatenv/SemiBallast-v0", 1, None, {"hydrodynamics": "potential"}, 1),
    ("floatenv/SemiTension-v0", 1, None, {}, 1),
    ("floatenv/SemiBallast-v1", 1, None, {}, 1),
    ("floatenv/SemiBallast-v1", 1, None, {"hydrodynamics": "potential"}, 1),
    ("floatenv/SparBallast-v0", 16, 2, {}, 1),
    ("floatenv/SparBallast-v0", 16, 2, {}, 2),
    ("floatenv/SemiBallast-v0", 16, 2, {}, 1),
    ("floatenv/SemiBallast-v0", 16, 2, {}, 2),
]


def _command(name: str, params: dict, sea: str, backend: str) -> str:
    extra = "".join(f" --param {k}={v}" for k, v in params.items())
    sea_arg = "" if sea == "jonswap" else f" --sea {sea}"
    return f"floatenv bench {name}{sea_arg}{extra} --backend {backend}"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seconds", type=float, default=6.0, help="per case [s] (default 6)")
    ap.add_argument("--out", default="reports/bench/bench.json")
    ap.add_argument("--skip-python", action="store_true", help="native backend only")
    ap.add_argument("--skip-envs", action="store_true")
    args = ap.parse_args(argv)

    from floatenv.bench import bench_model, default_sea
    from floatenv.envs.bench import bench_env
    from floatenv.models import build

    backends = ["native"] if args.skip_python else ["native", "python"]
    models, envs = [], []
    for name, params, sea in MODEL_CASES:
        built = build(name, **params)
        sea_state = default_sea(built, sea)
        for backend in backends:
            rec = bench_model(built, seconds=args.seconds, sea=sea_state, backend=backend)
            rec["command"] = _command(name, params, sea, backend)
            models.append(rec)
            print(f"{rec['command']}: ratio {rec['ratio']:.3f}", file=sys.stderr)
    if not args.skip_envs:
        for env_id, n, threads, params, workers in ENV_CASES:
            kwargs = {"model_params": params} if params else None
            rec = bench_env(env_id, seconds=args.seconds, num_envs=n, threads=threads,
                            env_kwargs=kwargs, workers=workers)
            vec = f" --n-envs {n} --threads {threads}" if n > 1 else ""
            vec += f" --workers {workers}" if workers > 1 else ""
            extra = "".join(f" --param {k}={v}" for k, v in params.items())
            rec["command"] = f"floatenv bench-env {env_id}{extra}{vec}"
            envs.append(rec)
            print(f"{rec['command']}: ratio {rec['ratio']:.3f}", file=sys.stderr)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    meta = {"date": time.strftime("%Y-%m-%d %H:%M UTC", time.gmtime()),
            "machine": f"{platform.machine()}, {os.cpu_count()} cores",
            "load_average": os.getloadavg(), "seconds_per_case": args.seconds}
    out.write_text(json.dumps({"meta": meta, "models": models, "envs": envs}, indent=1))
    if envs:  # the agents' results table (floatenv.control.results) shows the speed too
        note = (f"floatenv bench-env ENV_ID --json ({args.seconds:g} s, 3 alternating rounds "
                f"of random actions, medians, resets included), {meta['machine']}, "
                f"{meta['date']}, load average {meta['load_average'][0]:.1f}")
        Path("agents/bench.json").write_text(json.dumps({"note": note, "results": envs},
                                                        indent=1))
    print(tables(models, envs))
    return 0


def tables(models: list[dict], envs: list[dict]) -> str:
    """The README's markdown tables from the records."""
    lines = ["| command | bare MuJoCo [steps/s] | with hydrodynamics [steps/s] | ratio | "
             "real time × |", "|---|---|---|---|---|"]
    for r in models:
        lines.append(f"| `{r['command']}` | {r['steps_per_s_bare']:,.0f} | "
                     f"{r['steps_per_s_hydro']:,.0f} | {r['ratio']:.3f} | "
                     f"{r['realtime_factor_hydro']:,.0f} |".replace(",", " "))
    if envs:
        lines += ["", "| command | environment [steps/s] | Hopper-v5 [steps/s] | ratio |",
                  "|---|---|---|---|"]
        for r in envs:
            lines.append(f"| `{r['command']}` | {r['env_steps_per_s']:,.0f} | "
                         f"{r['reference_steps_per_s']:,.0f} | {r['ratio']:.3f} |"
                         .replace(",", " "))
    return "\n".join(lines)


if __name__ == "__main__":
    sys.exit(main())
