"""Simulation: reported velocities are the time derivatives of the reported motions."""

from __future__ import annotations

import numpy as np
import pytest

from floatenv.models import build
from floatenv.simulation import Simulation


@pytest.mark.parametrize("name", ["deepcwind_spar", "spar_heaveplate"])
def test_velocities_are_the_derivative_of_the_motions(name):
    """Central difference of motions() against velocities() during a pitch decay — on models
    whose CG lies far from the body origin (a body-origin/CG mix-up doubles the lever arm)."""
    sim = Simulation(build(name))
    sim.displace({"pitch": 0.03})
    sim.step(30)
    before = sim.motions()
    sim.step(1)
    velocity = sim.velocities()
    sim.step(1)
    after = sim.motions()
    rate = (after - before) / (2 * sim.model.opt.timestep)
    for j in (0, 2, 4):  # surge, heave, pitch
        assert velocity[j] == pytest.approx(rate[j], rel=0.02, abs=1e-7)


def test_settle_keeps_the_design_pose_bit_for_bit(make_sim):
    """The design is its own equilibrium: ``reset(settle=True)`` changes nothing (passive
    records stay identical)."""
    sim = make_sim(build("deepcwind_spar"))
    sim.reset()
    design = sim.data.qpos.copy()
    sim.reset(settle=True)
    assert np.array_equal(sim.data.qpos, design)


@pytest.mark.parametrize("name", ["spar_heaveplate", "deepcwind_spar"])
def test_settle_sinks_added_weight_by_its_hydrostatic_deflection(make_sim, name):
    """1 % more mass at the same CoM: the settled pose sinks by Δm g / K33 (the waterline
    column is straight-walled, so the hydrostatic restoring force is linear in heave) and
    stays there in still water."""
    from floatenv.analysis.linear import linearise

    sim = make_sim(build(name))
    k33 = linearise(sim).stiffness[2, 2]
    mass = float(sim.model.body_mass[sim.body_id])
    sim.model.body_mass[sim.body_id] = 1.01 * mass
    sim.reset(settle=True)
    start = sim.motions()
    assert start[2] == pytest.approx(-0.01 * mass * 9.81 / k33, rel=2e-3)
    assert np.allclose(start[[0, 1, 3, 4]], 0.0, atol=1e-9)
    sim.step(2000)
    assert np.allclose(sim.motions(), start, atol=1e-6 * abs(start[2]))


@pytest.mark.parametrize("name", ["deepcwind_spar", "spar_heaveplate"])
def test_native_state_check_passes_what_the_python_check_passes(name):
    """check_state's native fast path passes a state exactly when the Python checks (which
    name what failed) would: sound, non-finite, run away, heeled and grounded states."""
    from floatenv.simulation import SimulationDiverged

    sim = Simulation(build(name))
    limits = sim.limits
    depth = sim.built.depth

    def python_passes() -> bool:
        fast, sim._state_passes = sim._state_passes, lambda: False
        try:
            sim.check_state()
        except SimulationDiverged:  # LimitExceeded too
            return False
        finally:
            sim._state_passes = fast
        return True

    cases = {"sound": {}, "surge": {"surge": 0.3}, "run away": {"surge": 11.0 * max(depth, 1)},
             "grounded": {"heave": -2.0 * depth}}
    if limits is not None:
        cases["heeled"] = {"pitch": 1.2 * limits.max_inclination}
        cases["within"] = {"pitch": 0.8 * limits.max_inclination}
    verdicts = {}
    for case, offsets in [*cases.items(), ("nan", None)]:
        sim.reset(offsets or {})
        if offsets is None:
            sim.data.qvel[0] = np.nan
        sim._kinematics()
        verdicts[case] = sim._state_passes()
        assert verdicts[case] == python_passes(), case
    assert verdicts["sound"] and verdicts["surge"] and not verdicts["nan"]
    assert not verdicts["run away"] and not verdicts["grounded"]
    assert limits is None or (verdicts["within"] and not verdicts["heeled"])
    sim.close()
