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
