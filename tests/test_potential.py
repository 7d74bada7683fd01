"""Potential-flow path: BEM excitation + Cummins radiation in the time domain vs the
frequency-domain solution from the same BEM coefficients; convolution vs state space."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

pytest.importorskip("capytaine", reason="BEM tests need the optional 'bem' extra")

from floatenv.analysis.linear import frequency_response, linearise  # noqa: E402
from floatenv.analysis.rao import steady_amplitude  # noqa: E402
from floatenv.hydrodynamics.bem import bem_database  # noqa: E402
from floatenv.hydrodynamics.potential import DOFS, PotentialFlowModel  # noqa: E402
from floatenv.models import build  # noqa: E402
from floatenv.simulation import Simulation  # noqa: E402
from floatenv.waves import SeaState  # noqa: E402

OMEGAS = np.linspace(0.4, 14.0, 28)  # rad/s; the 1:100 spar's waves are 1–3 s


@pytest.fixture(scope="module")
def bem_spar(tmp_path_factory):
    """spar_heaveplate without a heave plate, all wave and added-mass loads from the BEM."""
    built = build("spar_heaveplate", plate_ratio=1.0)
    members = tuple(replace(m, Ca=0.0, froude_krylov=False) for m in built.hydro.members)
    plates = tuple(replace(p, added_mass="none") for p in built.hydro.plates)
    built.hydro = replace(built.hydro, members=members, plates=plates)
    db = bem_database(built, OMEGAS, resolution=0.08, progress=False,
                      cache_dir=tmp_path_factory.mktemp("bem"))
    return built, db


def with_bem(built, db, method="state_space"):
    """``built`` with potential flow from ``db`` (radiation ``method``)."""
    return replace(built, potential=db, radiation=method)


def time_domain_rao(built, db, period, method="state_space", height=0.02):
    sea = SeaState.regular(height=height, period=period, depth=built.depth)
    sim = Simulation(with_bem(built, db, method), sea=sea, ramp_time=3 * period)
    try:
        record = sim.run(3 * period + 60.0, sample_every=period / 40)
    finally:
        sim.close()
    sel = record.time >= record.time[-1] - 8 * period
    omega = 2 * np.pi / period
    return np.array([abs(steady_amplitude(record.time[sel], record.motions[sel, j], omega))
                     for j in range(6)]) / (height / 2)


def frequency_domain_rao(built, db, period):
    """The library's solver: [−ω²(M + A(ω)) + iω(B(ω) + B_lin) + C] x = X(ω)."""
    sim = Simulation(with_bem(built, db))
    try:
        return np.abs(frequency_response(sim, np.array([period]))[0])
    finally:
        sim.close()


def test_frequency_response_uses_the_bem_coefficients(bem_spar):
    """Heave of the spar is uncoupled: |x3| = |X3| / |−ω²(M + A33(ω)) + iω(B33(ω) + B_lin) + C33|
    with the BEM's own numbers."""
    built, db = bem_spar
    period = 2.5
    omega = 2 * np.pi / period
    sim = Simulation(with_bem(built, db))
    flow = sim.term("potential")
    try:
        system = linearise(sim)
        rao = np.abs(frequency_response(sim, np.array([period]))[0])
    finally:
        sim.close()
    a, b, x = flow.frequency_terms(omega)
    i = system.index("heave")
    rigid = system.mass[i, i] - flow.added_mass[2, 2]
    z = -omega**2 * (rigid + a[2, 2]) + 1j * omega * (b[2, 2] + system.damping[i, i]) \
        + system.stiffness[i, i]
    assert rao[2] == pytest.approx(abs(x[2] / z), rel=1e-9)


@pytest.mark.parametrize("period", [1.5, 2.5])
def test_time_domain_matches_frequency_domain(bem_spar, period):
    built, db = bem_spar
    td = time_domain_rao(built, db, period)
    fd = frequency_domain_rao(built, db, period)
    for j in (0, 2, 4):  # surge, heave, pitch
        assert td[j] == pytest.approx(fd[j], rel=0.03), DOFS[j]


def test_convolution_and_state_space_agree(bem_spar):
    built, db = bem_spar
    ss = time_domain_rao(built, db, 2.0, "state_space")
    conv = time_domain_rao(built, db, 2.0, "convolution")
    np.testing.assert_allclose(conv[[0, 2, 4]], ss[[0, 2, 4]], rtol=0.02)


def test_regular_wave_above_the_bem_range_is_rejected(bem_spar):
    built, db = bem_spar
    sim = Simulation(built)
    try:
        with pytest.raises(ValueError, match=r"a regular wave of 20.94 rad/s \(0.3 s\) lies "
                                             r"above the last BEM frequency 14 rad/s.*regular "
                                             r"waves need periods 0.4488–inf s"):
            PotentialFlowModel(sim.model, built.body, db,
                               SeaState.regular(0.001, 0.3, built.depth))
    finally:
        sim.close()


# ---------------------------------------------------------------- headings and frequencies


@pytest.fixture(scope="module")
def spar_flow():
    """deepcwind_spar's shipped database (every 15° round the circle) as a force model."""
    built = build("deepcwind_spar", hydrodynamics="potential")
    sim = Simulation(built)
    yield built, sim.term("potential")
    sim.close()


def table_value(flow, omega_index, heading_deg):
    beta = np.radians(heading_deg)
    db = flow.db.sel(wave_direction=beta, method="nearest")
    assert abs(float(db.wave_direction) - beta) < 1e-9
    return np.asarray(db["excitation_force"].values)[flow._rows][omega_index]


def test_headings_are_interpolated_round_the_circle(spar_flow):
    """Between two BEM headings the excitation is linear in the heading; across ±180° the
    table wraps; on a heading it is the BEM's value."""
    _, flow = spar_flow
    w = float(flow.omega[30])
    mid = flow._interpolate(w, np.radians(7.5))
    np.testing.assert_allclose(mid, 0.5 * (table_value(flow, 30, 0) + table_value(flow, 30, 15)),
                               rtol=1e-12, atol=1e-9)
    np.testing.assert_allclose(flow._interpolate(w, np.radians(15.0)), table_value(flow, 30, 15),
                               rtol=1e-12)
    wrap = flow._interpolate(w, np.radians(-172.5))
    np.testing.assert_allclose(wrap, 0.5 * (table_value(flow, 30, 180) +
                                            table_value(flow, 30, -165)), rtol=1e-12, atol=1e-9)


def test_many_components_interpolate_as_each_alone(spar_flow):
    """The batched excitation interpolation (set_sea's, tail_shares') gives each component
    exactly what the scalar formula gives it alone: several headings in one call, on and
    between the BEM headings, inside and beyond the grid."""
    _, flow = spar_flow
    rng = np.random.default_rng(4)
    omega = np.r_[rng.uniform(0.05, 1.2 * flow.omega[-1], 40), flow.omega[[0, 10, -1]]]
    beta = np.radians(rng.choice([0.0, 7.5, 15.0, -172.5, 90.0, 33.0], len(omega)))
    got = flow._interpolate_many(omega, beta)
    table, grid = flow.table_excitation, flow.table_omega
    for m, (w, b) in enumerate(zip(omega, beta, strict=True)):
        j0, j1, t = flow._heading_weights(float(b))
        for i in range(6):
            a = np.interp(w, grid, table[:, j0, i].real) + 1j * np.interp(w, grid,
                                                                           table[:, j0, i].imag)
            c = np.interp(w, grid, table[:, j1, i].real) + 1j * np.interp(w, grid,
                                                                           table[:, j1, i].imag)
            assert got[m, i] == a + t * (c - a)


def test_mirrored_headings_of_a_symmetric_hull(spar_flow):
    """X(−β) = diag(1, −1, 1, −1, 1, −1) X(β) (the hull is symmetric about y = 0)."""
    _, flow = spar_flow
    w = float(flow.omega[20])
    plus, minus = flow._interpolate(w, np.radians(37.0)), flow._interpolate(w, np.radians(-37.0))
    np.testing.assert_allclose(minus, plus * np.array([1, -1, 1, -1, 1, -1]), rtol=1e-9,
                               atol=1e-9 * np.abs(plus).max())


def test_a_single_heading_database_takes_that_heading_only(spar_flow):
    built, flow = spar_flow
    one = flow.db.isel(wave_direction=[int(np.argmin(np.abs(flow.db.wave_direction.values)))])
    model = Simulation(built).model
    single = PotentialFlowModel(model, built.body, one, SeaState.still(built.depth))
    single.check_sea(SeaState.regular(1.0, 10.0, built.depth, heading=np.radians(0.9)))
    with pytest.raises(ValueError, match=r"wave heading 5.0° is not covered by the BEM database: "
                                         r"headings within 1° of \[0.0\] deg work"):
        single.check_sea(SeaState.regular(1.0, 10.0, built.depth, heading=np.radians(5.0)))


def test_long_wave_limit_below_the_grid_and_taper_above(spar_flow):
    """Below ω_1 the excitation runs linearly to (0, 0, ρ g A_wp, 0, 0, 0) at ω = 0; above
    ω_N it is X(ω_N) tapered by ½(1 + cos π(ω/ω_N − 1)), zero from 2 ω_N on."""
    built, flow = spar_flow
    rho, g = built.hydro.settings.rho, built.hydro.settings.g
    a_wp = float(flow.db["waterplane_area"])
    w1, wn = float(flow.omega[0]), float(flow.omega[-1])
    x1 = flow._interpolate(w1, 0.0)
    half = flow._interpolate(0.5 * w1, 0.0)
    expected = 0.5 * x1
    expected[2] += 0.5 * rho * g * a_wp
    np.testing.assert_allclose(half, expected, rtol=1e-12)
    xn = flow._interpolate(wn, 0.0)
    np.testing.assert_allclose(flow._interpolate(1.5 * wn, 0.0), 0.5 * xn, rtol=1e-12)
    np.testing.assert_allclose(flow._interpolate(2.5 * wn, 0.0), 0.0, atol=0.0)


def test_the_environment_seas_are_covered(spar_flow):
    """The steepest sea of the spar environments (Tp 6 s, 4 ω_p = 4.2 rad/s > ω_N = 2.5): the
    tail beyond ω_N carries less than 5 % of any motion's variance, so it runs; a regular wave
    there is refused, naming the periods that work; so is a white-noise band mostly above
    ω_N, naming the motion."""
    built, flow = spar_flow
    sea = SeaState.irregular("jonswap", hs=2.0, tp=6.0, depth=built.depth, gamma=5.0,
                             n_components=40, heading=np.radians(-20.0))
    flow.check_sea(sea)
    assert sea.omega.max() > flow.omega[-1]
    with pytest.raises(ValueError, match=r"regular waves need periods 2.513–inf s"):
        flow.check_sea(SeaState.regular(0.5, 2.0, built.depth))
    white = SeaState.irregular("white", hs=0.2, tp=2.0, depth=built.depth, n_components=40,
                               omega_band=(2.0, 4.0))
    assert max(flow.tail_shares(sea).values()) < 0.05
    with pytest.raises(ValueError, match=r"waves above the last BEM frequency 2.5 rad/s, .* "
                                         r"would carry [0-9.]+ % of the \w+ motion's variance "
                                         r"\(at most 5 % allowed\)"):
        flow.check_sea(white)


def test_frequency_terms_outside_the_grid(spar_flow):
    _, flow = spar_flow
    wn = float(flow.omega[-1])
    with pytest.raises(ValueError, match=r"outside the BEM range \(0, 2.5\] rad/s: periods ≥ "
                                         r"2.513 s work"):
        flow.frequency_terms(1.1 * wn)
    a, b, _ = flow.frequency_terms(0.5 * float(flow.omega[0]))
    np.testing.assert_allclose(b, 0.5 * flow.db["radiation_damping"].values[0], rtol=1e-12)
