"""Validation-report section of the semi-submersibles: ``semisub_1500m`` (seed 004) and
``oc4_semi`` (OC4-DeepCwind).

seed 004: particulars, restoring curve 0–50 m, anchor tensions of Table 4's compositions,
RAOs at T = 11.5 s against Table 5 (time domain and the linear solver), the trend from 11.5 to
15.5 s with the force/impedance numbers that explain it, and the dynamic/quasi-static fairlead
tension ratio of one line moved 6 m at 11.5 s.  OC4: decay periods against the published ones.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from floatenv.analysis.sections._prose import largest, pct, rel, span, trend, within
from floatenv.hydrodynamics.spec import DOF_NAMES

PERIODS = np.array([11.5, 13.0, 15.5])
FINE = np.linspace(8.0, 20.0, 49)
COMPOSITION_KEYS = {"original": "original", "a": "A", "b": "B"}
#: one line's fairlead moved ``amplitude`` sin(2πt/``period``) (seed 004 §"Effects of dynamic
#: loading"); ``fit_periods``: the last periods fitted by ``fairlead_motion_ratio``
FORCED_FAIRLEAD = {"amplitude_m": 6.0, "period_s": 11.5, "fit_periods": 3, "lowpass_hz": 1.0}
#: surge free decay with static and dynamic lines (full report only)
SURGE_DECAY = {"offset_m": 10.0, "hold_s": 30.0, "segments": 12, "duration_s": 200.0}
#: random poses of the catenary table check
TABLE_POSES = {"n": 200, "horizontal_m": 30.0, "heave_m": 3.0, "angle_deg": 2.0, "seed": 4}


#: Numbers measured outside the report and quoted in its prose (named, with their source).
#: models/semisub_1500m/README.md, "RAOs at 11.5 s with dynamic lines" (12 lumped segments per
#: line, time domain, 100 s settle; ≈ 7 min each, too slow for the report): surge, heave m/m,
#: pitch °/m.  The prose compares them with this report's static-line time-domain RAOs.
DYNAMIC_LINE_RAO_11_5 = {
    "original": {"surge": 0.4431, "heave": 0.3111, "pitch": 0.7254},
    "a": {"surge": 0.4410, "heave": 0.3006, "pitch": 0.7103},
    "b": {"surge": 0.4502, "heave": 0.3133, "pitch": 0.7273},
}
def table5_spread() -> float:
    """Largest relative spread of a Table 5 RAO over the three compositions."""
    from floatenv.models.semisub_1500m import SEED

    table = SEED["rao_11_5"]
    return max(rel(max(v[n] for v in table.values()), min(v[n] for v in table.values()))
               for n in ("surge", "heave", "pitch"))


def section(out: Path, quick: bool) -> tuple[list[str], dict]:
    """Markdown lines and numbers of the semi-submersible section (see the module docstring)."""
    results = _semisub_1500m(out, quick)
    results["strip_vs_potential"] = {name: strip_vs_potential(name)
                                      for name in STRIP_VS_POTENTIAL_PERIODS}
    try:
        from floatenv.models.registry import available_models

        if "oc4_semi" in available_models():
            results["oc4_semi"] = _oc4(out, quick)
    except ImportError:  # pragma: no cover - the OC4 model is optional
        pass
    return prose(results), results


def prose(res: dict) -> list[str]:
    """The section's markdown from its results alone (no computation: tested on its own)."""
    lines = _semisub_prose(res) + _dynamic_prose(res["dynamic"])
    for comparison in res.get("strip_vs_potential", {}).values():
        lines += strip_vs_potential_prose(comparison)
    if "oc4_semi" in res:
        lines += _oc4_prose(res["oc4_semi"])
    return lines


# ------------------------------------------------------------------------ seed 004
def _semisub_1500m(out: Path, quick: bool) -> dict:
    from floatenv.analysis.linear import excitation, linearise
    from floatenv.analysis.mooring import restoring_curve
    from floatenv.analysis.rao import rao_frequency_domain, rao_time_domain
    from floatenv.models import build
    from floatenv.models import semisub_1500m as semi
    from floatenv.models.semisub_1500m import (
        SEED,
        composition,
        displaced_volume,
        platform_mass,
        pretension_span,
    )
    from floatenv.mooring.catenary import solve_multisegment
    from floatenv.simulation import Simulation

    res: dict = {}
    built = {k: build("semisub_1500m", lines=k) for k in COMPOSITION_KEYS}
    orig = built["original"]
    sim = Simulation(orig)
    try:
        system = linearise(sim)
        k_diag = np.diag(system.stiffness)
        m_diag = np.diag(system.mass)
        forces = [np.abs(excitation(sim, 2 * np.pi / t)) for t in PERIODS]
        heave_force_fine = [float(np.abs(excitation(sim, 2 * np.pi / t))[2]) for t in FINE]
    finally:
        sim.close()
    unstable = build("semisub_1500m", kg=semi.KG_TABLE1)
    sim = Simulation(unstable)
    try:
        c55_table1 = float(linearise(sim).stiffness[4, 4])
    finally:
        sim.close()
    res["model"] = {
        "tonnage_t": semi.TONNAGE / 1e3, "draft_m": semi.DRAFT, "depth_m": semi.DEPTH,
        "fairlead_depth_m": semi.SEMISUB_1500M_FAIRLEAD_DEPTH,
        "n_lines": len(semi.line_angles()),
        "line_length_m": float(sum(semi.COMPOSITIONS["original"])),
        "pretension_t": semi.SEMISUB_1500M_PRETENSION / semi.GRAVITY / 1e3,
        "kg_table1_m": semi.KG_TABLE1, "kg_m": float(orig.params["kg"]),
        "column_x_m": semi.COLUMN_X, "mass_kg": platform_mass(),
    }
    res["displacement_t"] = 1025.0 * displaced_volume() / 1e3
    res["mass_t"] = platform_mass() / 1e3
    res["c55_kg_24_26"] = c55_table1
    res["natural_periods_s"] = {n: float(2 * np.pi * np.sqrt(m_diag[i] / k_diag[i]))
                                for i, n in enumerate(DOF_NAMES)}
    res["stiffness_diag"] = k_diag.tolist()
    res["mass_diag"] = m_diag.tolist()
    res["periods_s"] = PERIODS.tolist()
    res["excitation_amplitude"] = [f.tolist() for f in forces]
    res["impedance"] = [np.abs(-(2 * np.pi / t) ** 2 * m_diag + k_diag).tolist()
                        for t in PERIODS]
    res["heave_force_fine"] = {"periods_s": FINE.tolist(), "F3": heave_force_fine}

    # restoring curve
    offsets = np.arange(0.0, 51.0, 5.0)
    curve = restoring_curve(orig, "surge", offsets)
    force = -np.array(curve["restoring_force_N"])
    chord = force[-1] * offsets / offsets[-1]
    dev = float(np.max(np.abs(force - chord)) / force[-1])
    stiff = np.diff(force) / np.diff(offsets)
    res["restoring"] = {"offsets_m": offsets.tolist(), "force_N": force.tolist(),
                        "max_deviation_from_linear": dev,
                        "stiffness_first_last_N_per_m": [float(stiff[0]), float(stiff[-1])],
                        "line_1_tension_N": curve["fairlead_tension_N"]["line_1"],
                        "line_6_tension_N": curve["fairlead_tension_N"]["line_6"]}
    _plot_restoring(out, offsets, force, curve)

    res["table_vs_direct"] = _table_vs_direct()

    # anchor tensions
    anchors = {}
    for key in COMPOSITION_KEYS:
        segs = composition(key)
        span = pretension_span(segs)
        r = solve_multisegment(span, semi.DEPTH - semi.SEMISUB_1500M_FAIRLEAD_DEPTH, list(segs))
        anchors[key] = {"span_m": span, "anchor_N": r.tension_anchor, "V_N": r.V_fairlead,
                        "grounded_m": r.grounded_length,
                        "heave_equilibrium_m": float(built[key].equilibrium_qpos[2] + 5.23)}
    res["anchor"] = anchors
    depth_fit = {}
    for k, v in (("original", "original"), ("a", "A")):
        depth = _fairlead_depth_for(composition(k), SEED["anchor_tension_N"][v])
        depth_fit[k] = {"depth_m": depth,
                        "anchor_N": _anchor_tension_at(composition(k), depth)}
    res["fairlead_depth_matching_seed_anchor_tension_m"] = depth_fit

    # RAOs
    fd = {k: rao_frequency_domain(b, np.concatenate([PERIODS, FINE])) for k, b in built.items()}
    td: dict = {}
    td_keys = ("original",) if quick else tuple(COMPOSITION_KEYS)
    td_periods = np.array([11.5]) if quick else PERIODS
    for k in td_keys:
        td[k] = rao_time_domain(built[k], td_periods, SEED["wave_height_m"], settle_time=100.0)
    res["rao_frequency"] = {k: {n: _rao_values(r, n)[:3] for n in ("surge", "heave", "pitch")}
                            for k, r in fd.items()}
    res["rao_time"] = {k: {"periods_s": td_periods.tolist(),
                           **{n: _rao_values(r, n) for n in ("surge", "heave", "pitch")}}
                       for k, r in td.items()}
    _plot_rao(out, fd, td, SEED)
    res["ordering_low_to_high"] = {
        n: sorted(COMPOSITION_KEYS, key=lambda k: res["rao_frequency"][k][n][0])
        for n in ("surge", "heave", "pitch")}
    res["dynamic"] = _dynamic_results(out, quick)
    return res


def _ordering(values: dict[str, float]) -> str:
    """'B < original < A' (ties: '=') of one RAO over the compositions."""
    keys = sorted(values, key=lambda k: values[k])
    text = COMPOSITION_KEYS.get(keys[0], keys[0])
    for prev, key in zip(keys, keys[1:], strict=False):
        text += (" = " if values[key] == values[prev] else " < ") + COMPOSITION_KEYS.get(key, key)
    return text


def _semisub_prose(res: dict) -> list[str]:
    from floatenv.models.semisub_1500m import SEED

    mod = res["model"]
    k_diag = res["stiffness_diag"]
    rst = res["restoring"]
    offsets, force = rst["offsets_m"], rst["force_N"]
    stiff = rst["stiffness_first_last_N_per_m"]
    tvd = res["table_vs_direct"]
    anchors = res["anchor"]
    depth_fit = res["fairlead_depth_matching_seed_anchor_tension_m"]
    lines = [
        "## semisub_1500m — deep-water semi-submersible with catenary mooring (seed 004)",
        "",
        "Liu, Peng & Wan (SJTU, after Shi 2011): Table 1 platform, "
        f"{mod['n_lines']} chain–polyester–chain lines of {mod['line_length_m']:.0f} m in "
        f"{mod['depth_m']:.0f} m of water, {mod['pretension_t']:.0f} t pretension. "
        "Strip-theory hull (Morison + Froude–Krylov, no radiation damping), quasi-static "
        "catenary lines. Every assumption is in `models/semisub_1500m/README.md`.",
        "",
        "| quantity | seed | floatenv | note |",
        "|---|---|---|---|",
        f"| displacement at {mod['draft_m']:.0f} m draft | tonnage {mod['tonnage_t']:.1f} t | "
        f"{res['displacement_t']:.1f} t ({pct(rel(res['displacement_t'], mod['tonnage_t']))}) "
        "| equal-area boxes for the filleted columns |",
        f"| mass | — | {res['mass_t']:.1f} t | displacement − ΣV/g of the {mod['n_lines']} "
        "lines |",
        f"| KG | {mod['kg_table1_m']:.2f} m | {mod['kg_m']:.1f} m | with "
        f"{mod['kg_table1_m']:.2f} m C55 = {res['c55_kg_24_26']:.3g} N·m/rad "
        + ("< 0 (unstable in pitch) |" if res["c55_kg_24_26"] < 0 else "> 0 |"),
        f"| pitch / roll stiffness (KG {mod['kg_m']:.0f} m, lines included) | — | "
        f"{k_diag[4]:.3g} / {k_diag[3]:.3g} N·m/rad | |",
        "| natural periods (linearised, strip added mass) | — | " + ", ".join(
            f"{n} {res['natural_periods_s'][n]:.1f} s" for n in DOF_NAMES) + " | |",
        "",
        "### Restoring force (seed: \"behaves much like a linear spring within offset of "
        f"{SEED['linear_offset_m']:.0f} m\")",
        "",
        f"Surge offset {span(offsets, '.0f')} m, all {mod['n_lines']} lines: stiffness "
        f"{stiff[0] / 1e3:.1f} kN/m at {span(offsets[:2], '.0f')} m and "
        f"{stiff[-1] / 1e3:.1f} kN/m at {span(offsets[-2:], '.0f')} m; largest deviation from "
        f"the chord {100 * rst['max_deviation_from_linear']:.2f} % of the force at "
        f"{offsets[-1]:.0f} m ({force[-1] / 1e6:.2f} MN). Fairlead tension "
        f"of line #6 (upwave) {rst['line_6_tension_N'][-1] / 1e6:.3f} MN, line "
        f"#1 (downwave) {rst['line_1_tension_N'][-1] / 1e6:.3f} MN at {offsets[-1]:.0f} m.",
        "",
        "![restoring](semisub_1500m_restoring.png)",
        "",
        f"### Catenary table against direct solve ({mod['n_lines']} lines, "
        f"{TABLE_POSES['n']} random poses within ±{TABLE_POSES['horizontal_m']:.0f} m "
        f"surge/sway, ±{TABLE_POSES['heave_m']:.0f} m heave, "
        f"±{TABLE_POSES['angle_deg']:.0f}° roll/pitch/yaw)",
        "",
        "| method | time per force evaluation [µs] | largest force difference to direct "
        "[% of the fairlead tension] |",
        "|---|---|---|",
        f"| table (bicubic, built once in {tvd['build_s']:.2f} s) | {tvd['table_us']:.0f} | "
        f"{100 * tvd['max_rel_diff']:.2g} |",
        f"| direct (warm-started Newton) | {tvd['direct_us']:.0f} | — |",
        "",
        "### Anchor tension at the initial state (Table 4 compositions, "
        f"{mod['pretension_t']:.0f} t pretension)",
        "",
        "| composition | anchor radius from fairlead [m] | grounded [m] | V fairlead [MN] | "
        "anchor tension: seed [N] | floatenv [N] | error | mean heave [m] |",
        "|---|---|---|---|---|---|---|---|",
    ]
    errors = {}
    for key, label in COMPOSITION_KEYS.items():
        a = anchors[key]
        pub = SEED["anchor_tension_N"].get(label)
        if pub:
            errors[key] = rel(a["anchor_N"], pub)
        lines.append(f"| {label} | {a['span_m']:.1f} | {a['grounded_m']:.0f} | "
                     f"{a['V_N'] / 1e6:.3f} | {pub if pub else '—'} | {a['anchor_N']:.6g} | "
                     f"{pct(errors[key]) if pub else '—'} | "
                     f"{a['heave_equilibrium_m']:+.2f} |")
    fit_err = largest(rel(depth_fit[k]["anchor_N"], SEED["anchor_tension_N"][COMPOSITION_KEYS[k]])
                      for k in depth_fit)
    deeper = {k: anchors[k]["heave_equilibrium_m"] - anchors["original"]["heave_equilibrium_m"]
              for k in ("a", "b")}
    lines += [
        "",
        "The remaining " + " / ".join(pct(e) for e in errors.values()) + " follow from the "
        f"assumed fairlead depth ({mod['fairlead_depth_m']:.0f} m, the keel); the seed does not "
        "give it. "
        f"Both published anchor tensions are matched {within(fit_err, 0.01)} with the fairlead "
        f"{depth_fit['original']['depth_m']:.1f} m (original) and "
        f"{depth_fit['a']['depth_m']:.1f} m (case A) below the surface"
        + (" — the seed's numbers are consistent with a fairlead near the waterline rather "
           "than at the keel." if max(d["depth_m"] for d in depth_fit.values())
           < 0.5 * mod["fairlead_depth_m"] else ".")
        + " Case A hangs "
        + ("more" if anchors["a"]["V_N"] > anchors["original"]["V_N"] else "less")
        + " chain (V " + ("larger" if anchors["a"]["V_N"] > anchors["original"]["V_N"]
                          else "smaller")
        + "), so with the same platform mass it floats "
        + ("lower" if deeper["a"] < 0 else "higher") + " and case B "
        + ("higher" if deeper["b"] > 0 else "lower")
        + (" — the seed's remark on the mean heave." if deeper["a"] < 0 < deeper["b"] else "."),
        "",
        f"### RAOs at T = {PERIODS[0]} s, H = {SEED['wave_height_m']:.0f} m (Table 5)",
        "",
        "| composition | DOF | seed | time domain | error | linear solver | error |",
        "|---|---|---|---|---|---|---|",
    ]
    rao_fd, rao_td = res["rao_frequency"], res["rao_time"]
    for key, label in COMPOSITION_KEYS.items():
        for n in ("surge", "heave", "pitch"):
            pub = SEED["rao_11_5"][label][n]
            f = rao_fd[key][n][0]
            t = rao_td[key][n][0] if key in rao_td else None
            tcell = f"{t:.4f} | {pct(rel(t, pub))}" if t is not None else "— | —"
            unit = "°/m" if n == "pitch" else "m/m"
            lines.append(f"| {label} | {n} [{unit}] | {pub} | {tcell} | {f:.4f} | "
                         f"{pct(rel(f, pub))} |")
    lines += _ordering_prose(res)
    lines += _trend_prose(res)
    return lines


def _ordering_prose(res: dict) -> list[str]:
    from floatenv.models.semisub_1500m import SEED

    dofs = ("surge", "heave", "pitch")
    rao_fd, rao_td = res["rao_frequency"], res["rao_time"]
    k_diag, m_diag = res["stiffness_diag"], res["mass_diag"]
    t0 = res["periods_s"][0]
    inertia = (2 * np.pi / t0) ** 2 * m_diag[0]
    ours = {n: {k: rao_fd[k][n][0] for k in COMPOSITION_KEYS} for n in dofs}
    seed = {n: {k: SEED["rao_11_5"][label][n] for k, label in COMPOSITION_KEYS.items()}
            for n in dofs}
    draft = {k: res["anchor"][k]["heave_equilibrium_m"] for k in COMPOSITION_KEYS}
    # dynamic lines (README, quoted) against this report's static-line time-domain RAOs
    dyn = {n: [rel(DYNAMIC_LINE_RAO_11_5[k][n], rao_td[k][n][0]) for k in rao_td]
           for n in dofs}
    others = largest(dyn["heave"] + dyn["pitch"])
    surge_dyn = float(np.mean(dyn["surge"]))
    spread_seed = table5_spread()
    spread_ours = max(rel(max(ours[n].values()), min(ours[n].values())) for n in dofs)
    a_deeper = draft["original"] - draft["a"]
    b_higher = draft["b"] - draft["original"]
    same = all(_ordering(ours[n]) == _ordering(seed[n]) for n in dofs)
    draft_order = all(ours[n]["a"] < ours[n]["original"] < ours[n]["b"] for n in dofs)
    dyn_keeps = all(
        sorted(rao_td, key=lambda k, n=n: DYNAMIC_LINE_RAO_11_5[k][n])
        == sorted(rao_td, key=lambda k, n=n: rao_td[k][n][0]) for n in dofs)
    return [
        "",
        "Ordering (lowest → highest RAO, linear solver): "
        + "; ".join(f"{n}: {_ordering(ours[n])}" for n in dofs)
        + ". Table 5: " + "; ".join(f"{n} {_ordering(seed[n])}" for n in dofs) + ".",
        "",
        ("**The composition ordering agrees with Table 5.** " if same else
         "**Why the composition ordering differs.** ")
        + "With quasi-static lines the mooring adds only "
        f"stiffness, K11 = {k_diag[0] / 1e3:.0f} kN/m, against ω²(M + A11) = "
        f"{inertia / 1e6:.1f} MN/m at {t0} s ({100 * k_diag[0] / inertia:.1f} %), so the "
        "compositions change the wave-frequency RAOs only through the draft (A sits "
        f"{a_deeper:.2f} m " + ("deeper" if a_deeper > 0 else "higher")
        + ": pontoons " + ("deeper, less excitation" if a_deeper > 0 else
                           "higher, more excitation")
        + (", smaller RAOs" if draft_order else "") + "; B "
        + ("higher" if b_higher > 0 else "deeper") + (", larger)." if draft_order else ")."),
        "The seed attributes case A's larger RAOs to its smaller \"dynamic loading\" of the "
        "lumped-mass lines; our lumped-mass lines "
        + ("keep" if dyn_keeps else "change") + " the ordering of the static lines "
        f"(measured in `models/semisub_1500m/README.md`, against this report's time-domain "
        f"RAOs with static lines: surge {pct(surge_dyn)}, heave and pitch "
        f"{within(others, 0.01)}). The differences are small either way: "
        f"≤ {100 * spread_seed:.0f} % in Table 5, ≤ {100 * spread_ours:.0f} % here.",
        "",
    ]


def _trend_prose(res: dict) -> list[str]:
    from floatenv.models.semisub_1500m import SEED

    dofs = ("surge", "heave", "pitch")
    t0, t1 = res["periods_s"][0], res["periods_s"][-1]
    rao = res["rao_frequency"]["original"]
    f0, f1 = res["excitation_amplitude"][0], res["excitation_amplitude"][-1]
    z0, z1 = res["impedance"][0], res["impedance"][-1]
    k_diag, mod = res["stiffness_diag"], res["model"]
    seed_up = {"surge": False, "heave": False, "pitch": True}  # seed 004 text, 11.5 → 15.5 s
    ours_up = {n: rao[n][-1] > rao[n][0] for n in dofs}
    opposite = [n for n in dofs if ours_up[n] != seed_up[n]]
    verdict = ("the opposite in all three" if len(opposite) == 3 else
               "as the seed in all three" if not opposite else
               "the opposite in " + " and ".join(opposite))
    heave_mass = k_diag[2] * (t0 / (2 * np.pi)) ** 2
    fine = res["heave_force_fine"]
    i_min = int(np.argmin(fine["F3"]))
    cancel = fine["periods_s"][i_min]
    where = ("inside that range" if t0 <= cancel <= t1 else
             "below" if cancel < t0 else "above")
    interior = 0 < i_min < len(fine["F3"]) - 1  # a minimum, not the end of the scanned band
    pitch_f, pitch_z = rel(f1[4], f0[4]), rel(z1[4], z0[4])
    pitch_verdict = trend(abs(pitch_z), abs(pitch_f), "faster than", "slower than", "as fast as")
    lines = [
        f"### Trend from {t0} s to {t1} s",
        "",
        "Seed: surge and heave RAOs fall and pitch rises with the period. floatenv (linear "
        f"solver, original): surge {rao['surge'][0]:.3f} → {rao['surge'][-1]:.3f} m/m, "
        f"heave {rao['heave'][0]:.3f} → {rao['heave'][-1]:.3f} m/m, pitch "
        f"{rao['pitch'][0]:.3f} → {rao['pitch'][-1]:.3f} °/m — {verdict}.",
        "",
        "| T [s] | surge force amplitude F1 [MN/m] | impedance Z11 = abs(K11 − ω²(M+A)11) "
        "[MN/m] | heave force F3 [MN/m] | Z33 [MN/m] | pitch moment F5 [MN·m/m] | "
        "Z55 [MN·m/rad] |",
        "|---|---|---|---|---|---|---|",
    ]
    for t, f, z in zip(res["periods_s"], res["excitation_amplitude"], res["impedance"],
                       strict=True):
        lines.append(f"| {t} | {f[0] / 1e6:.3f} | {z[0] / 1e6:.2f} | {f[2] / 1e6:.3f} | "
                     f"{z[2] / 1e6:.2f} | {f[4] / 1e6:.1f} | {z[4] / 1e6:.0f} |")
    svp = res.get("strip_vs_potential", {}).get("semisub_1500m")
    bem_check = ""
    if svp:  # the shipped database (section "strip theory and potential flow side by side")
        am = svp["added_mass"]
        k = am["dofs"].index("heave")
        over = rel(am["strip"][k], am["bem"][0][k])
        bem_check = (f" Against the shipped potential-flow database (below) the strip heave "
                     f"added mass at {svp['periods_s'][0]:.1f} s is {pct(over)}, so the strip "
                     "heave RAO is close to Table 5 partly through compensating errors.")
    lines += [
        "",
        f"RAO = F/Z for each DOF (the coupling is weak). From {t0} to {t1} s: surge F1 "
        f"{trend(f0[0], f1[0])} {pct(rel(f1[0], f0[0]))} but Z11 {pct(rel(z1[0], z0[0]))}"
        " — an inertia-dominated floater in longer waves tends to the long-wave limit ≈ 1 "
        f"(it follows the orbital motion); heave F3 {pct(rel(f1[2], f0[2]))}, "
        f"Z33 {pct(rel(z1[2], z0[2]))}: the platform approaches its heave "
        f"resonance ({res['natural_periods_s']['heave']:.1f} s with the strip added mass; "
        f"ρgA_w = {k_diag[2] / 1e6:.2f} MN/m). A falling heave RAO would need the resonance "
        f"below {t0} s, i.e. M + A33 < ρgA_w ({t0}/2π)² = {heave_mass / 1e6:.1f}·10⁶ kg — "
        + ("less" if heave_mass < mod["mass_kg"] else "more")
        + f" than the mass alone ({mod['mass_kg'] / 1e6:.1f}·10⁶ kg) — or a heave-cancellation "
        f"period inside {t0}–{t1} s, which the strip model puts "
        + (f"at {cancel:.1f} s, {where}" if where.startswith("inside") else
           f"{where} it, at {cancel:.1f} s")
        + (f" (the smallest |F3| over {span(fine['periods_s'], '.0f')} s)." if interior else
           f" (the end of the {span(fine['periods_s'], '.0f')} s scan: no minimum inside).")
        + f" Pitch: the moment of the column pairs {mod['column_x_m']:.2f} m apart "
        f"{trend(f0[4], f1[4])} {pct(pitch_f)}, {pitch_verdict} Z55 ({pct(pitch_z)}), so pitch "
        f"{trend(rao['pitch'][0], rao['pitch'][-1])}. We did not tune coefficients to reverse "
        f"these trends. (Table 3 says H = {SEED['wave_height_m']:.0f} m, the text \"amplitude "
        f"of {SEED['wave_height_m']:.0f} m\"; in a linear model that changes no RAO, only the "
        f"small drag part.)" + bem_check,
        "",
        "![RAO](semisub_1500m_rao.png)",
        "",
    ]
    return lines


def _dynamic_results(out: Path, quick: bool) -> dict:
    """Forced fairlead (6 m at 11.5 s) and, in the full report, surge decay static/dynamic."""
    from floatenv.models.semisub_1500m import fairlead_motion_ratio

    res: dict = {}
    ff = FORCED_FAIRLEAD
    runs = {n: fairlead_motion_ratio(n_segments=n, amplitude=ff["amplitude_m"],
                                     period=ff["period_s"], filter_hz=ff["lowpass_hz"])
            for n in ((24,) if quick else (24, 48))}
    res["forced_fairlead"] = {n: {k: v for k, v in r.items() if not isinstance(v, list)
                                  or k == "segments"} for n, r in runs.items()}
    _plot_forced(out, runs[24])
    if not quick:
        decay = _surge_decay_static_dynamic()
        res["surge_decay"] = {k: {kk: vv for kk, vv in v.items() if kk != "trace"}
                              for k, v in decay.items()}
        _plot_decay(out, decay)
    return res


def _dynamic_prose(res: dict) -> list[str]:
    from floatenv.models.semisub_1500m import SEED

    amp, period = FORCED_FAIRLEAD["amplitude_m"], FORCED_FAIRLEAD["period_s"]
    lines = [
        f"### Dynamic (lumped-mass) against quasi-static line: fairlead moved {amp:.0f} m at "
        f"{period} s",
        "",
        f"One original line, fairlead moved x(t) = {amp:.0f} sin(2πt/{period}) m along the "
        "line's plane (seed §\"Effects of dynamic loading\"); amplitude = half the peak-to-peak "
        f"of the last {FORCED_FAIRLEAD['fit_periods']} periods, dynamic tension low-passed at "
        f"{FORCED_FAIRLEAD['lowpass_hz']:.0f} Hz (removes the axial ringing of the "
        "discretisation, see `floatenv.mooring.lumped`).",
        "",
        "| lumped segments (chain/polyester/chain) | time step [ms] | quasi-static amplitude "
        f"[kN] | dynamic amplitude [kN] | ratio (seed: ≈ {SEED['dynamic_amplification']:.0f}) "
        "| unfiltered ratio |",
        "|---|---|---|---|---|---|",
    ]
    for r in res["forced_fairlead"].values():
        lines.append(f"| {'/'.join(map(str, r['segments']))} | {1e3 * r['timestep_s']:.3f} | "
                     f"{r['quasi_static_N'] / 1e3:.1f} | {r['dynamic_N'] / 1e3:.1f} | "
                     f"{r['ratio']:.2f} | {r['ratio_raw']:.2f} |")
    lines += ["", "![forced fairlead](semisub_1500m_forced_fairlead.png)", ""]
    decay = res.get("surge_decay")
    if decay:
        d = SURGE_DECAY
        lines += [
            f"### Surge free decay with static and dynamic lines ({d['offset_m']:.0f} m "
            f"release after the lines settled at the offset for {d['hold_s']:.0f} s, hull "
            f"drag on, {d['segments']} lumped segments per line)",
            "",
            "| lines | period [s] | platform energy ½(M+A)u² + ½Kx² after 1 / 2 half-cycles "
            "(fraction of the start) |",
            "|---|---|---|",
        ]
        for k, v in decay.items():
            lines.append(f"| {k} | {v['period_s']:.1f} | "
                         + " / ".join(f"{e:.3f}" for e in v["energy_at_turning_points"]) + " |")
        e_static = decay["static"]["energy_at_turning_points"]
        e_dyn = decay["dynamic"]["energy_at_turning_points"]
        below = all(a < b for a, b in zip(e_dyn, e_static, strict=False))
        lines += [
            "",
            ("Energy is dissipated, not created: with dynamic lines the platform's surge "
             "energy at each turning point is below that with quasi-static lines (line drag and "
             "seabed damping, the seed's \"dynamic methods ... better take into consideration "
             "the damping effect of mooring systems\")." if below else
             "With dynamic lines the platform's surge energy is not below that with "
             "quasi-static lines at every turning point: the extra damping of the lines that "
             "the seed describes does not show here."),
            "",
            "![surge decay](semisub_1500m_surge_decay.png)",
            "",
        ]
    return lines


def _surge_decay_static_dynamic(offset: float = SURGE_DECAY["offset_m"],
                                duration: float = SURGE_DECAY["duration_s"]) -> dict:
    from floatenv.analysis.linear import linearise
    from floatenv.models import build
    from floatenv.models.semisub_1500m import hold_then_release
    from floatenv.simulation import Simulation

    out = {}
    for mooring in ("static", "dynamic"):
        built = build("semisub_1500m", mooring=mooring, line_segments=SURGE_DECAY["segments"])
        sim = Simulation(built)
        try:
            if mooring == "static":
                system = linearise(sim)
                m11, k11 = system.mass[0, 0], system.stiffness[0, 0]
            hold_then_release(sim, {"surge": offset}, hold_time=SURGE_DECAY["hold_s"])
            rec = sim.run(duration, sample_every=0.5)
        finally:
            sim.close()
        x, u = rec.dof("surge"), rec.velocities[:, 0]
        energy = 0.5 * m11 * u**2 + 0.5 * k11 * x**2
        turning = [i for i in range(1, len(x) - 1)
                   if abs(x[i]) >= abs(x[i - 1]) and abs(x[i]) > abs(x[i + 1])
                   and abs(x[i]) > 0.05 * offset]
        crossings = np.where(np.diff(np.sign(x)) != 0)[0]
        period = float(2 * np.mean(np.diff(rec.time[crossings]))) if len(crossings) > 1 \
            else float("nan")
        out[mooring] = {"period_s": period,
                        "energy_at_turning_points": [float(energy[i] / energy[0])
                                                     for i in turning[:2]],
                        "trace": (rec.time, x)}
    return out


def _plot_forced(out: Path, run: dict) -> None:
    import matplotlib.pyplot as plt

    t = np.array(run["time_s"])
    fig, ax = plt.subplots(figsize=(9, 3.8))
    ax.plot(t, np.array(run["tension_N"]) / 1e6, lw=0.6, color="0.6", label="dynamic (raw)")
    ax.plot(t, np.array(run["tension_filtered_N"]) / 1e6, lw=1.4, label="dynamic, 1 Hz low-pass")
    ax.plot(t, np.array(run["tension_quasi_static_N"]) / 1e6, "--", label="quasi-static")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("fairlead tension [MN]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title("semisub_1500m line, fairlead moved 6 m at T = 11.5 s (seed 004 Fig. 16a)")
    fig.tight_layout()
    fig.savefig(out / "semisub_1500m_forced_fairlead.png", dpi=110)
    plt.close(fig)


def _plot_decay(out: Path, decay: dict) -> None:
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9, 3.8))
    for k, v in decay.items():
        t, x = v["trace"]
        ax.plot(t, x, label=f"{k} lines")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("surge [m]")
    ax.grid(alpha=0.3)
    ax.legend()
    ax.set_title("semisub_1500m surge free decay from 10 m")
    fig.tight_layout()
    fig.savefig(out / "semisub_1500m_surge_decay.png", dpi=110)
    plt.close(fig)


def _table_vs_direct(n: int = TABLE_POSES["n"], seed: int = TABLE_POSES["seed"]) -> dict:
    """Speed and accuracy of the two QuasiStaticMooring methods on semisub_1500m."""
    import time

    from floatenv.models import build
    from floatenv.simulation import Simulation

    rng = np.random.default_rng(seed)
    x, z, a = TABLE_POSES["horizontal_m"], TABLE_POSES["heave_m"], TABLE_POSES["angle_deg"]
    poses = [{"surge": rng.uniform(-x, x), "sway": rng.uniform(-x, x),
              "heave": rng.uniform(-z, z), "roll": np.radians(rng.uniform(-a, a)),
              "pitch": np.radians(rng.uniform(-a, a)), "yaw": np.radians(rng.uniform(-a, a))}
             for _ in range(n)]
    out: dict = {}
    forces = {}
    for method in ("direct", "table"):
        t0 = time.perf_counter()
        sim = Simulation(build("semisub_1500m", mooring_method=method))
        out["build_s" if method == "table" else "build_direct_s"] = time.perf_counter() - t0
        try:
            moor = sim.term("catenary")
            vals, elapsed = [], 0.0
            for pose in poses:
                sim.reset(pose)
                t0 = time.perf_counter()
                vals.append(moor.forces(sim.data))
                elapsed += time.perf_counter() - t0
            forces[method] = np.array(vals)
            out[f"{method}_us"] = 1e6 * elapsed / n
        finally:
            sim.close()
    diff = np.linalg.norm(forces["table"] - forces["direct"], axis=2)
    scale = np.linalg.norm(forces["direct"], axis=2)
    out["max_rel_diff"] = float(np.max(diff / scale))
    return out


def _fairlead_depth_for(segments, anchor_tension: float) -> float:
    """Fairlead depth [m] at which 200 t pretension gives ``anchor_tension`` [N]."""
    from scipy.optimize import brentq

    from floatenv.models.semisub_1500m import pretension_span
    from floatenv.mooring.catenary import solve_multisegment

    def excess(depth: float) -> float:
        z = 1500.0 - depth
        return solve_multisegment(pretension_span(segments, z), z,
                                  list(segments)).tension_anchor - anchor_tension

    return float(brentq(excess, 0.0, 19.0, xtol=1e-3))


def _anchor_tension_at(segments, depth: float) -> float:
    """Anchor tension [N] at 200 t pretension with the fairlead ``depth`` [m] down."""
    from floatenv.models.semisub_1500m import pretension_span
    from floatenv.mooring.catenary import solve_multisegment

    z = 1500.0 - depth
    return float(solve_multisegment(pretension_span(segments, z), z,
                                    list(segments)).tension_anchor)


def _rao_values(r, name: str) -> list[float]:
    v = r.dof(name)
    if name == "pitch":
        v = np.degrees(v)
    return [float(x) for x in v]


def _plot_restoring(out: Path, offsets, force, curve) -> None:
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    axes[0].plot(offsets, force / 1e6, "o-", label="12 lines")
    axes[0].plot(offsets, force[-1] * offsets / offsets[-1] / 1e6, "k:", label="chord")
    axes[0].set_xlabel("surge offset [m]")
    axes[0].set_ylabel("horizontal restoring force [MN]")
    axes[0].legend()
    for name in ("line_1", "line_6"):
        axes[1].plot(offsets, np.array(curve["fairlead_tension_N"][name]) / 1e6, "o-",
                     label=f"{name} fairlead")
        axes[1].plot(offsets, np.array(curve["anchor_tension_N"][name]) / 1e6, "s--",
                     label=f"{name} anchor")
    axes[1].set_xlabel("surge offset [m]")
    axes[1].set_ylabel("tension [MN]")
    axes[1].legend(fontsize=8)
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.suptitle("semisub_1500m: static mooring characteristics (seed 004 Fig. 10)")
    fig.tight_layout()
    fig.savefig(out / "semisub_1500m_restoring.png", dpi=110)
    plt.close(fig)


def _plot_rao(out: Path, fd: dict, td: dict, seed: dict) -> None:
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    n_coarse = len(PERIODS)
    for k, name in enumerate(("surge", "heave", "pitch")):
        ax = axes[k]
        for key, label in COMPOSITION_KEYS.items():
            v = np.array(_rao_values(fd[key], name))
            line, = ax.plot(FINE, v[n_coarse:], lw=1, label=f"{label} (linear)")
            if key in td:
                ax.plot(td[key].periods_s, _rao_values(td[key], name), "o",
                        color=line.get_color(), ms=5)
            ax.plot([11.5], [seed["rao_11_5"][label][name]], "*", ms=10,
                    color=line.get_color())
        ax.set_xlabel("wave period T [s]")
        ax.set_ylabel(f"{name} RAO [{'°/m' if name == 'pitch' else 'm/m'}]")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=8, title="lines: linear; dots: time domain; stars: Table 5",
                   title_fontsize=7)
    fig.suptitle("semisub_1500m RAOs, H = 6 m, head waves")
    fig.tight_layout()
    fig.savefig(out / "semisub_1500m_rao.png", dpi=110)
    plt.close(fig)


#: OC4 free-decay releases (DOF: offset [m or rad], duration [s]); surge in the full report only
OC4_RELEASES = {"heave": (1.0, 120.0), "pitch": (float(np.radians(2.0)), 160.0),
                "surge": (5.0, 400.0)}


def _oc4(out: Path, quick: bool) -> dict:
    """OC4-DeepCwind: free-decay periods against the published full-system values."""
    from floatenv.analysis.decay import free_decay
    from floatenv.analysis.linear import linearise
    from floatenv.models import build
    from floatenv.models.oc4_semi import LINE_ANGLES, SEED
    from floatenv.simulation import Simulation

    built = build("oc4_semi")
    sim = Simulation(built)
    try:
        system = linearise(sim)
        a = sim.hydro.added_mass
    finally:
        sim.close()
    lin = 2 * np.pi * np.sqrt(np.diag(system.mass) / np.diag(system.stiffness))
    cases = {k: v for k, v in OC4_RELEASES.items() if not (quick and k == "surge")}
    decays = {}
    traces = {}
    for dof, (offset, duration) in cases.items():
        r = free_decay(built, dof, offset=offset, duration=duration)
        decays[dof] = {"period_s": r.period_s, "damping_ratio": r.damping_ratio,
                       "offset": offset}
        traces[dof] = (r.record.time, r.record.dof(dof))
    _plot_oc4(out, traces)
    return {"linearised_periods_s": {n: float(lin[i]) for i, n in enumerate(DOF_NAMES)},
            "decay": decays, "published_periods_s": SEED["natural_periods_s"],
            "added_mass_kg": {"surge": float(a[0, 0]), "heave": float(a[2, 2])},
            "model": {"depth_m": float(built.depth), "plate_cd": float(built.params["plate_cd"]),
                      "n_lines": len(LINE_ANGLES)}}



def _oc4_prose(res: dict) -> list[str]:
    from floatenv.models.oc4_semi import SEED

    pub, lin, decays = res["published_periods_s"], res["linearised_periods_s"], res["decay"]
    a, wamit, mod = res["added_mass_kg"], SEED["added_mass_wamit_kg"], res["model"]
    lines = [
        f"## oc4_semi — OC4-DeepCwind semi-submersible (NREL 5 MW), {mod['depth_m']:.0f} m "
        "water",
        "",
        f"Definition: {SEED['source']}. Strip theory (no BEM database), base columns as heave "
        f"plates (axial added mass ρD³/3, Cd {mod['plate_cd']:g}), {mod['n_lines']} "
        "quasi-static catenary lines, turbine as rigid masses. Published natural periods: "
        f"{SEED['natural_periods_source']}.",
        "",
        "| DOF | published [s] | free decay [s] | error | linearised [s] | error | "
        "decay damping ratio |",
        "|---|---|---|---|---|---|---|",
    ]
    for n in DOF_NAMES[:5]:
        d = decays.get(n)
        dcell = (f"{d['period_s']:.2f} | {pct(rel(d['period_s'], pub[n]))}" if d
                 else "— | —")
        zcell = f"{d['damping_ratio']:.3f}" if d else "—"
        lines.append(f"| {n} | {pub[n]:.1f} | {dcell} | {lin[n]:.2f} | "
                     f"{pct(rel(lin[n], pub[n]))} | {zcell} |")
    surge_over = a["surge"] > wamit["surge"]
    releases = ", ".join(
        f"{n} {np.degrees(off):.0f}°" if n == "pitch" else f"{n} {off:.0f} m"
        for n, (off, _) in OC4_RELEASES.items())
    lines += [
        "",
        f"Added mass (strip): surge {a['surge'] / 1e6:.2f}·10⁶ kg against WAMIT's "
        f"{wamit['surge'] / 1e6:.2f}·10⁶ kg"
        + (" — the 2-D Ca of the columns overstates the 3-D added mass of squat, closely "
           "spaced columns" if surge_over else "")
        + (", hence the long surge period" if surge_over and "surge" in decays
           and decays["surge"]["period_s"] > pub["surge"] else "")
        + f"; heave {a['heave'] / 1e6:.2f}·10⁶ kg against {wamit['heave'] / 1e6:.2f}·10⁶ kg. "
        f"Releases: {releases} (surge in the full report only). Nothing was tuned to the "
        "published periods.",
        "",
        "![OC4 decay](oc4_semi_decay.png)",
        "",
    ]
    return lines


def _plot_oc4(out: Path, traces: dict) -> None:
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(traces), figsize=(4.5 * len(traces), 3.6))
    for ax, (dof, (t, x)) in zip(np.atleast_1d(axes), traces.items(), strict=True):
        ax.plot(t, np.degrees(x) if dof == "pitch" else x)
        ax.set_xlabel("time [s]")
        ax.set_ylabel(f"{dof} [{'deg' if dof == 'pitch' else 'm'}]")
        ax.grid(alpha=0.3)
    fig.suptitle("oc4_semi free decay (still water)")
    fig.tight_layout()
    fig.savefig(out / "oc4_semi_decay.png", dpi=110)
    plt.close(fig)


# ------------------------------------------------------------- strip vs potential flow
#: free-decay DOFs and RAO DOFs of the strip-versus-potential comparison
STRIP_VS_POTENTIAL_DECAY = ("heave", "roll", "pitch")
STRIP_VS_POTENTIAL_RAO = ("surge", "heave", "pitch")
#: wave periods of the comparison per model: seed 004's, and OC4's 6–12 s band (no published
#: RAO in the OC4 definition)
STRIP_VS_POTENTIAL_PERIODS = {"semisub_1500m": tuple(PERIODS.tolist()),
                              "oc4_semi": (6.0, 9.0, 12.0)}


def strip_vs_potential(name: str = "semisub_1500m") -> dict:
    """``name`` with strip theory and with its BEM database, side by side: free-decay
    periods, frequency-domain RAOs (the linear solver; potential flow adds A(ω) − A∞ and
    B(ω)) and the diagonal added mass.

    Added mass of the whole hull in the joint coordinates: strip A = M_strip − M_potential + A∞
    + A_M (the potential path zeroes the Ca of the BEM's members, so M_potential = M_rigid + A∞
    + A_M, A_M the strip added mass of the members outside the BEM mesh: oc4_semi's pontoons
    and braces, none on semisub_1500m); potential A(ω) + A_M at each period, at the lowest BEM
    frequency, and A∞ + A_M.  Empty when no database is shipped."""
    import importlib

    from floatenv.analysis.decay import free_decay
    from floatenv.analysis.linear import linearise
    from floatenv.analysis.rao import rao_frequency_domain
    from floatenv.hydrodynamics.shipped import database_path
    from floatenv.models import build
    from floatenv.simulation import Simulation

    if not database_path(name).exists():
        return {}
    model = importlib.import_module(f"floatenv.models.{name}")
    omegas = np.asarray(model.BEM_OMEGAS, float)
    periods = np.asarray(STRIP_VS_POTENTIAL_PERIODS[name])
    res: dict = {"model": name, "periods_s": periods.tolist(), "decay_s": {}, "rao": {},
                 "bem": {"panel_m": model.BEM_RESOLUTION, "n_frequencies": len(omegas),
                         "omega_min_rad_s": float(omegas[0]),
                         "omega_max_rad_s": float(omegas[-1])}}
    mass = {}
    for hydro in ("strip", "potential"):
        built = build(name, hydrodynamics=hydro)
        res["decay_s"][hydro] = {d: free_decay(built, d).period_s
                                 for d in STRIP_VS_POTENTIAL_DECAY}
        fd = rao_frequency_domain(built, periods)
        res["rao"][hydro] = {n: _rao_values(fd, n) for n in STRIP_VS_POTENTIAL_RAO}
        sim = Simulation(built)
        try:
            system = linearise(sim)
            mass[hydro] = system.mass
            axes = np.asarray(system.axes)
            if hydro == "potential":
                term = sim.term("potential")
                ix = np.ix_(axes, axes)
                a_morison = sim.term("hydro").added_mass[ix]  # members outside the mesh
                a_inf = term.added_mass[ix] + a_morison
                a_bem = [term.frequency_terms(w, 0.0)[0][ix] + a_morison
                         for w in (*(2 * np.pi / periods), omegas[0])]
        finally:
            sim.close()
    a_strip = mass["strip"] - mass["potential"] + a_inf
    res["added_mass"] = {"dofs": [DOF_NAMES[i] for i in axes],
                         "strip": np.diag(a_strip).tolist(), "bem_inf": np.diag(a_inf).tolist(),
                         "bem": [np.diag(a).tolist() for a in a_bem[:-1]],
                         "bem_lowest": np.diag(a_bem[-1]).tolist(),
                         "morison": np.diag(a_morison).tolist()}
    return res


def strip_vs_potential_prose(res: dict) -> list[str]:
    """Markdown of :func:`strip_vs_potential`: against seed 004's Table 5 (semisub_1500m) or
    the OC4 published periods and WAMIT added mass (oc4_semi)."""
    if not res:
        return []
    name, bem, periods = res["model"], res["bem"], res["periods_s"]
    published, table5, wamit = _published(name)
    lines = [f"### {name}: strip theory and potential flow side by side", "",
             f"Potential flow: the shipped Capytaine database ({bem['panel_m']:g} m panels, one "
             f"closed hull mesh, a lid against irregular frequencies, {bem['n_frequencies']} "
             f"frequencies {bem['omega_min_rad_s']:g}–{bem['omega_max_rad_s']:g} rad/s; its "
             "mesh and physics checks pass, tests/test_shipped_bem.py), with the members' "
             "Morison drag kept and the Ca of those in the mesh set to zero"
             + ("; the pontoons and braces (D 1.6 m) are not in the mesh and stay Morison "
                "members with Froude–Krylov force and Ca = 1 (their strip added mass is in the "
                "BEM columns below)" if any(res["added_mass"].get("morison", ())) else "")
             + ".  Strip: Morison + Froude–Krylov members, no radiation damping.  Both with "
             "quasi-static lines.", "",
             "| free-decay period [s] | strip | potential | potential vs strip |"
             + (" published |" if published else ""),
             "|---|---|---|---|" + ("---|" if published else "")]
    for d in STRIP_VS_POTENTIAL_DECAY:
        s, p = res["decay_s"]["strip"][d], res["decay_s"]["potential"][d]
        pub = ""
        if published:
            pub = (f" {published[d]:.1f} (strip {pct(rel(s, published[d]))}, potential "
                   f"{pct(rel(p, published[d]))}) |")
        lines.append(f"| {d} | {s:.2f} | {p:.2f} | {pct(rel(p, s))} |{pub}")
    lines += ["", "RAOs (frequency domain; surge and heave m/m, pitch deg/m)"
              + (f", Table 5 at {table5['period_s']:g} s (original lines; in brackets: "
                 "against Table 5):" if table5 else ":"), "",
              "| DOF | T [s] | Table 5 | strip | potential |" if table5 else
              "| DOF | T [s] | strip | potential |",
              "|---|---|---|---|---|" if table5 else "|---|---|---|---|"]
    at = int(np.argmin(np.abs(np.asarray(periods) - table5["period_s"]))) if table5 else -1
    for n in STRIP_VS_POTENTIAL_RAO:
        for i, t in enumerate(periods):
            cells = [f"{res['rao'][h][n][i]:.3f}"
                     + (f" ({pct(rel(res['rao'][h][n][i], table5[n]))})" if i == at else "")
                     for h in ("strip", "potential")]
            seed = (f" {table5[n]:.3f} |" if i == at else " — |") if table5 else ""
            lines.append(f"| {n} | {t:.1f} |{seed} {cells[0]} | {cells[1]} |")
    am = res["added_mass"]
    lines += ["", "Diagonal added mass (joint coordinates; kg, kg·m²): strip theory (constant) "
              "and the BEM's A(ω) at the RAO periods, at its lowest frequency and A∞"
              + (" (WAMIT: the OC4 definition's)" if wamit else "") + ":", "",
              "| DOF | strip | " + " | ".join(f"BEM {t:.1f} s" for t in periods)
              + f" | BEM {bem['omega_min_rad_s']:g} rad/s | BEM A∞ |"
              + (" WAMIT |" if wamit else ""),
              "|---|---|" + "---|" * (len(periods) + 2) + ("---|" if wamit else "")]
    for j, n in enumerate(am["dofs"]):
        lines.append(f"| {n} | {am['strip'][j]:.3g} | "
                     + " | ".join(f"{a[j]:.3g}" for a in am["bem"])
                     + f" | {am['bem_lowest'][j]:.3g} | {am['bem_inf'][j]:.3g} |"
                     + (f" {wamit[n]:.3g} |" if wamit and n in wamit else
                        " — |" if wamit else ""))
    k = am["dofs"].index("heave")
    heave = {h: res["decay_s"][h]["heave"] for h in ("strip", "potential")}
    lines += ["", f"Strip theory's heave added mass is "
              f"{pct(rel(am['strip'][k], am['bem'][0][k]))} against the BEM's at "
              f"{periods[0]:.1f} s (a sum of the members' Ca, blind to the members' "
              "interaction and to the free surface), and its heave decay period "
              f"{pct(rel(heave['strip'], heave['potential']))} against potential flow's.", ""]
    return lines


def _published(name: str) -> tuple[dict | None, dict | None, dict | None]:
    """(published natural periods [s], Table 5 RAOs with their period, WAMIT added mass [kg])
    of ``name``, each None where the source gives none."""
    if name == "oc4_semi":
        from floatenv.models.oc4_semi import SEED

        return SEED["natural_periods_s"], None, SEED["added_mass_wamit_kg"]
    from floatenv.models.semisub_1500m import SEED

    return None, {"period_s": SEED["wave_periods_s"][0], **SEED["rao_11_5"]["original"]}, None
