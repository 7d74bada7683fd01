"""The results table of ``agents/RESULTS.md`` from the evaluation records in ``agents/``.

``python -m floatenv.control.results agents > agents/RESULTS.md`` (``--readme``: the compact
tables of the README) reads, per environment,
``baseline_{passive,best-fixed,feedback,oracle-static,oracle-tracking}.json``
(``floatenv baseline --json``),
``evaluation.json`` (``floatenv evaluate --json``) and ``still_water.json`` (written here if
missing: one still-water, no-wind episode of the trained agent).
"""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

ENVS = ("SparBallast", "SparTension", "SemiBallast", "SemiTension")
ROWS = (("passive", "baseline_passive.json"), ("best-fixed", "baseline_best-fixed.json"),
        ("feedback", "baseline_feedback.json"), ("oracle-static", "baseline_oracle-static.json"),
        ("oracle-tracking", "baseline_oracle-tracking.json"), ("PPO", "evaluation.json"))
#: shipped v1 environments (agents/<Env>-v1/) and their rows: the agents are residual policies
#: on the tuned feedback controller (agents/SemiBallast-v1/TRAINING.md)
V1_ENVS = ("SemiBallast-v1",)
V1_ROWS = ROWS + (("SAC", "evaluation_sac.json"),)
#: the second block of held-out episodes (seeds 1.3e9 + k) of a v1 environment
BLOCK2 = "block2"


def _fmt(value: float, ci: list[float], digits: int = 3) -> str:
    return f"{value:.{digits}g} [{ci[0]:.{digits}g}, {ci[1]:.{digits}g}]"


def _fixed(value: float, ci: list[float], decimals: int) -> str:
    return f"{value:.{decimals}f} [{ci[0]:.{decimals}f}, {ci[1]:.{decimals}f}]"


def paired(a: dict, b: dict) -> tuple[float, list[float]] | None:
    """Mean and 95 % CI of the per-episode relative cost change cost_a / cost_b − 1 on the
    episodes both records share (same seeds: same sea, wind and phases); negative: a is
    cheaper."""
    import numpy as np
    from scipy import stats

    cb = {e["seed"]: e["cost"] for e in b["per_episode"]}
    d = np.array([e["cost"] / cb[e["seed"]] - 1 for e in a["per_episode"] if e["seed"] in cb
                  and cb[e["seed"]] > 0])
    if len(d) < 2:
        return None
    half = float(stats.t.ppf(0.975, len(d) - 1) * d.std(ddof=1) / np.sqrt(len(d)))
    return float(d.mean()), [float(d.mean() - half), float(d.mean() + half)]


#: the still-water at-rest check: largest heave [m] and inclination [rad] over the episode
AT_REST_HEAVE = 0.01
AT_REST_TILT = math.radians(0.1)


def at_rest(record: dict) -> bool:
    """Whether a still-water record passes the at-rest check (heave < 1 cm, inclination <
    0.1°, the episode run to its end)."""
    return (record.get("terminated") is None and record["max_heave_m"] < AT_REST_HEAVE
            and record["max_tilt_rad"] < AT_REST_TILT)


def still_water(env_dir: Path, env_id: str) -> dict | None:
    """Still water, no wind, trained agent: the largest heave [m], inclination [rad], the
    actuator energy [J] of one episode, the median |action| of each pump or winch and, for a
    policy with an enable switch, the share of control steps it ran them (a trained agent
    should leave the platform at rest)."""
    path = env_dir / "still_water.json"
    if path.exists():
        return json.loads(path.read_text())
    policy = env_dir / "policy.zip"
    if not policy.exists():
        return None
    import gymnasium as gym
    import numpy as np

    from floatenv.control.episodes import run_episode
    from floatenv.envs.base import EVAL_SEED_BASE
    from floatenv.training import LoadedPolicy

    env = gym.make(env_id).unwrapped
    act = LoadedPolicy(policy, env_id, env)
    act.run_episodes_as_trained(env)
    env.set_start_state(None)  # from the nominal design, as the calm training episodes
    peaks = {"heave": 0.0, "tilt": 0.0}
    actions = []
    enabled = []

    def watch(obs, info):
        m = env.sim.motions()
        peaks["heave"] = max(peaks["heave"], abs(float(m[2])))
        peaks["tilt"] = max(peaks["tilt"], float(np.hypot(m[3], m[4])))
        actions.append(act(obs, info))
        enabled.append(act.enabled)
        return actions[-1]

    ep = run_episode(env, watch, EVAL_SEED_BASE,
                     {"sea_state": {"hs": 0.0, "wind": 0.0}})
    env.close()
    out = {"env_id": env_id, "max_heave_m": peaks["heave"], "max_tilt_rad": peaks["tilt"],
           "energy_J": ep["energy_J"], "heave_rms_m": ep["heave_rms_m"],
           "tilt_rms_rad": ep["tilt_rms_rad"], "cost": ep["cost"], "terminated": ep["terminated"],
           "median_abs_action": [round(float(a), 3)
                                 for a in np.median(np.abs(actions), axis=0)]}
    if act.enable_switch:
        out["enabled_fraction"] = float(np.mean(enabled))
    path.write_text(json.dumps(out, indent=2) + "\n")
    return out


def _records(env_dir: Path, rows: tuple = ROWS) -> dict[str, dict]:
    recs = {}
    for row, fname in rows:
        path = env_dir / fname
        if path.exists() and path.stat().st_size:  # empty: still being written
            record = json.loads(path.read_text())
            if "cost_mean" in record:  # "{}": a placeholder of a run in progress
                recs[row] = record
    return recs


def readme_tables(agents: Path) -> str:
    """Compact per-environment tables for the README: cost, heave RMS, pitch RMS and energy
    with their 95 % intervals (``python -m floatenv.control.results agents --readme``)."""
    lines = []
    for name, rows in [(n, V1_ROWS) for n in V1_ENVS] + [(n, ROWS) for n in ENVS]:
        recs = _records(agents / name, rows)
        if not recs:
            continue
        label = name if name.endswith("-v1") else f"{name}-v0"
        lines += [f"**{label}**", "", "| controller | cost | heave RMS [m] | pitch RMS [°] | "
                  "energy [MJ] |", "|---|---|---|---|---|"]
        for row, _ in rows:
            r = recs.get(row)
            if r is None:
                continue
            pitch = math.degrees(r["pitch_rms_rad"])
            pitch_ci = [math.degrees(x) for x in r["pitch_rms_rad_ci95"]]
            energy_ci = [x / 1e6 for x in r["energy_J_ci95"]]
            lines.append(f"| {row} | {_fixed(r['cost_mean'], r['cost_ci95'], 3)} | "
                         f"{_fixed(r['heave_rms_m'], r['heave_rms_m_ci95'], 3)} | "
                         f"{_fixed(pitch, pitch_ci, 2)} | "
                         f"{_fixed(r['energy_J'] / 1e6, energy_ci, 1)} |")
        lines.append("")
    return "\n".join(lines)


def table(agents: Path) -> str:
    lines = ["# Results on held-out episodes (v0: 30 per environment; v1: 100, below)", "",
             "Evaluation episodes use seeds 1 000 000 000 … 1 000 000 029 (`--seed 0`); "
             "training episodes are drawn below 1e9, so none of them was trained on.  Cost: "
             "mean per control step of (heave/1 m)² + (inclination/2°)² + energy/10 MJ "
             "(`floatenv/envs/base.py`); brackets: 95 % confidence interval of the mean over "
             "episodes (Student t).  Heave, pitch: RMS about the nominal design's still-water "
             "equilibrium (a static setting's own heel or sinkage and the mean offset from the "
             "wind load included); energy: actuator electrical energy per episode.  Passive "
             "is the nominal design; best-fixed and oracle-static hold their static setting "
             "from the start; feedback, oracle-tracking and PPO start every episode from the "
             "best-fixed setting and adapt from there (oracle-tracking: pumps or winches run "
             "towards the episode's oracle-static setting at up to full rate); every episode "
             "starts at its start setting's still-water "
             "equilibrium (agents/README.md).  "
             "Regenerate: `agents/reproduce.sh`.", ""]
    findings = agents / "FINDINGS.md"
    if findings.exists():
        lines += findings.read_text().rstrip().splitlines() + [""]
    verdicts = []
    for name in ENVS:
        env_dir = agents / name
        env_id = f"floatenv/{name}-v0"
        recs = _records(env_dir)
        if not recs:
            continue
        model = ""
        fixed = env_dir / "best_fixed.json"
        if fixed.exists():
            model = json.loads(fixed.read_text()).get("model", "")
        lines += [f"## {env_id}" + (f" (model `{model}`)" if model else ""), "",
                  "| controller | cost | heave RMS [m] | pitch RMS [rad] | energy [J] | "
                  "max T/MBL | early ends |", "|---|---|---|---|---|---|---|"]
        for row, _ in ROWS:
            r = recs.get(row)
            if r is None:
                lines.append(f"| {row} | — | — | — | — | — | — |")
                continue
            lines.append(f"| {row} | {_fmt(r['cost_mean'], r['cost_ci95'])} | "
                         f"{_fmt(r['heave_rms_m'], r['heave_rms_m_ci95'])} | "
                         f"{_fmt(r['pitch_rms_rad'], r['pitch_rms_rad_ci95'])} | "
                         f"{_fmt(r['energy_J'], r['energy_J_ci95'])} | "
                         f"{r['max_tension_ratio']:.3f} | {r['terminated_episodes']} |")
        lines.append("")
        bf, ppo, fb, orc = (recs.get(k) for k in ("best-fixed", "PPO", "feedback",
                                                  "oracle-static"))
        if bf and ppo:
            change = ppo["cost_mean"] / bf["cost_mean"] - 1
            separate = ppo["cost_ci95"][1] < bf["cost_ci95"][0]
            text = (f"PPO's mean cost is {100 * change:+.1f} % relative to best-fixed "
                    f"({'intervals do not overlap' if separate else 'intervals overlap'}); "
                    f"goal (≤ −15 %, separate intervals): "
                    f"{'met' if change <= -0.15 and separate else 'not met'}.")
            if fb:
                text += (f" PPO relative to feedback: "
                         f"{100 * (ppo['cost_mean'] / fb['cost_mean'] - 1):+.1f} %.")
            if orc:
                text += (f" Oracle-static relative to best-fixed: "
                         f"{100 * (orc['cost_mean'] / bf['cost_mean'] - 1):+.1f} % — what "
                         f"knowing each episode's sea and wind buys a static setting.")
            track = recs.get("oracle-tracking")
            if track:
                apart = track["cost_ci95"][1] < bf["cost_ci95"][0]
                text += (f" Oracle-tracking (that setting pumped or winched to from the "
                         f"best-fixed start at the actuators' rate) relative to best-fixed: "
                         f"{100 * (track['cost_mean'] / bf['cost_mean'] - 1):+.1f} % "
                         f"({'intervals do not overlap' if apart else 'intervals overlap'}) — "
                         f"what knowing the sea state from the first step buys a "
                         f"rate-limited controller.")
            for label, rec in (("PPO", ppo), ("oracle-static", orc),
                               ("oracle-tracking", track)):
                pair = paired(rec, bf) if rec else None
                if pair:
                    text += (f" Paired per episode, {label} relative to best-fixed: "
                             f"{100 * pair[0]:+.1f} % [{100 * pair[1][0]:+.1f}, "
                             f"{100 * pair[1][1]:+.1f}].")
            lines += [text, ""]
            verdicts.append((env_id, change, separate))
            if ppo:
                phys = (f"Physical check: PPO heave RMS {ppo['heave_rms_m']:.3g} m and pitch "
                        f"RMS {ppo['pitch_rms_rad']:.3g} rad vs best-fixed "
                        f"{bf['heave_rms_m']:.3g} m, {bf['pitch_rms_rad']:.3g} rad; largest "
                        f"tension {ppo['max_tension_ratio']:.2f} MBL; "
                        f"{ppo['terminated_episodes']} early ends.")
                lines += [phys, ""]
        lines += _still_water_lines(env_dir, env_id)
    for name in V1_ENVS:
        lines += v1_section(agents / name, f"floatenv/{name}")
    bench = agents / "bench.json"
    if bench.exists():
        data = json.loads(bench.read_text())
        lines += ["## Speed (`floatenv bench-env ENV_ID`)", "", data.get("note", ""), "",
                  "| environment | model | control step | env steps/s | Hopper-v5 steps/s | "
                  "ratio | simulated s per s |", "|---|---|---|---|---|---|---|"]
        for r in data["results"]:
            n = r.get("num_envs", 1)
            vec = f" (vector env, {n} on {r.get('threads', 1)} threads)" if n > 1 else ""
            if r.get("hydrodynamics") == "potential":
                vec += " (potential flow)"
            lines.append(f"| {r['env_id']}{vec} | {r['model']} | {r['control_dt_s']:g} s = "
                         f"{r['substeps']} × {r['physics_dt_s']:g} s | "
                         f"{r['env_steps_per_s']:.1f} | {r['reference_steps_per_s']:.0f} | "
                         f"{r['ratio']:.4f} | {r['simulated_seconds_per_s']:.1f} |")
        lines.append("")
    return "\n".join(lines) + "\n"


def _pct(pair: tuple | None) -> str:
    if pair is None:
        return "—"
    return f"{100 * pair[0]:+.1f} % [{100 * pair[1][0]:+.1f}, {100 * pair[1][1]:+.1f}]"


def v1_table(recs: dict[str, dict]) -> list[str]:
    """Rows of a v1 table: cost, paired change against best-fixed (mean of the differences
    over the mean best-fixed cost, as the headroom study), RMS, energy, early ends."""
    from floatenv.control.headroom import paired_of_means

    bf = recs.get("best-fixed")
    lines = ["| controller | episodes | cost | vs best-fixed (paired) | heave RMS [m] | "
             "pitch RMS [°] | energy [MJ] | early ends |", "|---|---|---|---|---|---|---|---|"]
    for row, _ in V1_ROWS:
        r = recs.get(row)
        if r is None:
            continue
        pair = paired_of_means(r, bf) if bf and row != "best-fixed" else None
        lines.append(f"| {row} | {r['episodes']} | {_fixed(r['cost_mean'], r['cost_ci95'], 3)} "
                     f"| {_pct(pair)} | {r['heave_rms_m']:.3f} | "
                     f"{math.degrees(r['pitch_rms_rad']):.2f} | {r['energy_J'] / 1e6:.1f} | "
                     f"{r['terminated_episodes']} |")
    return lines + [""]


def v1_targets(recs: dict[str, dict], agent: str) -> str | None:
    """Issue 15's targets for ``agent`` (PPO or SAC) on these records: ≥ 15 % below
    best-fixed, not worse than tuned feedback, ≥ 70 % of oracle-tracking's gain, and the
    physical reduction (heave and pitch RMS)."""
    from floatenv.control.headroom import paired_of_means

    a, bf, fb, ot = (recs.get(k) for k in (agent, "best-fixed", "feedback", "oracle-tracking"))
    if not (a and bf):
        return None
    vs_bf = paired_of_means(a, bf)
    text = [f"{agent} vs best-fixed {_pct(vs_bf)} (target ≤ −15 %: "
            f"{'met' if vs_bf and vs_bf[0] <= -0.15 and vs_bf[1][1] < 0 else 'not met'})"]
    if fb:
        vs_fb = paired_of_means(a, fb)
        text.append(f"vs tuned feedback {_pct(vs_fb)} (not worse: "
                    f"{'met' if vs_fb and vs_fb[0] <= 0 else 'not met'})")
    if ot:
        shared = {e["seed"] for e in ot["per_episode"]} & {e["seed"] for e in a["per_episode"]}
        mean = {k: sum(e["cost"] for e in r["per_episode"] if e["seed"] in shared) / len(shared)
                for k, r in (("a", a), ("bf", bf), ("ot", ot))} if shared else None
        if mean and mean["bf"] > mean["ot"]:
            share = (mean["bf"] - mean["a"]) / (mean["bf"] - mean["ot"])
            text.append(f"captures {100 * share:.0f} % of oracle-tracking's gain on the "
                        f"{len(shared)} episodes they share (target ≥ 70 %: "
                        f"{'met' if share >= 0.7 else 'not met'})")
    text.append(f"heave RMS {a['heave_rms_m']:.3f} m vs {bf['heave_rms_m']:.3f} m, pitch RMS "
                f"{math.degrees(a['pitch_rms_rad']):.2f}° vs "
                f"{math.degrees(bf['pitch_rms_rad']):.2f}° (best-fixed)")
    return "; ".join(text) + "."


def v1_section(env_dir: Path, env_id: str) -> list[str]:
    """RESULTS.md section of a shipped v1 environment: the held-out table, the second block,
    the targets, the training runs and the still-water check."""
    recs = _records(env_dir, V1_ROWS)
    if not recs:
        return []
    lines = [f"## {env_id} (held-out episodes, seeds 1e9 + k)", ""] + v1_table(recs)
    for agent in ("PPO", "SAC"):
        text = v1_targets(recs, agent)
        if text:
            lines += [text, ""]
    block = _records(env_dir / BLOCK2, V1_ROWS)
    if block:
        lines += ["Second block of held-out episodes (seeds 1.3e9 + k; used by no choice):", ""]
        lines += v1_table(block)
        for agent in ("PPO", "SAC"):
            text = v1_targets(block, agent)
            if text:
                lines += [text, ""]
    runs = env_dir / "runs.json"
    if runs.exists():
        lines += ["Training runs (agents/" + env_dir.name + "/TRAINING.md: the rule that "
                  "picked the shipped seed was declared before the runs):", "",
                  "| run | steps | final validation cost | flat over the last 30 % | "
                  "env steps/s | ships |", "|---|---|---|---|---|---|"]
        for r in json.loads(runs.read_text())["runs"]:
            lines.append(f"| {r['run']} | {r['timesteps']} | {r['final_cost']:.4f} | "
                         f"{r['flat']} | {r['env_steps_per_s']:.0f} | "
                         f"{'yes' if r.get('ships') else ''} |")
        lines.append("")
    return lines + _still_water_lines(env_dir, env_id)


def _still_water_lines(env_dir: Path, env_id: str) -> list[str]:
    """The still-water check of the trained agent of ``env_dir`` (none without an agent)."""
    sw = still_water(env_dir, env_id) if (env_dir / "policy.zip").exists() else None
    if not sw:
        return []
    return [f"Still water, no wind, trained agent from the nominal design: largest heave "
            f"{sw['max_heave_m']:.3g} m, largest inclination {sw['max_tilt_rad']:.3g} rad, "
            f"actuator energy {sw['energy_J']:.3g} J, "
            f"median |action| per actuator {sw.get('median_abs_action', 'not recorded')}"
            + (f", actuators enabled in {100 * sw['enabled_fraction']:.0f} % of the control "
               f"steps" if "enabled_fraction" in sw else "")
            + f"; at rest (heave < {100 * AT_REST_HEAVE:g} cm, inclination < "
              f"{math.degrees(AT_REST_TILT):g}°): {'passed' if at_rest(sw) else 'failed'}.",
            ""]


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    readme = "--readme" in argv
    argv = [a for a in argv if a != "--readme"]
    agents = Path(argv[0] if argv else "agents")
    sys.stdout.write(readme_tables(agents) if readme else table(agents))
    return 0


if __name__ == "__main__":
    sys.exit(main())
