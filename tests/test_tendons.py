"""Tendon lines and winches: a line pulls but never pushes; a winch is rate- and range-limited."""

from __future__ import annotations

import numpy as np
import pytest

from floatenv.models import build
from floatenv.mooring import Winch
from floatenv.simulation import Simulation


@pytest.fixture()
def sim():
    s = Simulation(build("spar_heaveplate", damping="drag"))
    yield s
    s.close()


def test_winch_speed_and_range_limits(sim):
    winch = Winch("line_0", max_speed=0.05, min_length=4.0, max_length=5.5)
    start = winch.length(sim.model)
    assert winch.drive(sim.model, -1.0, 2.0) == pytest.approx(start - 0.1)  # clipped to 5 cm/s
    assert winch.drive(sim.model, +1.0, 100.0) == pytest.approx(5.5)  # clipped to max_length
    assert winch.drive(sim.model, -1.0, 100.0) == pytest.approx(4.0)


def test_hauling_in_one_line_pulls_the_platform_towards_its_anchor(sim):
    assert np.all(sim.line_tensions() == 0.0)  # slack at rest
    winch = Winch("line_0", max_speed=0.05, min_length=4.0, max_length=5.5)
    peak = np.zeros(4)
    for _ in range(200):  # 10 s of hauling at 5 cm/s: 0.5 m, beyond the 0.3 m of slack
        winch.drive(sim.model, -0.05, 0.05)
        sim.step(10)
        tensions = sim.line_tensions()
        assert np.all(tensions >= 0.0)
        peak = np.maximum(peak, tensions)
    assert peak[0] > 1.0  # the hauled line pulled …
    assert np.all(peak[[1, 3]] == 0.0)  # … the side lines never did
    # nothing restrains surge but the slack lines: the spar follows line_0 to its anchor
    assert sim.motions()[0] > 0.1


@pytest.mark.parametrize("kwargs, name", [
    ({"max_speed": 0.0, "min_length": 1.0, "max_length": 2.0}, "max_speed"),
    ({"max_speed": 0.1, "min_length": 2.0, "max_length": 1.0}, "min_length < max_length"),
])
def test_bad_winch_limits(kwargs, name):
    with pytest.raises(ValueError, match=name):
        Winch("line_0", **kwargs)


def test_unknown_line(sim):
    with pytest.raises(ValueError, match="no tendon"):
        Winch("nope", 0.1, 1.0, 2.0).drive(sim.model, 0.0, 0.1)


def test_line_tensions_are_those_of_the_accepted_state(sim):
    """After a step the tendon lengths and rates are the accepted state's, not those of the
    integrator's last stage: the same as a fresh evaluation of that state."""
    import mujoco

    sim.reset({"surge": 2.0, "pitch": 0.02})  # a free oscillation: the lines stretch and move
    sim.step(7)
    data = mujoco.MjData(sim.model)
    data.qpos[:], data.qvel[:] = sim.data.qpos, sim.data.qvel
    mujoco.mj_kinematics(sim.model, data)
    mujoco.mj_comPos(sim.model, data)
    mujoco.mj_tendon(sim.model, data)
    np.testing.assert_array_equal(sim.data.ten_length, data.ten_length)
    rate = data.ten_J.reshape(sim.model.ntendon, sim.model.nv) @ sim.data.qvel
    np.testing.assert_allclose(sim.data.ten_velocity, rate, rtol=0, atol=1e-12)
    assert np.any(np.abs(sim.data.ten_velocity) > 1e-6)  # the lines move: a real check
