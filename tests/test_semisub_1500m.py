"""semisub_1500m (seed 004): particulars, stability, mooring, winch API and RAOs."""

from __future__ import annotations

import mujoco
import numpy as np
import pytest

from floatenv.analysis.linear import linearise
from floatenv.analysis.mooring import restoring_curve
from floatenv.analysis.rao import rao_frequency_domain, rao_time_domain
from floatenv.models import build
from floatenv.models.semisub_1500m import (
    DRAFT,
    SEED,
    TONNAGE,
    composition,
    displaced_volume,
    platform_mass,
    pretension_span,
)
from floatenv.mooring import solve_multisegment
from floatenv.mooring.catenary import SEMISUB_1500M_PRETENSION
from floatenv.mooring.quasistatic import CatenaryWinch, QuasiStaticMooring
from floatenv.waves import SeaState

RHO = 1025.0
HEIGHT = SEED["wave_height_m"]


@pytest.fixture(scope="module")
def original():
    return build("semisub_1500m")


def _mooring(sim) -> QuasiStaticMooring:
    return sim.term("catenary")


def test_displacement_mass_and_draft(original, make_sim):
    assert RHO * displaced_volume() == pytest.approx(TONNAGE, rel=2e-3)
    # mass = displacement − vertical pull of 12 lines at 200 t pretension
    assert platform_mass() == pytest.approx(50.06e6, rel=1e-3)
    sim = make_sim(original)
    keel = min(sim.data.geom_xpos[g][2] - sim.model.geom_size[g][2]
               for g in (sim.model.geom("pontoon_port").id, sim.model.geom("pontoon_starboard").id))
    assert keel == pytest.approx(-DRAFT, abs=1e-6)
    assert sim.model.body_subtreemass[0] == pytest.approx(platform_mass())


def test_table1_kg_is_unstable_in_pitch(make_sim):
    """Table 1's KG 24.26 m gives negative pitch restoring; the default 20 m is stable."""
    k_table1 = np.diag(linearise(make_sim(build("semisub_1500m", kg=24.26))).stiffness)
    k_default = np.diag(linearise(make_sim(build("semisub_1500m"))).stiffness)
    assert k_table1[4] < 0.0 < k_table1[3]
    assert k_default[3] > 0 and k_default[4] > 0


@pytest.mark.parametrize("lines", ["original", "a"])
def test_pretension_and_anchor_tension(lines):
    key = {"original": "original", "a": "A"}[lines]
    built = build("semisub_1500m", lines=lines)
    sim_lines = built.catenary_lines
    assert len(sim_lines) == 12 and all(sum(s.length for s in ln.segments) == 4300.0
                                        for ln in sim_lines)
    segs = composition(lines)
    r = solve_multisegment(pretension_span(segs), 1481.0, list(segs))
    assert r.tension_fairlead == pytest.approx(SEMISUB_1500M_PRETENSION, rel=1e-6)
    # seed: 1.60764e6 N (original), 1.10279e6 N (case A); fairlead depth assumed 19 m
    assert r.tension_anchor == pytest.approx(SEED["anchor_tension_N"][key], rel=0.01)


def test_case_a_floats_deeper_and_b_higher(original):
    z0 = original.equilibrium_qpos[2]
    za = build("semisub_1500m", lines="a").equilibrium_qpos[2]
    zb = build("semisub_1500m", lines="b").equilibrium_qpos[2]
    assert za < z0 < zb


def test_restoring_nearly_linear_to_50m(original):
    offsets = np.arange(0.0, 51.0, 5.0)
    curve = restoring_curve(original, "surge", offsets)
    force = -np.array(curve["restoring_force_N"])
    k = np.diff(force) / 5.0
    assert force[0] == pytest.approx(0.0, abs=1.0)
    assert np.all(k > 0) and k.max() / k.min() < 1.05
    chord = force[-1] * offsets / offsets[-1]
    assert np.max(np.abs(force - chord)) < 0.02 * force[-1]
    # the upwind lines (anchors at −x, e.g. #6) tighten, the downwind ones (#1) slacken
    assert curve["fairlead_tension_N"]["line_6"][-1] > SEMISUB_1500M_PRETENSION
    assert curve["fairlead_tension_N"]["line_1"][-1] < SEMISUB_1500M_PRETENSION


def test_direct_and_table_agree(original, make_sim):
    direct = build("semisub_1500m", mooring_method="direct")
    a, b = make_sim(original), make_sim(direct)
    for sim in (a, b):
        sim.reset({"surge": 23.7, "heave": -1.3, "pitch": 0.01})
    fa, fb = _mooring(a).forces(a.data), _mooring(b).forces(b.data)
    assert np.allclose(fa, fb, rtol=1e-4, atol=1e-4 * np.abs(fb).max())


def test_winch_changes_top_segment_and_reset_keeps_it(original, make_sim):
    """A winch's line length is a setting of the simulation: Simulation.reset keeps it,
    MuJoCo's full reset (mj_resetData) restores the design."""
    sim = make_sim(original)
    m, d = _mooring(sim), sim.data
    t0, _ = m.tensions(d)
    m.set_top_length("line_1", 140.0, d)
    t1, _ = m.tensions(d)
    assert m.top_length("line_1", d) == 140.0 and m.line_length("line_1", d) == 4290.0
    assert t1[0] > t0[0] * 1.1 and t1[1] == pytest.approx(t0[1])
    # off its design length the line is solved directly; back at it, the table is used again
    m.set_top_length("line_1", 150.0 - 1e-9, d)
    t2, _ = m.tensions(d)
    m.set_top_length("line_1", 150.0, d)
    assert m.tensions(d)[0][0] == pytest.approx(t2[0], rel=1e-5)
    m.set_top_length("line_1", 140.0, d)
    winch = CatenaryWinch("line_2", max_speed=0.2, min_length=100.0, max_length=200.0)
    assert winch.drive(m, -5.0, 10.0, d) == pytest.approx(148.0)  # speed clipped to 0.2 m/s
    assert winch.drive(m, 1.0, 1000.0, d) == 200.0  # range clipped
    sim.reset()
    assert m.top_length("line_1", d) == 140.0 and m.top_length("line_2", d) == 200.0
    assert np.allclose(m.tensions(d)[0][0], t1[0])
    mujoco.mj_resetData(sim.model, d)
    sim.reset()
    assert m.top_length("line_1", d) == 150.0 and m.top_length("line_2", d) == 150.0
    assert np.allclose(m.tensions(d)[0], t0)
    with pytest.raises(ValueError, match="line_1.*> 0 m"):
        m.set_top_length("line_1", -3.0, d)
    with pytest.raises(ValueError, match="line_99"):
        m.top_length("line_99")
    with pytest.raises(ValueError, match="max_speed"):
        CatenaryWinch("line_2", max_speed=0.0, min_length=1.0, max_length=2.0)


def test_rao_at_11_5_s_frequency_domain(original):
    """Table 5 within 20 % (strip theory, no radiation damping; linear solver)."""
    r = rao_frequency_domain(original, np.array([11.5, 15.5]))
    seed = SEED["rao_11_5"]["original"]
    assert r.dof("surge")[0] == pytest.approx(seed["surge"], rel=0.20)
    assert r.dof("heave")[0] == pytest.approx(seed["heave"], rel=0.20)
    assert np.degrees(r.dof("pitch")[0]) == pytest.approx(seed["pitch"], rel=0.20)
    # pitch falls and surge and heave rise from 11.5 to 15.5 s in this model — the opposite
    # of the seed's statement (README and validation report explain why)
    assert r.dof("pitch")[1] < r.dof("pitch")[0]
    assert r.dof("surge")[1] > r.dof("surge")[0] and r.dof("heave")[1] > r.dof("heave")[0]


@pytest.mark.slow
def test_rao_time_domain_matches_table5(original):
    r = rao_time_domain(original, np.array([11.5]), HEIGHT, settle_time=100.0)
    seed = SEED["rao_11_5"]["original"]
    assert r.dof("surge")[0] == pytest.approx(seed["surge"], rel=0.20)
    assert r.dof("heave")[0] == pytest.approx(seed["heave"], rel=0.20)
    assert np.degrees(r.dof("pitch")[0]) == pytest.approx(seed["pitch"], rel=0.20)


# ------------------------------------------------------------------------------ bad input


def _one_line(original, **changes):
    from dataclasses import replace

    return replace(original.catenary_lines[0], **changes)


def test_line_too_short_to_reach_its_anchor(original):
    from floatenv.mooring.catenary import POLYESTER_160MM, R4S_CHAIN_84MM, Segment

    short = _one_line(original, segments=(Segment(R4S_CHAIN_84MM, 1500.0),
                                          Segment(POLYESTER_160MM, 1000.0),
                                          Segment(R4S_CHAIN_84MM, 150.0)))
    with pytest.raises(ValueError, match=r"line_1.*too short.*2650 m.*distance 421\d\.\d+ m"):
        QuasiStaticMooring(original.model, [short])


def test_anchor_above_fairlead(original):
    high = _one_line(original, anchor=(3980.0, 3000.0, -5.0))
    with pytest.raises(ValueError, match=r"line_1.*anchor \(z = -5 m\) must be below"):
        QuasiStaticMooring(original.model, [high])


def test_line_hauled_in_until_it_cannot_reach(original, make_sim):
    from floatenv.mooring.catenary import POLYESTER_160MM, R4S_CHAIN_84MM, CatenaryError, Segment

    long_top = _one_line(original, segments=(Segment(R4S_CHAIN_84MM, 1500.0),
                                             Segment(POLYESTER_160MM, 1800.0),
                                             Segment(R4S_CHAIN_84MM, 1000.0)))
    sim = make_sim(original)
    m = QuasiStaticMooring(sim.model, [long_top], method="direct")
    m.forces(sim.data)  # reaches at 4300 m (its own block: not a term of sim)
    m.set_top_length("line_1", 100.0, sim.data)  # 3400 m × 1.2 < 4213 m
    with pytest.raises(CatenaryError, match="line_1.*too short"):
        m.forces(sim.data)


@pytest.mark.parametrize("field,value,unit", [("EA", -2.0e9, "N"), ("w", -1313.2, "N/m"),
                                              ("mass_per_length", -154.0, "kg/m")])
def test_negative_stiffness_weight_or_mass(field, value, unit):
    from floatenv.mooring.catenary import LineType

    kwargs = {"w": 1313.2, "EA": 2.48e9, field: value}
    with pytest.raises(ValueError, match=rf"'upper chain'.*{field} must be > 0 \[{unit}.*"
                                         rf"got {value}"):
        LineType("upper chain", **kwargs)


def test_time_step_too_large_for_the_lumped_lines():
    from floatenv.simulation import Simulation

    dynamic = build("semisub_1500m", mooring="dynamic", line_segments=6)
    with pytest.raises(ValueError, match=r"lumped line 'line_1'.*timestep = 0\.01 s exceeds "
                                         r"the line's critical time step 0\.00\d+ s"):
        Simulation(dynamic, timestep=0.01)


# ------------------------------------------------------------------------- dynamic lines


def test_dynamic_lines_start_on_the_catenary():
    from floatenv.simulation import Simulation

    dynamic = build("semisub_1500m", mooring="dynamic", line_segments=12)
    assert len(dynamic.lumped_lines) == 12 and dynamic.catenary_lines == ()
    assert dynamic.model.opt.timestep == pytest.approx(
        min(ln.critical_timestep for ln in dynamic.lumped_lines))
    sim = Simulation(dynamic)
    try:
        names = sim.line_names
        t = dict(zip(names, sim.line_tensions(), strict=True))
        assert names[:2] == ("line_1_fairlead", "line_1_anchor") and len(names) == 24
        # the discretised line starts on the continuous catenary: anchor end exact, fairlead
        # end a few per cent low (the sag of the top chain between nodes)
        assert t["line_1_anchor"] == pytest.approx(1.613e6, rel=0.01)
        assert t["line_1_fairlead"] == pytest.approx(SEMISUB_1500M_PRETENSION, rel=0.06)
    finally:
        sim.close()


@pytest.mark.slow
def test_dynamic_lines_settle_to_the_catenary_tension():
    from floatenv.simulation import Simulation

    sim = Simulation(build("semisub_1500m", mooring="dynamic"))
    try:
        sim.run(30.0, sample_every=1.0)
        t = dict(zip(sim.line_names, sim.line_tensions(), strict=True))
    finally:
        sim.close()
    assert t["line_1_fairlead"] == pytest.approx(SEMISUB_1500M_PRETENSION, rel=0.02)
    assert t["line_6_anchor"] == pytest.approx(1.613e6, rel=0.02)


@pytest.mark.slow
def test_forced_fairlead_dynamic_amplification():
    """Seed 004: fairlead moved 6 m at 11.5 s → dynamic amplitude about six times the
    quasi-static one."""
    from floatenv.models.semisub_1500m import fairlead_motion_ratio

    r = fairlead_motion_ratio(n_segments=24)
    assert r["quasi_static_N"] == pytest.approx(1.79e5, rel=0.02)
    assert 4.0 < r["ratio"] < 9.0


@pytest.mark.slow
def test_free_decay_dissipates_energy_with_dynamic_lines():
    """Surge release of 10 m (lines settled at the offset) without hull drag: with
    quasi-static lines the platform's
    ½(M+A)u² + ½Kx² is conserved at the turning points (nothing dissipates); with lumped-mass
    lines it falls (line drag and seabed damping) and never grows."""
    from floatenv.models.semisub_1500m import hold_then_release
    from floatenv.simulation import Simulation

    ratios, peaks = {}, {}
    for mooring in ("static", "dynamic"):
        built = build("semisub_1500m", mooring=mooring, line_segments=12)
        sim = Simulation(built, hydro=built.hydro.with_settings(drag=False))
        try:
            system = linearise(sim)
            m11, k11 = system.mass[0, 0], system.stiffness[0, 0]
            hold_then_release(sim, {"surge": 10.0}, hold_time=30.0)
            rec = sim.run(130.0, sample_every=0.5)
        finally:
            sim.close()
        x, u = rec.dof("surge"), rec.velocities[:, 0]
        energy = (0.5 * m11 * u**2 + 0.5 * k11 * x**2) / (0.5 * k11 * 10.0**2)
        turning = [i for i in range(1, len(x) - 1)
                   if abs(x[i]) >= abs(x[i - 1]) and abs(x[i]) > abs(x[i + 1])]
        ratios[mooring] = energy[turning]
        peaks[mooring] = float(energy.max())
    assert len(ratios["static"]) >= 2 and len(ratios["dynamic"]) >= 1
    assert np.all(np.abs(ratios["static"] - 1.0) < 0.02)
    # the lines take energy out (measured: 0.26 of it left after one half-cycle) and the
    # platform never holds more than it was released with
    assert np.all(ratios["dynamic"] < 0.9) and np.all(np.diff(ratios["dynamic"]) < 0.0)
    assert peaks["dynamic"] <= 1.01


def test_cli_simulate_writes_fairlead_and_anchor_tensions(tmp_path):
    from floatenv.cli import main

    out = tmp_path / "run.csv"
    code = main(["simulate", "semisub_1500m", "--sea", "regular", "--height", "6", "--period",
                 "11.5", "--duration", "4", "--sample", "1", "--out", str(out)])
    assert code == 0
    header = out.read_text().splitlines()[0].split(",")
    table = np.loadtxt(out, delimiter=",", skiprows=1)
    cols = {n: table[:, i] for i, n in enumerate(header)}
    assert "tension_line_1_fairlead_N" in cols and "tension_line_12_anchor_N" in cols
    assert len([n for n in header if n.startswith("tension_")]) == 24
    assert cols["tension_line_1_fairlead_N"][0] == pytest.approx(SEMISUB_1500M_PRETENSION,
                                                                 rel=1e-6)
    assert cols["tension_line_6_anchor_N"][0] == pytest.approx(1.613e6, rel=1e-3)


@pytest.fixture(scope="module")
def potential():
    return build("semisub_1500m", hydrodynamics="potential")


def test_potential_heave_decay_period_is_the_linear_one(potential):
    """Free heave decay with the shipped database against the root of
    T = 2π √((M + A33(2π/T)) / C33), M and C33 linearised from the model, A33(ω) from the
    database (Newman 1977 §6.20): within 2 %."""
    from scipy.optimize import brentq

    from floatenv.analysis.decay import free_decay
    from floatenv.simulation import Simulation

    sim = Simulation(potential)
    try:
        system = linearise(sim)
        k = system.index("heave")
        term = sim.term("potential")
        a_inf = term.added_mass[2, 2]

        def residual(period: float) -> float:
            a = term.frequency_terms(2 * np.pi / period, 0.0)[0][2, 2]
            mass = system.mass[k, k] - a_inf + a
            return period - 2 * np.pi * np.sqrt(mass / system.stiffness[k, k])

        linear = brentq(residual, 10.0, 40.0)
    finally:
        sim.close()
    decay = free_decay(potential, "heave").period_s
    assert decay == pytest.approx(linear, rel=0.02)


def test_potential_rao_at_11_5_s_against_table5(potential):
    """Potential flow at 11.5 s (linear solver): heave within 10 % and pitch within 20 % of
    Table 5 (the seed's CFD; README: heave −3 %, pitch −14 %, surge −21 %)."""
    r = rao_frequency_domain(potential, np.array([11.5]))
    seed = SEED["rao_11_5"]["original"]
    assert r.dof("heave")[0] == pytest.approx(seed["heave"], rel=0.10)
    assert np.degrees(r.dof("pitch")[0]) == pytest.approx(seed["pitch"], rel=0.20)


def test_semi_environment_with_potential_flow_over_its_sea_range():
    """SemiBallast-v0 with the shipped database runs the longest and the steepest sea of its
    range (JONSWAP Tp 15 s; Pierson–Moskowitz Tp 7 s, 11 % of whose variance lies above the
    database's last frequency, 1.6 rad/s, but < 1 % of any motion's: tail_shares); a regular
    wave above 1.6 rad/s is refused with the periods that work."""
    import gymnasium as gym

    import floatenv  # noqa: F401

    env = gym.make("floatenv/SemiBallast-v0",
                   model_params={"hydrodynamics": "potential"}).unwrapped
    try:
        for sea in ({"hs": 6.0, "tp": 15.0, "gamma": 5.0}, {"hs": 3.0, "tp": 7.0, "gamma": 1.0}):
            env.reset(seed=1, options={"sea_state": sea})
            shares = env.sim.term("potential").tail_shares(env.sim.sea)
            assert max(shares.values()) < 0.01, shares
            for _ in range(3):
                obs, _, term, trunc, info = env.step(np.zeros(env.action_space.shape,
                                                              np.float32))
            assert not term and not trunc and np.all(np.isfinite(obs)), info
        with pytest.raises(ValueError, match=r"regular wave of 2\.094 rad/s .* above the last "
                                             r"BEM frequency 1\.6 rad/s.*periods 3\.927–inf s"):
            env.sim.set_sea(SeaState.regular(0.5, 3.0, env.sim.built.depth))
    finally:
        env.close()


def test_the_tail_treatment_hardly_moves_the_steepest_sea(potential):
    """The check against the tail treatment itself: the steepest sea of the environments
    (Pierson–Moskowitz Tp 7 s, Hs 3 m, 11 % of its variance above 1.6 rad/s) with its
    components above 1.6 rad/s tapered (the default) or removed altogether gives heave and
    pitch RMS within 2 % over 10 min (tail_shares estimates < 1 % of their variance, 0.5 % of
    the RMS; removing the waves also removes their Morison drag, which moves surge by
    several per cent through the drag's low-frequency part, so surge is not compared)."""
    from floatenv.simulation import Simulation

    full = SeaState.irregular("jonswap", 3.0, 7.0, potential.depth, gamma=1.0, seed=3,
                              n_components=100)
    keep = full.omega <= 1.6
    cut = SeaState.from_components(full.amplitude[keep], full.omega[keep], full.phase[keep],
                                   full.heading[keep], potential.depth)
    rms = []
    for sea in (full, cut):
        sim = Simulation(potential, sea=sea)
        try:
            motions = sim.run(600.0, sample_every=0.5).motions[240:]  # after the ramp
        finally:
            sim.close()
        rms.append(np.sqrt(np.mean((motions - motions.mean(axis=0)) ** 2, axis=0)))
    for dof in (2, 4):  # heave, pitch
        assert rms[0][dof] == pytest.approx(rms[1][dof], rel=0.02)
