"""How much of the rotor's overturning moment winches on the mooring lines can cancel, on the
two v1 platforms (oc4_semi's three catenary lines, deepcwind_spar's three delta lines): the
evidence behind "no tension-controlled v1 layout" (agents/FINDINGS.md, issue 15).

    python scripts/v1_tension_lever.py [OUT.json]

For the rated thrust (711 kN at the 90 m hub, NREL 5 MW) along ψ, the platform's static
equilibrium with roll and pitch held at zero (Newton on surge, sway, heave and yaw, the model's
own static forces: hydrostatics, gravity, the catenary lines) leaves the moment a trim system
must supply, M_res (:func:`floatenv.control.loading_oracle.residual_moment_table`, the same
construction).  Each line's top segment is then paid out or hauled in by ΔL on a grid of
T/4 steps within ±T (9³ combinations; :class:`floatenv.envs.lines.MooringLines`, as the
winches of the ``*Tension`` environments do) and M_res solved again.  Printed per travel T and
direction ψ: the best combination's |M_res| against the nominal lines', the share of the moment
cancelled, the largest fairlead tension and the surge offset along ψ it costs — with no limit,
with the lines below the allowable tension (MBL / 1.67, API RP 2SK intact; :data:`ENVS`), and
with that and the offset within 15 % of the 200 m depth (30 m, a usual limit of the power
cable and risers).  ≈ 2 min on one core.
"""

from __future__ import annotations

import itertools
import json
import math
import sys

import gymnasium as gym
import mujoco
import numpy as np

import floatenv  # noqa: F401  (registers the environments)
from floatenv.envs.lines import MooringLines
from floatenv.envs.loading import HUB_HEIGHT
from floatenv.mooring.tendons import line_tension
from floatenv.statics import StaticsError, equilibrium

THRUST = 711.09e3  # N, NREL 5 MW at rated wind speed (Jonkman et al. 2009)
TRAVELS = (30.0, 100.0)  # m: SemiTension-v0's winch travel, and three times it
SAFETY_FACTOR = 1.67  # API RP 2SK, intact
MAX_OFFSET = 30.0  # m, 15 % of the 200 m depth of both platforms
#: MBL [N]: oc4_semi's equivalent chain at the 10 MN scale of SemiBallast-v1's observation;
#: deepcwind_spar's lines as SparTension-v0's winch design
ENVS = {"floatenv/SemiBallast-v1": 1.0e7, "floatenv/SparBallast-v1": 9.0e6}
DIRECTIONS = (0.0, 30.0, 60.0)  # deg: the three lines repeat every 120°, mirror at 60°


def residual(env, lines: MooringLines, offsets: np.ndarray, psi: float) -> tuple:
    """(|M_res| [N m], surge offset along ψ [m], largest fairlead tension [N]) at line
    offsets [m] (∞ where the lines leave no equilibrium)."""
    sim = env.sim
    lines.set_lengths(lines.nominal_lengths + offsets)
    b = sim.body_id
    hub_world = np.array([sim.data.xpos[b][0], sim.data.xpos[b][1], HUB_HEIGHT])
    hub = sim.data.xmat[b].reshape(3, 3).T @ (hub_world - sim.data.xpos[b])
    with sim.probe() as probe:
        still = probe.prepare

        def prepare(d, still=still):
            still(d)
            env.wind.block(d)[:5] = [THRUST, psi, *hub]

        probe.prepare = prepare
        try:
            q = equilibrium(probe, sim._reset_qpos(), free=[0, 1, 2, 5], iterations=40,
                            refresh=True, max_step=5.0, force_tolerance=1.0)
        except StaticsError:  # no equilibrium at these lengths: not a setting to use
            return math.inf, math.nan, math.inf
        f = probe.force(q)
        tension = [line_tension(sim.model, probe.data, t) for t in lines.tendon_ids]
        if lines.catenary is not None:
            tension += list(lines.catenary.output(probe.data, "fairlead_tension"))
    mat = np.empty(9)
    mujoco.mju_quat2Mat(mat, q[3:7])
    moment = (mat.reshape(3, 3) @ f[3:6])[:2]
    return float(np.hypot(*moment)), float(q[0] * math.cos(psi) + q[1] * math.sin(psi)), \
        float(max(tension))


def main() -> None:
    out = {env_id: lever(env_id, mbl) for env_id, mbl in ENVS.items()}
    if len(sys.argv) > 1:
        with open(sys.argv[1], "w") as f:
            json.dump(out, f, indent=1)


def lever(env_id: str, mbl: float) -> list[dict]:
    """The rows of one platform, its lines' breaking load ``mbl`` [N] (module docstring)."""
    env = gym.make(env_id).unwrapped
    env.reset(seed=0)
    lines = MooringLines(env.sim, mbl)
    allowable = mbl / SAFETY_FACTOR
    out = []
    steps = np.linspace(-1.0, 1.0, 9)
    for travel, deg in itertools.product(TRAVELS, DIRECTIONS):
        psi = math.radians(deg)
        nominal = residual(env, lines, np.zeros(lines.n), psi)
        rows = [residual(env, lines, travel * np.array(c), psi) + (travel * np.array(c),)
                for c in itertools.product(steps, repeat=lines.n)]
        limits = {"none": lambda r: True, "tension": lambda r: r[2] <= allowable,
                  "tension_offset": lambda r: r[2] <= allowable and abs(r[1]) <= MAX_OFFSET}
        row = {"travel_m": travel, "direction_deg": deg, "M_res_nominal_MNm": nominal[0] / 1e6,
               "surge_nominal_m": nominal[1], "max_tension_nominal_MN": nominal[2] / 1e6}
        for name, ok in limits.items():
            best = min((r for r in rows if ok(r)), key=lambda r: r[0], default=nominal + (
                np.zeros(lines.n),))
            row[name] = {"M_res_MNm": best[0] / 1e6, "cancelled": 1 - best[0] / nominal[0],
                         "offsets_m": best[3].tolist(), "surge_m": best[1],
                         "max_tension_MN": best[2] / 1e6}
            print(f"{env.built.name}, T = ±{travel:g} m, ψ = {deg:g}°, limits {name}: |M_res| "
                  f"{nominal[0] / 1e6:.1f} → {best[0] / 1e6:.1f} MN m "
                  f"({100 * row[name]['cancelled']:.1f} % cancelled, ΔL {best[3].tolist()} m), "
                  f"surge {nominal[1]:.1f} → {best[1]:.1f} m, max tension "
                  f"{nominal[2] / 1e6:.2f} → {best[2] / 1e6:.2f} MN", flush=True)
        out.append(row)
    lines.set_lengths(lines.nominal_lengths)
    return out


if __name__ == "__main__":
    main()
