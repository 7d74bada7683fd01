"""The native potential-flow term (``src/potential.cc``) against the Python reference
(:class:`~floatenv.hydrodynamics.potential.PotentialFlowModel` and the radiation models of
:mod:`floatenv.hydrodynamics.radiation`): the same passive forces stage by stage and the same
state after a step (1e-9 relative), the same runs (1e-7), the same radiation states, restored
runs that continue bit for bit, and the sea and table errors.

Every bundled model with potential flow takes part, with both radiation methods where the
model offers them, in an irregular (JONSWAP, inside the BEM frequency range) and a regular sea.
The state-space fits (Hankel SVDs) dominate the set-up: each distinct fit is computed once per
module (``_shared_fits``; both backends and every test then use the same radiation model,
which keeps its state in the term's block, not in itself).
"""

from __future__ import annotations

import functools
import re

import mujoco
import numpy as np
import pytest
from backends import STATE, pair, relative_difference, run_difference, stage_difference

import floatenv.hydrodynamics.potential as potential
import floatenv.loads
from floatenv import native
from floatenv.hydrodynamics import radiation
from floatenv.hydrodynamics.potential import PotentialFlowModel
from floatenv.hydrodynamics.radiation import StateSpaceRadiation
from floatenv.models import build
from floatenv.native.attach import standalone
from floatenv.native.layout import encode_sea
from floatenv.simulation import Simulation
from floatenv.waves import SeaState

STAGE_TOL = 1e-9
RUN_TOL = 1e-7

MODELS = [
    ("oc3_hywind", {}),
    ("oc3_hywind", {"radiation": "convolution"}),
    ("deepcwind_spar", {"hydrodynamics": "potential"}),
    ("deepcwind_spar", {"hydrodynamics": "potential", "radiation": "convolution"}),
    ("spar_heaveplate", {"hydrodynamics": "potential"}),
    ("otec_spar", {}),
    ("otec_spar", {"radiation": "convolution"}),
    ("swath_usv", {"hydrodynamics": "potential"}),  # convolution (the model's choice)
    ("semisub_1500m", {"hydrodynamics": "potential"}),
    ("semisub_1500m", {"hydrodynamics": "potential", "radiation": "convolution"}),
    ("oc4_semi", {"hydrodynamics": "potential"}),
    ("oc4_semi", {"hydrodynamics": "potential", "radiation": "convolution"}),
]


def test_every_shipped_database_takes_part():
    from floatenv.hydrodynamics import shipped

    assert set(shipped.MODELS) <= {name for name, _ in MODELS}


def model_id(case) -> str:
    name, params = case
    extra = ",".join(f"{k}={v}" for k, v in params.items())
    return f"{name}[{extra}]" if extra else name


def _key(value):
    if isinstance(value, np.ndarray):
        return (value.shape, value.tobytes())
    if isinstance(value, (list, tuple)):
        return tuple(_key(v) for v in value)
    if isinstance(value, dict):
        return tuple(sorted((k, _key(v)) for k, v in value.items()))
    return value


@pytest.fixture(scope="module", autouse=True)
def _shared_fits():
    """One radiation model per distinct (ω, B, Δt, horizon, method, options)."""
    made: dict = {}
    original = potential.radiation_model

    def shared(omega, damping, dt, t_max, **options):
        key = _key((np.asarray(omega), np.asarray(damping), dt, t_max, options))
        if key not in made:
            made[key] = original(omega, damping, dt, t_max, **options)
        return made[key]

    with pytest.MonkeyPatch.context() as patch:
        patch.setattr(potential, "radiation_model", shared)
        yield


@functools.cache
def built_model(name: str, **params):
    return build(name, **params)


# peak period [s] and significant height [m] of the test seas (the models' scales)
SEAS = {"spar_heaveplate": (1.6, 0.06), "swath_usv": (2.5, 0.15)}
FULL_SCALE_SEA = (10.0, 3.0)
RAMP_TIME = 2.0


#: a heading between two BEM headings (every 15°): the excitation is interpolated
HEADING = np.radians(-7.0)


def sea_for(built, kind: str) -> SeaState:
    """JONSWAP over 0.5–4 ω_p (its tail beyond the last BEM frequency takes the tapered
    excitation), or a regular wave at the peak period; both at a heading between two BEM
    headings."""
    tp, hs = SEAS.get(built.name, FULL_SCALE_SEA)
    if kind == "regular":
        return SeaState.regular(height=hs, period=tp, depth=built.depth, phase=0.4,
                                heading=HEADING)
    return SeaState.irregular("jonswap", hs=hs, tp=tp, depth=built.depth, gamma=2.0, seed=1,
                              n_components=40, heading=HEADING)


def simulations(case, sea_kind: str = "jonswap", **kwargs) -> tuple[Simulation, Simulation]:
    built = built_model(case[0], **case[1])
    return pair(built, sea=sea_for(built, sea_kind), ramp_time=RAMP_TIME, **kwargs)


def displaced(sim: Simulation) -> None:
    """Start from a heave (a tenth of the test sea's Hs) and pitch offset: the radiation
    memory has a motion to remember before the waves have ramped up."""
    hs = SEAS.get(sim.built.name, FULL_SCALE_SEA)[1]
    sim.reset({"heave": 0.1 * hs, "pitch": 0.01})


def potential_block(sim: Simulation, data: mujoco.MjData | None = None) -> np.ndarray:
    return sim.term("potential").block(data if data is not None else sim.data).copy()


def state_of(sim: Simulation) -> np.ndarray:
    state = np.empty(mujoco.mj_stateSize(sim.model, STATE))
    mujoco.mj_getState(sim.model, sim.data, state, STATE)
    return state


def block_difference(term: PotentialFlowModel, ref: np.ndarray, other: np.ndarray) -> float:
    """Largest difference of two potential blocks, each part (held force, previous/first
    velocity, states or ring buffer) relative to its own magnitude in ``ref``; the counters
    (started flag; ring position, samples seen) must be equal."""
    counters = 2 if term.method == "convolution" else 1
    np.testing.assert_array_equal(other[6:6 + counters], ref[6:6 + counters])
    start = 6 + counters
    parts = [slice(0, 6), slice(start, start + 6), slice(start + 6, None)]
    worst = 0.0
    for part in parts:
        scale = np.abs(ref[part]).max()
        if scale > 0:
            worst = max(worst, float(np.abs(other[part] - ref[part]).max() / scale))
    return worst


# ---------------------------------------------------------------------------- stages


@pytest.mark.parametrize("sea_kind", ["jonswap", "regular"])
@pytest.mark.parametrize("case", MODELS, ids=[model_id(c) for c in MODELS])
def test_stages_agree(case, sea_kind):
    """Forces at four states spread over the first ~2 s (the waves ramping up, the radiation
    memory under way) and the state after one step from each; then the potential block after
    one more step, part by part (the ring position would dominate a whole-block scale)."""
    py, nat = simulations(case, sea_kind)
    try:
        assert py.term("potential").kind == "potential"
        for sim in (py, nat):
            displaced(sim)
        every = max(10, round(0.5 / py.model.opt.timestep))
        forces, states = stage_difference(py, nat, samples=4, every=every)
        blocks = []
        for sim in (py, nat):
            d = sim.make_data()
            mujoco.mj_setState(sim.model, d, state_of(py), STATE)
            mujoco.mj_step(sim.model, d)
            blocks.append(potential_block(sim, d))
        term = py.term("potential")
    finally:
        py.close()
        nat.close()
    assert forces < STAGE_TOL
    assert states < STAGE_TOL
    assert np.abs(blocks[0][:6]).max() > 0
    assert block_difference(term, *blocks) < STAGE_TOL


@pytest.mark.parametrize("method", ["state_space", "convolution"])
def test_term_alone_agrees(method):
    """The potential term on its own (a plugin carrying only it, attach.standalone), at a
    state with radiation memory under way: its generalised force (excitation plus the held
    radiation force, both non-zero) and its block after a step, against the Python term."""
    built = built_model("oc3_hywind", radiation=method)
    sea = sea_for(built, "jonswap")
    py = Simulation(built, sea=sea, ramp_time=RAMP_TIME, backend="python")
    try:
        displaced(py)
        py.step(40)
        block, qpos, qvel, time = potential_block(py), py.data.qpos.copy(), \
            py.data.qvel.copy(), py.data.time
        forces, blocks = [], []
        for backend in ("python", "native"):
            term = PotentialFlowModel(py.model, built.body, built.potential, sea,
                                      method=method, axes=tuple(py.hydro.axes))
            model, data = standalone(built.spec, built.body, [term], py.model, backend, sea,
                                     ramp_time=RAMP_TIME)
            try:
                rest = mujoco.MjData(model)  # the model's own passive forces (tendons)
                native.set_mode(model, rest, native.OFF)
                for d in (data, rest):
                    d.qpos[:], d.qvel[:], d.time = qpos, qvel, time
                    term.block(d)[:] = block
                    mujoco.mj_forward(model, d)
                forces.append(data.qfrc_passive - rest.qfrc_passive)
                mujoco.mj_step(model, data)
                blocks.append(term.block(data).copy())
            finally:
                native.unbind(model, data)
    finally:
        py.close()
    assert np.abs(block[:6]).max() > 0 and np.abs(forces[0]).max() > 1e4
    assert relative_difference(py.model, forces[0], forces[1]) < STAGE_TOL
    assert block_difference(term, *blocks) < STAGE_TOL


# ------------------------------------------------------------------------------ runs


@pytest.mark.parametrize("case", [MODELS[0], MODELS[3]], ids=[model_id(MODELS[0]),
                                                              model_id(MODELS[3])])
def test_runs_agree(case):
    """20 s in an irregular sea from a displaced start: the same motions."""
    py, nat = simulations(case)
    try:
        for sim in (py, nat):
            displaced(sim)
        records = [sim.run(20.0, sample_every=0.5) for sim in (py, nat)]
    finally:
        py.close()
        nat.close()
    assert run_difference(*records) < RUN_TOL


# ----------------------------------------------------------------------------- state


@pytest.fixture
def short_memory(monkeypatch):
    """Potential flow with a 6 s memory horizon: the convolution's ring buffer (≈ 120 taps
    at Δt = 0.05 s) wraps several times within a short run.  (The kernel is cut before it
    has decayed, and the state-space fit of the cut kernel is not passive at ω = 0: both
    warned about, both beside the point here.)"""
    monkeypatch.setattr(floatenv.loads, "PotentialFlowModel",
                        functools.partial(PotentialFlowModel, memory=6.0))


SHORT_MEMORY_WARNINGS = [pytest.mark.filterwarnings("ignore:.*has not decayed"),
                         pytest.mark.filterwarnings("ignore::floatenv.hydrodynamics."
                                                    "radiation.PassivityWarning")]


@pytest.mark.parametrize("method", ["state_space", "convolution"])
@SHORT_MEMORY_WARNINGS[0]
@SHORT_MEMORY_WARNINGS[1]
def test_radiation_states_agree_after_many_steps(short_memory, method):
    py, nat = simulations(("oc3_hywind", {"radiation": method}))
    try:
        rad = py.term("potential").radiation
        steps = 3 * rad.n_taps if method == "convolution" else 300
        for sim in (py, nat):
            displaced(sim)
            sim.step(steps)
        blocks = [potential_block(sim) for sim in (py, nat)]
        term = py.term("potential")
    finally:
        py.close()
        nat.close()
    assert np.abs(blocks[0][:6]).max() > 0
    if method == "convolution":  # the ring has wrapped and the history is full
        assert blocks[1][6] == blocks[0][6] and blocks[1][7] == blocks[0][7] == rad.n_taps
    else:
        assert blocks[1][6] == blocks[0][6] == 1.0
    assert block_difference(term, *blocks) < STAGE_TOL


@pytest.mark.parametrize("method", ["state_space", "convolution"])
@SHORT_MEMORY_WARNINGS[0]
@SHORT_MEMORY_WARNINGS[1]
def test_restored_native_run_continues_bit_for_bit(short_memory, method):
    built = built_model("oc3_hywind", radiation=method)
    sim = Simulation(built, sea=sea_for(built, "jonswap"), ramp_time=RAMP_TIME,
                     backend="native")
    try:
        displaced(sim)
        sim.step(150)
        saved = sim.get_state()
        copy = sim.copy()
        sim.step(200)
        ahead = (sim.data.qpos.copy(), sim.data.qvel.copy(), potential_block(sim))
        sim.set_state(saved)
        sim.step(200)
        again = (sim.data.qpos.copy(), sim.data.qvel.copy(), potential_block(sim))
        copy.step(200)
        copied = (copy.data.qpos.copy(), copy.data.qvel.copy(), potential_block(copy))
        copy.close()
    finally:
        sim.close()
    for a, b, c in zip(ahead, again, copied, strict=True):
        np.testing.assert_array_equal(a, b)
        np.testing.assert_array_equal(a, c)
    assert np.abs(ahead[2][:6]).max() > 0


@pytest.mark.parametrize("case", [c for c in MODELS if "convolution" not in c[1].values()
                                  and c[0] != "swath_usv"],
                         ids=[model_id(c) for c in MODELS if "convolution" not in c[1].values()
                              and c[0] != "swath_usv"])
def test_dense_and_structured_state_space_agree(case, monkeypatch):
    """The Python reference steps a fit of few states densely (Φ x + Γ u, C x), one of many
    (oc4_semi's) in the structured form the native term always steps.  The two forms of the
    same fit, each forced: the same numbers to round-off."""
    built = built_model(case[0], **case[1])
    sim = Simulation(built)
    try:
        model = sim.term("potential").radiation
    finally:
        sim.close()
    monkeypatch.setattr(radiation, "_DENSE_MAX_STATES", 10**9)
    dense = StateSpaceRadiation.from_fit(model.fit, model.dt)
    monkeypatch.setattr(radiation, "_DENSE_MAX_STATES", 0)
    structured = StateSpaceRadiation.from_fit(model.fit, model.dt)
    assert dense._dense and not structured._dense
    t = np.arange(400) * dense.dt
    rng = np.random.default_rng(2)
    freq, phase = rng.uniform(0.2, 1.5, 6), rng.uniform(0, 2 * np.pi, 6)
    u = np.sin(np.outer(t, freq) + phase) * [1, 1, 0.5, 0.02, 0.02, 0.01]
    states = [m.initial_state() for m in (dense, structured)]
    forces = np.array([[m.step(uk, s) for m, s in zip((dense, structured), states, strict=True)]
                       for uk in u])
    scale = np.abs(forces[:, 0]).max()
    assert np.abs(forces[:, 1] - forces[:, 0]).max() / scale < 1e-14
    assert np.abs(states[1] - states[0]).max() / np.abs(states[0]).max() < 1e-14


# ------------------------------------------------------------------------------ errors


@pytest.mark.parametrize("bad", ["heading", "frequency"])
def test_bad_sea_names_the_range_natively(bad):
    """A sea outside the database reaches the native term only by writing the sea block
    directly (Simulation.set_sea checks with the Python term first): the same message.  The
    shipped databases cover every heading and frequency, so a database cut to one heading and
    without its waterplane area (as a single-heading WAMIT file without .hst) is used."""
    from dataclasses import replace

    built = built_model("oc3_hywind")
    db = built.potential
    one = db.isel(wave_direction=[int(np.argmin(np.abs(db.wave_direction.values)))])
    one = one.drop_vars(["waterplane_area", "hydrostatic_stiffness"], errors="ignore")
    sim = Simulation(replace(built, potential=one), backend="native")
    try:
        sea = (SeaState.regular(1.0, 10.0, built.depth, heading=0.3) if bad == "heading"
               else SeaState.regular(0.01, 200.0, built.depth))
        with pytest.raises(ValueError) as python_error:
            sim.set_sea(sea)
        block = encode_sea(sea, sim.capacity, 0.0)
        sim.data.plugin_state[sim._sea_address:sim._sea_address + block.size] = block
        with pytest.raises(mujoco.FatalError) as native_error:
            mujoco.mj_forward(sim.model, sim.data)
    finally:
        sim.close()
    expected = ("headings within 1° of [0.0] deg work" if bad == "heading"
                else "below the BEM range [0.05, 2.5] rad/s")
    assert expected in str(python_error.value)
    assert str(python_error.value) in str(native_error.value)


def _corrupt(change):
    original = PotentialFlowModel.native_tables

    def tables(self, model):
        out = dict(original(self, model))
        change(out)
        return out

    return tables


def _bad_state_space(t):
    t["state_space"] = t["state_space"].copy()
    t["state_space"][3, 6] = 7.0


CORRUPTIONS = [
    ("omega", lambda t: t.update(omega=t["omega"][::-1].copy()),
     "'floatenv/potential/omega' must hold non-negative, strictly increasing"),
    ("missing", lambda t: t.pop("state_space"), "'floatenv/potential/state_space' is missing"),
    ("method", lambda t: t.update(method=np.array([2.0])),
     "'floatenv/potential/method' = 2 is out of range [0, 1]"),
    ("excitation", lambda t: t.update(excitation_im=t["excitation_im"][1:]),
     "'floatenv/potential/excitation_im' has"),
    ("dof", _bad_state_space, "'floatenv/potential/state_space' row 3 names DOF 7"),
]


@pytest.mark.parametrize("change,message", [c[1:] for c in CORRUPTIONS],
                         ids=[c[0] for c in CORRUPTIONS])
def test_malformed_tables_are_named(monkeypatch, change, message):
    monkeypatch.setattr(PotentialFlowModel, "native_tables", _corrupt(change))
    with pytest.raises(ValueError, match=re.escape(message)):
        Simulation(built_model("oc3_hywind"), backend="native")


def test_malformed_convolution_tables_are_named(monkeypatch):
    def change(t):
        t["kernel"] = t["kernel"][1:]

    monkeypatch.setattr(PotentialFlowModel, "native_tables", _corrupt(change))
    with pytest.raises(ValueError, match=re.escape("expected one per row of "
                                                   "'floatenv/potential/pairs'")):
        Simulation(built_model("oc3_hywind", radiation="convolution"), backend="native")
