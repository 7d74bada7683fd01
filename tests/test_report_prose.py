"""The validation report's prose reads from its results (issue 18, item 5).

Each report section renders its markdown from a results dict alone (``prose(results)``).  These
tests render it from small synthetic results and check that every number in the text comes
from those results or from a named published constant:

* *traceability*: the results' floats are perturbed (several random draws); a number in the
  text that changes with them comes from the results; one that does not must equal a result
  or a named constant at its printed precision, or be part of a formula listed below;
* *direction*: a result is changed on purpose and the sentence that quotes it follows (value
  and wording, e.g. "surge +1.5 %", "heave and pitch within 0.4 %");
* *the check can fail*: a sentence with a typed-in number is caught.
"""

from __future__ import annotations

import copy
import difflib
import re
from collections.abc import Callable, Iterable
from typing import Any

import numpy as np
import pytest

#: formulas and names whose digits are not values (stripped before the scan)
FORMULAS = (
    "2π", "(2/π)", "½", "²", "³", "√((M+A)/C)", "√(1−ζ²)", "(2 A55)", "1e-4", "1 / 2 half-cycles",
    "4 σ", "8 k cos²60° = 2k", "8 k sin²60°/2 = 3k", "+5 T0/L", "(2/3) K", "(3/2) K", "= 3/2",
    "with 3/2", "with 2/3", "NREL 5 MW", "D³/3", "2πt/",
)
#: citations: tables, figures, sections, equations, seed numbers, report ids
CITATION = re.compile(
    r"(Tables?|Figs?\.|Figures?|sections?|§|eq\.|Eqns?|seed|OC|Phase|OMAE|NREL/TP-|"
    r"forums\.nrel\.gov/t/)\s*[\d.()\-–a-z, ]*?(?=[\s,;:)|]|$)", re.IGNORECASE)
#: a year after an author's name ("after Shi 2011", "Jonkman 2010", "(2014)")
YEAR = re.compile(r"(?<=[A-Za-z] )(?:19|20)\d\d\b|\((?:19|20)\d\d\)")
NUMBER = re.compile(r"(?<![\w.·/])[-−+]?\d+(?:\.\d+)?(?:e[-+]?\d+)?(?![\w])")


def _strip(text: str, strings: Iterable[str]) -> str:
    text = re.sub(r"`[^`]*`", " ", text)  # code: commands, parameters, file names
    text = re.sub(r"!\[[^\]]*\]\([^)]*\)", " ", text)  # images
    text = re.sub(r"^\| \d+ \|", "|", text)  # a table's row number (case 1, 2, ...)
    for s in sorted(set(strings), key=len, reverse=True):  # quoted source strings
        if s:
            text = text.replace(s, " ")
    for f in sorted(FORMULAS, key=len, reverse=True):
        text = text.replace(f, " ")
    text = CITATION.sub(" ", text)
    return YEAR.sub(" ", text)


def numbers(text: str, strings: Iterable[str] = ()) -> list[str]:
    """Number tokens of ``text`` outside code, images, citations, formulas and ``strings``."""
    return NUMBER.findall(_strip(text, strings))


def _value(token: str) -> float:
    return float(token.replace("−", "-"))


def _resolution(token: str) -> float:
    mant = token.split("e")[0]
    dec = len(mant.split(".")[1]) if "." in mant else 0
    exp = int(token.split("e")[1]) if "e" in token else 0
    return 10.0 ** (exp - dec)


def leaves(obj: Any) -> Iterable[Any]:
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from leaves(k)
            yield from leaves(v)
    elif isinstance(obj, (list, tuple, np.ndarray)):
        for v in obj:
            yield from leaves(v)
    else:
        yield obj


def numeric(obj: Any) -> np.ndarray:
    out = []
    for v in leaves(obj):
        if isinstance(v, (int, float, np.integer, np.floating)) and not isinstance(v, bool):
            out.append(float(v))
        elif isinstance(v, str) and re.fullmatch(r"[-+]?\d+(\.\d*)?(e[-+]?\d+)?", v):
            out.append(float(v))  # a number as a dict key ("1.00")
    return np.array(out)


def strings(obj: Any) -> list[str]:
    """Quoted texts (sources, titles) among the values of ``obj``: sentences, not keys."""
    return [v for v in leaves(obj) if isinstance(v, str) and " " in v and len(v) > 15]


SCALES = np.array([1.0, 100.0, 1e-3, 1e-6, 1e3, 1e-9])


def matches(token: str, values: np.ndarray) -> bool:
    """``token`` equals one of ``values`` (times a unit scale, either sign) at its precision."""
    if values.size == 0:
        return False
    x, res = abs(_value(token)), _resolution(token)
    cand = np.abs(np.outer(values, SCALES)).ravel()
    return bool(np.any(np.abs(cand - x) <= 0.5 * res * (1 + 1e-9) + 1e-12 * x))


#: results that identify a case (looked up in the seeds' tables), not perturbed
IDENTIFIERS = {"ratio"}


def perturbed(results: Any, rng: np.random.Generator) -> Any:
    """A copy of ``results`` with every float (not int, not bool) scaled by 1 ± 5–20 %."""
    if isinstance(results, dict):
        return {k: v if k in IDENTIFIERS else perturbed(v, rng) for k, v in results.items()}
    if isinstance(results, list):
        return [perturbed(v, rng) for v in results]
    if isinstance(results, tuple):
        return tuple(perturbed(v, rng) for v in results)
    if isinstance(results, np.ndarray):
        return results * (1 + rng.uniform(0.05, 0.2, results.shape))
    if isinstance(results, float):
        return results * (1 + rng.choice([-1, 1]) * rng.uniform(0.05, 0.2))
    return results


def fixed(results: Any) -> Any:
    """The results that :func:`perturbed` leaves alone (ints, identifiers, numeric keys)."""
    if isinstance(results, dict):
        return [*results.keys(), *(v if k in IDENTIFIERS else fixed(v)
                                   for k, v in results.items())]
    if isinstance(results, (list, tuple)):
        return [fixed(v) for v in results]
    if isinstance(results, (float, np.floating, np.ndarray)):
        return []
    return results


def _words(line: str, strip: Iterable[str]) -> list[str]:
    """Words and number tokens of a line (after :func:`_strip`), in order."""
    text, out, last = _strip(line, strip), [], 0
    for m in NUMBER.finditer(text):
        out += text[last:m.start()].split() + [m.group()]
        last = m.end()
    return out + text[last:].split()


def untraced(render: Callable[[Any], list[str]], results: Any, constants: Any,
             draws: int = 3, seed: int = 0) -> list[tuple[str, str]]:
    """(number, line) pairs of the rendered prose that come from neither the results nor the
    constants (see the module docstring).  Lines of the perturbed renders are aligned word by
    word, so a wording chosen from a value ("within" / "off by") does not hide the numbers."""
    rng = np.random.default_rng(seed)
    quoted = strings(constants) + strings(results)
    base = render(results)
    others = [render(perturbed(copy.deepcopy(results), rng)) for _ in range(draws)]
    # a float result that the perturbation leaves unchanged in the text is not traced by it:
    # only constants and unperturbed results (counts, identifiers) may match directly
    known = np.concatenate([numeric(fixed(results)), numeric(constants)])
    is_number = re.compile(NUMBER.pattern + "$")
    bad = []
    for i, line in enumerate(base):
        words = _words(line, quoted)
        changed = [False] * len(words)
        for other in others:
            if len(other) != len(base):
                continue
            owords = _words(other[i], quoted)
            a = ["#" if is_number.match(w) else w for w in words]
            b = ["#" if is_number.match(w) else w for w in owords]
            for blk in difflib.SequenceMatcher(None, a, b, autojunk=False).get_matching_blocks():
                for k in range(blk.size):
                    if a[blk.a + k] == "#" and words[blk.a + k] != owords[blk.b + k]:
                        changed[blk.a + k] = True
        bad += [(w, line) for w, c in zip(words, changed, strict=True)
                if is_number.match(w) and not c and not matches(w, known)]
    return bad


# ------------------------------------------------------------------ synthetic results
def _u(rng: np.random.Generator, lo: float, hi: float, n: int | None = None):
    if n is None:
        return float(rng.uniform(lo, hi))
    return [float(v) for v in rng.uniform(lo, hi, n)]


def semisub_results(seed: int = 1) -> dict:
    """Synthetic results of ``sections/semisubs.py`` (the structure of the real ones)."""
    from floatenv.analysis.sections.semisubs import (
        COMPOSITION_KEYS,
        FINE,
        PERIODS,
        STRIP_VS_POTENTIAL_PERIODS,
    )
    from floatenv.hydrodynamics.spec import DOF_NAMES

    rng = np.random.default_rng(seed)
    u = lambda lo, hi, n=None: _u(rng, lo, hi, n)  # noqa: E731
    keys = list(COMPOSITION_KEYS)
    offsets = [5.0 * i for i in range(11)]
    force = [0.0] + sorted(u(1e5, 4.2e6, 10))
    rao = {"original": (0.44, 0.31, 0.72), "a": (0.43, 0.30, 0.70), "b": (0.45, 0.32, 0.74)}
    res = {
        "model": {"tonnage_t": 51465.3, "draft_m": 19.0, "depth_m": 1500.0,
                  "fairlead_depth_m": 19.0, "n_lines": 12, "line_length_m": 4300.0,
                  "pretension_t": u(190, 210), "kg_table1_m": 24.26, "kg_m": 20.0,
                  "column_x_m": 54.83, "mass_kg": u(4.5e7, 5.0e7)},
        "displacement_t": u(5.1e4, 5.2e4), "mass_t": u(4.5e4, 5.0e4),
        "c55_kg_24_26": -u(1e8, 1e9),
        "natural_periods_s": {n: u(5, 200) for n in DOF_NAMES},
        "stiffness_diag": [u(5e4, 9e4), u(5e4, 9e4), u(2e6, 4e6), u(1e9, 3e9), u(1e9, 3e9),
                           u(1e8, 1e9)],
        "mass_diag": [u(6e7, 8e7), u(6e7, 8e7), u(9e7, 1.3e8), u(6e10, 8e10), u(6e10, 8e10),
                      u(8e10, 1e11)],
        "periods_s": PERIODS.tolist(),
        "excitation_amplitude": [u(1e6, 1e7, 6) for _ in PERIODS],
        "impedance": [u(1e6, 3e7, 6) for _ in PERIODS],
        "heave_force_fine": {"periods_s": FINE.tolist(), "F3": u(1e5, 1e7, len(FINE))},
        "restoring": {"offsets_m": offsets, "force_N": force,
                      "max_deviation_from_linear": u(0.001, 0.05),
                      "stiffness_first_last_N_per_m": [u(6e4, 8e4), u(9e4, 1.2e5)],
                      "line_1_tension_N": u(1e6, 2e6, 11), "line_6_tension_N": u(2e6, 4e6, 11)},
        "table_vs_direct": {"build_s": u(0.5, 3), "table_us": u(10, 90), "direct_us": u(100, 900),
                            "max_rel_diff": u(1e-5, 1e-3)},
        "anchor": {k: {"span_m": u(3000, 4000), "anchor_N": u(1.0e6, 1.7e6),
                       "V_N": u(1e6, 2e6) + (1e6 if k == "a" else 0.0),
                       "grounded_m": u(100, 900), "heave_equilibrium_m": h}
                   for k, h in zip(keys, (u(-0.1, 0.1), -u(0.5, 0.7), u(0.2, 0.3)), strict=True)},
        "fairlead_depth_matching_seed_anchor_tension_m": {
            "original": {"depth_m": u(2, 5), "anchor_N": 1.60764e6 * (1 + u(-5e-4, 5e-4))},
            "a": {"depth_m": u(2, 5), "anchor_N": 1.10279e6 * (1 + u(-5e-4, 5e-4))}},
        "rao_frequency": {k: {n: [v * (1 + u(-0.01, 0.01)), u(0.5, 0.8), v * u(0.8, 1.2)]
                              for n, v in zip(("surge", "heave", "pitch"), rao[k], strict=True)}
                          for k in keys},
        "rao_time": {k: {"periods_s": PERIODS.tolist(),
                         **{n: [v * u(0.97, 1.03), u(0.5, 0.8), u(0.5, 0.8)]
                            for n, v in zip(("surge", "heave", "pitch"), rao[k], strict=True)}}
                     for k in keys},
        "dynamic": {
            "forced_fairlead": {n: {"segments": [int(n / 3), int(n / 2), n - int(n / 3)
                                                 - int(n / 2)],
                                    "timestep_s": u(1e-5, 1e-4), "quasi_static_N": u(1e4, 1e5),
                                    "dynamic_N": u(1e5, 1e6), "ratio": u(5, 7),
                                    "ratio_raw": u(6, 9)} for n in (24, 48)},
            "surge_decay": {"static": {"period_s": u(100, 150),
                                       "energy_at_turning_points": [u(0.8, 1.0), u(0.6, 0.8)]},
                            "dynamic": {"period_s": u(100, 150),
                                        "energy_at_turning_points": [u(0.2, 0.4), u(0.1, 0.2)]}},
        },
        "oc4_semi": {
            "linearised_periods_s": {n: u(10, 120) for n in DOF_NAMES},
            "decay": {n: {"period_s": u(10, 120), "damping_ratio": u(0.01, 0.1),
                          "offset": o} for n, o in (("heave", 1.0), ("pitch", 0.0349),
                                                    ("surge", 5.0))},
            "published_periods_s": {n: u(10, 120) for n in DOF_NAMES},
            "added_mass_kg": {"surge": u(7e6, 9e6), "heave": u(1.3e7, 1.6e7)},
            "model": {"depth_m": 200.0, "plate_cd": 4.8, "n_lines": 3},
        },
        "strip_vs_potential": {name: {
            "model": name, "periods_s": list(periods),
            "bem": {"panel_m": 3.0, "n_frequencies": 63, "omega_min_rad_s": 0.05,
                    "omega_max_rad_s": 1.6},
            "decay_s": {h: {d: u(15, 60) for d in ("heave", "roll", "pitch")}
                        for h in ("strip", "potential")},
            "rao": {h: {n: u(0.1, 1.0, len(periods)) for n in ("surge", "heave", "pitch")}
                    for h in ("strip", "potential")},
            "added_mass": {"dofs": list(DOF_NAMES), "strip": u(1e7, 1e11, 6),
                           "bem_inf": u(1e7, 1e11, 6), "bem_lowest": u(1e7, 1e11, 6),
                           "bem": [u(1e7, 1e11, 6) for _ in periods]},
        } for name, periods in STRIP_VS_POTENTIAL_PERIODS.items()},
    }
    return res


def semisub_constants() -> list:
    from floatenv.analysis.sections import semisubs
    from floatenv.models import oc4_semi, semisub_1500m

    return [semisub_1500m.SEED, oc4_semi.SEED, semisubs.DYNAMIC_LINE_RAO_11_5,
            semisubs.FORCED_FAIRLEAD, semisubs.SURGE_DECAY,
            semisubs.TABLE_POSES, semisubs.PERIODS.tolist(), semisubs.OC4_RELEASES,
            # derived from the named constants alone
            semisubs.table5_spread()]


def _render_semisubs(res: dict) -> list[str]:
    from floatenv.analysis.sections.semisubs import prose

    return prose(res)


@pytest.mark.parametrize("quick", [False, True])
def test_semisubs_prose_numbers_come_from_results(quick):
    res = semisub_results()
    if quick:  # what the quick report computes
        res["rao_time"] = {"original": res["rao_time"]["original"]}
        del res["dynamic"]["surge_decay"], res["dynamic"]["forced_fairlead"][48]
        del res["oc4_semi"]["decay"]["surge"]
    bad = untraced(_render_semisubs, res, semisub_constants())
    assert not bad, "\n".join(f"{t!r} in: {line}" for t, line in bad)


def report_inputs(seed: int = 2, bem: bool = True) -> dict:
    """Synthetic ``results["report_prose"]`` of :func:`floatenv.analysis.report.write_report`."""
    from floatenv.models.spar_heaveplate import SEED
    from floatenv.models.swath_usv import SEED as SWATH

    rng = np.random.default_rng(seed)
    u = lambda lo, hi, n=None: _u(rng, lo, hi, n)  # noqa: E731
    periods = SEED["rao_periods_s"]
    ratios = SEED["plate_ratio"]
    n = len(periods)

    def sweep() -> dict:
        return {"values": sorted(u(0.1, 0.4, 4)), "heave_peak": u(1, 5, 4),
                "heave_at": [3.1 * (1 + u(-0.001, 0.001)) for _ in range(4)],
                "pitch_peak": u(1, 9, 4), "pitch_at": sorted(u(1, 7, 4))}

    rao = []
    for i, r in enumerate(ratios):
        c = {"ratio": r, "peak_heave": u(1, 5), "peak_heave_period_s": 2.25,
             "fine_peak_heave": u(5, 9), "fine_peak_period_s": u(2.1, 2.4),
             "surge_last": u(0.86, 0.99), "pitch_max": 0.3 - 0.02 * i,
             "pitch_first_last": sorted(u(0.05, 0.3, 2))}
        if r in (1.00, 2.00):
            c["td_fd"] = {"heave": u(0, 0.05), "surge": u(0, 0.05), "pitch": u(0, 0.05),
                          "resonance": u(0, 0.05), "resonance_period_s": 2.25}
        rao.append(c)
    cases = [list(c) for c in SWATH["table_4_3"]]
    swath = {
        "model": {"loa_m": 1.0, "boa_m": 0.907, "draft_m": 0.187, "mass_kg": 19.0, "lcg_m": 0.503,
                  "vcg_m": u(-0.05, -0.03), "pitch_gyradius_m": u(0.25, 0.35), "scale": 6.0,
                  "rho": 1000.0, "depth_m": 1.22, "damping_ratio": 0.05,
                  "waterplane_area": u(0.02, 0.05), "gm_long": u(0.1, 0.5)},
        "cases": cases, "linear_heave": u(0.1, 3, len(cases)),
        "linear_pitch": u(0.1, 3, len(cases)),
        "heave_period_s": u(1.5, 2.5), "pitch_period_s": u(1.5, 2.5),
        "heave_zeta": u(0.04, 0.06), "pitch_zeta": u(0.04, 0.06),
        "a55": u(1.0, 1.5), "mass": 19.0, "pitch_cancellation_ratio": u(3.5, 4.5),
        "viscous": [{"heave": u(0.1, 2), "pitch": u(0.1, 2)} for _ in cases],
        "grid": [0.5, 8.0, 151], "gyradius": sweep(), "vcg": sweep(),
    }
    if bem:
        swath["bem"] = {
            "heave": u(1, 30, len(cases)), "pitch": u(1, 30, len(cases)),
            "viscous": [{"heave": u(0.1, 0.9), "pitch": u(0.1, 0.9)} for _ in cases],
            "heave_period_s": u(1.8, 2.0), "pitch_period_s": u(1.8, 2.0),
            "heave_zeta": u(1e-4, 1e-3), "pitch_zeta": u(1e-4, 1e-3),
            "b_zero_omega": {"heave": u(3.4, 3.6), "pitch": u(3.9, 4.1)},
            "b_sign_change": {"heave": False, "pitch": True}, "fine_heave_peak": u(20, 40),
            "gyradius": sweep(), "vcg": sweep()}
    strip_vs_bem = {}
    if bem:
        strip_vs_bem = {"periods_s": periods, "n_panels": 1234, "heave_period_s": 2.21,
                        "plate_ratio": 1.0,
                        "a33_kg": u(4, 5), "a33_formula_kg": u(4, 5),
                        **{f"{d}_{p}": u(0.01, 3, n) for d in ("heave", "surge", "pitch")
                           for p in ("strip", "bem")},
                        "pitch_max_rel_diff": u(0.05, 0.12)}
    return {
        "quick": True,
        "spar": {"model": {"rho": 1025.0, "mass_kg": 57.0, "diameter_m": 0.25, "gm_m": 0.0695,
                           "draft_m": u(1.1, 1.2), "kg_m": u(0.45, 0.55),
                           "mass_at_printed_draft_kg": u(54, 56), "c33": u(480, 500),
                           "pitch_gyradius_m": u(0.4, 0.45)},
                 "added_mass_kg": [a * u(0.95, 1.05) for a in SEED["added_mass_table1_kg"]],
                 "decays": [{"ratio": r, "heave_period_s": u(2, 3),
                             "heave_damping_ratio": u(0.03, 0.16), "pitch_period_s": u(4, 4.3)}
                            for r in ratios],
                 "rao": rao, "periods_s": periods},
        "strip_vs_bem": strip_vs_bem,
        "swath": swath,
    }


def report_constants() -> list:
    from floatenv.analysis import report
    from floatenv.models import spar_heaveplate, swath_usv

    return [spar_heaveplate.SEED, swath_usv.SEED, report.SPAR_TABLE2_PRINTED,
            report.SWATH_TABLE_4_1, report.POTENTIAL_TD_FD_TOL, report.SWATH_GRID]


def _render_report(res: dict) -> list[str]:
    from floatenv.analysis.report import prose

    return prose(res)


@pytest.mark.parametrize("bem", [True, False])
def test_report_builtin_prose_numbers_come_from_results(bem):
    bad = untraced(_render_report, report_inputs(bem=bem), report_constants())
    assert not bad, "\n".join(f"{t!r} in: {line}" for t, line in bad)


def otec_results(seed: int = 3) -> dict:
    """Synthetic results of ``sections/otec_spar.py``."""
    from floatenv.analysis.sections.otec_spar import _model_numbers

    rng = np.random.default_rng(seed)
    u = lambda lo, hi, n=None: _u(rng, lo, hi, n)  # noqa: E731
    dofs = ("surge", "heave", "pitch")

    def decay(lo, hi):
        return {d: {"period_s": u(lo, hi), "natural_period_s": u(lo, hi),
                    "damping_ratio": u(0.01, 0.06)} for d in ("heave", "pitch")}

    def mooring_row(k):
        return {"k": k, "K33": u(1e6, 1e7), "K11": u(1e5, 1e6), "heave_s": u(5, 20),
                "surge_s": u(40, 130)}

    amp = {cwp: {d: {"mean_amplitude": u(0.1, 2), "std": u(0.1, 2)} for d in dofs}
           for cwp in ("false", "true")}
    return {
        "flume": decay(1.3, 1.5), "flume_no_pretension": decay(1.5, 1.6),
        "froude": decay(17, 20),
        "table8": {lab: {cwp: {d: {"period_s": u(15, 130)} for d in dofs}
                         for cwp in ("false", "true")} for lab in ("fitted", "printed")},
        "mooring": {"mass": u(5e7, 6e7), "A33": u(1e6, 1e7), "A11_0": u(5e7, 6e7),
                    "C33": u(8e6, 9e6), "printed": mooring_row(1114.75e3),
                    "fitted": mooring_row(1.04e5), "k_for_table8_surge": u(1.0e5, 1.1e5)},
        "operating": {"hs": 5.9, "tp": 11.1, "duration_s": 1200.0, "seed": 1,
                      "hs_simulated": u(5.5, 6.2), "hs_spectrum": u(5.5, 6.2),
                      "tp_peak": u(10, 12), "hs_fit": u(5.5, 6.2), "tp_simulated": u(10, 12),
                      "energy_band_s": [u(7.5, 8.5), u(13.5, 14.5)], **amp,
                      "reduction": {"surge": -u(0.1, 0.3), "heave": u(0.01, 0.1),
                                    "pitch": u(0.1, 0.3)},
                      "reduction_std": {d: u(-0.3, 0.3) for d in dofs}},
        "rao_bound": {"band_fraction": u(0.3, 0.6), "rao_reduction": 0.5,
                      "max_reduction": u(0.5, 0.7), "band_s": [10.0, 24.0]},
        "mesh": {"resolution": [6.0, 4.5, 3.0], "n_panels": [412, 716, 1140],
                 "omegas": [0.3, 0.6, 0.9], **{q: u(0.005, 0.02, 2)
                                               for q in ("A33", "B33", "A11", "A55")}},
        "heave_inertia_increase": u(0.03, 0.07),
        "model": _model_numbers(), "quick": True,
    }


def otec_constants() -> list:
    from floatenv.analysis.sections import otec_spar
    from floatenv.models import otec_spar as otec

    return [otec.SEED, otec_spar.SEED001_QUOTED, otec_spar.OPERATING]


def _render_otec(res: dict) -> list[str]:
    from floatenv.analysis.sections.otec_spar import prose

    return prose(res)


def test_otec_prose_numbers_come_from_results():
    bad = untraced(_render_otec, otec_results(), otec_constants())
    assert not bad, "\n".join(f"{t!r} in: {line}" for t, line in bad)


def fullscale_results(seed: int = 4, mesh: bool = True) -> dict:
    """Synthetic results of ``sections/fullscale_spars.py``."""
    from floatenv.analysis.sections.fullscale_spars import JONSWAP, PAIRS

    rng = np.random.default_rng(seed)
    u = lambda lo, hi, n=None: _u(rng, lo, hi, n)  # noqa: E731

    def rao(periods):
        return {"periods_s": periods, **{d: {"time": u(0.1, 1, len(periods)),
                                             "frequency": u(0.1, 1, len(periods)),
                                             "relative_error": u(0, 0.03, len(periods))}
                                         for d in ("heave", "pitch")}}

    res = {
        "quick": True,
        "deepcwind_decay_s": {h: {"heave": u(25, 30), "pitch": u(28, 33)}
                              for h in ("strip", "potential")},
        "deepcwind_kg_m": u(41, 42), "bem_panel_m": 2.0,
        "ogilvie": {name: {f"{i}-{j}": {"band_rad_s": sorted(u(0.1, 3, 2)),
                                        "n_frequencies": 20, "t_max_s": u(20, 200),
                                        "B_rms_error": u(0, 0.02), "A_rms_error": u(0, 0.05)}
                           for i, j in PAIRS} for name in ("deepcwind_spar", "oc3_hywind")},
        "mesh_file": "mesh_convergence.json",
        "rao": {"oc3_hywind": rao([10.0, 20.0])},
        "radiation": {"duration_s": 600.0, "sea": dict(JONSWAP), "seed": 1,
                      "wall_s": {"convolution": u(10, 90), "state_space": u(10, 90)},
                      **{d: {"rms_convolution": u(0.1, 1), "rms_state_space": u(0.1, 1),
                             "rms_difference": u(0, 0.02)} for d in ("heave", "pitch")}},
        "radiation_cost": {"length_s": [50.0, 400.0], "convolution_us": sorted(u(10, 900, 2)),
                           "state_space_us": [u(5, 6), u(5, 6)], "states": [12, 14]},
    }
    if mesh:
        res["mesh_convergence"] = {"resolution": [4.0, 3.0, 2.0, 1.5],
                                   "n_panels": [300, 520, 1200, 2100],
                                   "omegas": [0.1, 0.3, 0.5, 0.8, 1.2, 1.6, 2.0],
                                   "wall_s": u(100, 400),
                                   **{q: u(0, 0.05, 3) for q in ("A11", "A33", "A55", "B33")}}
    return res


def fullscale_constants() -> list:
    from floatenv.analysis.sections import fullscale_spars as fs
    from floatenv.models import deepcwind_spar

    return [deepcwind_spar.SEED, fs.TARGETS, fs.RAO_PERIODS.tolist(), fs.RAO_HEIGHT, fs.JONSWAP,
            fs.KERNEL_TOL, fs.KERNEL_DT, fs.ENERGY_FRACTION, fs.STATE_SPACE_TOL,
            fs.RADIATION_RAMP]


def _render_fullscale(res: dict) -> list[str]:
    from floatenv.analysis.sections.fullscale_spars import prose

    return prose(res)


@pytest.mark.parametrize("mesh", [True, False])
def test_fullscale_prose_numbers_come_from_results(mesh):
    bad = untraced(_render_fullscale, fullscale_results(mesh=mesh), fullscale_constants())
    assert not bad, "\n".join(f"{t!r} in: {line}" for t, line in bad)


# ------------------------------------------------------------------ the check can fail
def test_a_typed_in_number_is_caught():
    """A sentence that types a figure instead of reading it fails the scan."""
    res = {"surge": 0.4431, "static": 0.4365}

    def honest(r):
        return [f"surge {100 * (r['surge'] / r['static'] - 1):+.1f} % against static lines"]

    def typed(r):
        return [f"surge {r['surge']:.4f} m/m, +1.5 % against static lines"]

    assert untraced(honest, res, []) == []
    assert [t for t, _ in untraced(typed, res, [])] == ["+1.5"]
    # a typed figure that happens to equal a named constant is allowed (it is quoted)
    assert untraced(typed, res, [0.015]) == []


def test_semisubs_typed_in_figures_are_gone():
    """The figures that issue 18 found typed into semisubs.py follow the results now."""
    lines = _render_semisubs(semisub_results())
    text = "\n".join(lines)
    assert "+1.5 %" not in text and "within 0.4 %" not in text  # the synthetic values differ
    bad = untraced(lambda r: [*_render_semisubs(r), "surge +1.5 % against static lines"],
                   semisub_results(), semisub_constants())
    assert bad == [("+1.5", "surge +1.5 % against static lines")]


# ------------------------------------------------------------------ direction
def _static_for(ratio: float, key: str, dof: str) -> float:
    from floatenv.analysis.sections.semisubs import DYNAMIC_LINE_RAO_11_5

    return DYNAMIC_LINE_RAO_11_5[key][dof] / (1 + ratio)


def _dynamic_sentence(res: dict) -> str:
    return next(line for line in _render_semisubs(res) if "lumped-mass lines" in line)


def test_semisubs_dynamic_line_comparison_follows_the_results():
    """'surge +1.5 %, heave and pitch within 0.4 %' is computed, and its wording follows."""
    res = semisub_results()
    for key in res["rao_time"]:
        res["rao_time"][key]["surge"][0] = _static_for(0.015, key, "surge")
        res["rao_time"][key]["heave"][0] = _static_for(0.003, key, "heave")
        res["rao_time"][key]["pitch"][0] = _static_for(-0.0035, key, "pitch")
    text = _dynamic_sentence(res)
    assert "surge +1.5 %" in text and "heave and pitch within 0.4 %" in text
    res["rao_time"]["original"]["pitch"][0] = _static_for(0.05, "original", "pitch")
    text = _dynamic_sentence(res)
    assert "heave and pitch off by up to 5.0 %" in text and "within" not in text


def test_semisubs_trend_and_ordering_claims_follow_the_results():
    res = semisub_results()
    rao = res["rao_frequency"]["original"]
    for n in ("surge", "heave", "pitch"):  # all three rise: opposite to the seed in surge, heave
        rao[n][0], rao[n][-1] = 0.3, 0.6
    trend = next(line for line in _render_semisubs(res) if line.startswith("Seed: surge"))
    assert trend.endswith("— the opposite in surge and heave.")
    rao["pitch"][0], rao["pitch"][-1] = 0.6, 0.3
    trend = next(line for line in _render_semisubs(res) if line.startswith("Seed: surge"))
    assert trend.endswith("— the opposite in all three.")
    # the seed's ordering is read from Table 5, ours from the results
    order = next(line for line in _render_semisubs(res) if line.startswith("Ordering"))
    assert "Table 5: surge original = B < A; heave original = B < A; pitch B < original < A." \
        in order
    for k, v in (("original", 0.2), ("a", 0.1), ("b", 0.3)):
        res["rao_frequency"][k]["surge"][0] = v
    order = next(line for line in _render_semisubs(res) if line.startswith("Ordering"))
    assert "surge: A < original < B" in order


def test_spar_prose_reads_the_model(monkeypatch):
    """report.py quoted the model's mass and diameter (57 kg, 0.25 m) as literals; they come
    from floatenv.models.spar_heaveplate now, through the section's results."""
    from floatenv.analysis import report
    from floatenv.models import spar_heaveplate
    from floatenv.models.spar_heaveplate import SEED

    periods = SEED["rao_periods_s"]
    grid = np.full((len(periods), 6), 0.1)
    grid[3, 2] = 3.0  # heave peak at 1.50 s
    fine = np.full((len(report.FINE_PERIODS), 6), 0.1)
    raos = [{"ratio": r, "grid_fd": grid.tolist(), "fine": fine.tolist()}
            for r in SEED["plate_ratio"]]
    decays = [{"ratio": r, "heave_period_s": 2.2, "heave_damping_ratio": 0.05,
               "pitch_period_s": 4.1} for r in SEED["plate_ratio"]]

    def bullet(results: dict) -> str:
        lines = report._spar_prose(results, {})
        return next(line for line in lines if "not self-consistent" in line)

    text = bullet(report._spar_results(SEED, decays, raos, periods))
    assert "a 0.25 m spar displacing 57 kg floats at 1.133 m" in text
    assert "so KG is 0.500 m instead of 0.4837 m" in text
    monkeypatch.setattr(spar_heaveplate, "MASS", 60.0)
    monkeypatch.setattr(spar_heaveplate, "DIAMETER", 0.26)
    res = report._spar_results(SEED, decays, raos, periods)
    expected = 60.0 / (1025.0 * np.pi * 0.26**2 / 4)
    assert f"a 0.26 m spar displacing 60 kg floats at {expected:.3f} m" in bullet(res)
    peak = next(line for line in report._spar_prose(res, {}) if "Peak heave RAO" in line)
    assert "the point nearest resonance is T = 1.50 s" in peak


def test_every_section_renders_from_results_alone():
    """Each report section module separates its prose from its computation."""
    import importlib

    from floatenv.analysis.sections import iter_sections

    names = [name for name, _ in iter_sections()]
    assert names == ["fullscale_spars", "otec_spar", "semisubs"]
    for name in names:
        module = importlib.import_module(f"floatenv.analysis.sections.{name}")
        assert callable(module.prose)
