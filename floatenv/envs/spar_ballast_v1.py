"""``floatenv/SparBallast-v1`` (candidate, **not shipped**) — the DeepCwind/OC3-Hywind spar
with the NREL 5 MW and ballast tanks *off* the axis, under the v1 loading
(:mod:`floatenv.envs.v1`).

Headroom (agents/FINDINGS.md, 2026-12-18 v1; records in ``agents/SparBallast-v1/``): on the
held-out episodes oracle-tracking is only 10.9 % [8.3, 13.4] below best-fixed (paired, 50
episodes), short of the 20 % a shipped environment needs (issue 15), and the quasi-static trim
it follows needs more moment than the tanks hold on 78.5 % of the control steps (median
largest moment needed per episode 85 MN m against 24 MN m of authority).  The limit is the
lever, not the pumps: a spar's lever is its radius, and cancelling the rated 113 MN m at 3.8 m
would take ≈ 2 900 m³ moved across the hull, a third of its 8 030 m³ displacement.  The class
stays registered so that the study can be reproduced; no agent is trained on it.

Why off the axis: the v0 spar's tanks sit on its axis and only move the CG up or down (the
best setting was the tank limit in every sea, agents/FINDINGS.md).  Water moved across the
hull is a restoring moment against the rotor's overturning moment, as on the semi — but the
lever is the hull's radius: four quadrant tanks in the 9.4 m column (inner diameter 9.0 m,
15.9 m² each, centroids 4r/3π = 1.91 m off both axes) move their water 3.82 m across, against
the 113 MN m overturning moment of the rated thrust at zero tilt (the static pitch is 4.8°).

Design (assumed, generous): the four quadrants of the lowest 40 m of the column (from the
keel at z = −118 m to −78 m, where a spar carries its ballast; 636 m³ each), half full in the
design (2 544 m³ of the spar's 7 980 t is water at 1025 kg/m³: 2 608 t; the model's mass
already includes it), four 0.3 m³/s (1 080 m³/h) transfer pumps in a ring between
neighbouring quadrants (two of them fill or empty a side at 0.6 m³/s).  Capacity: 636 m³
across 3.82 m = 24 MN m, 21 % of the rated overturning moment; getting there takes 18 min.
Hydrodynamics: strip theory with Morison drag (``damping=drag``): without it the model's pitch
is undamped (ζ ≈ 0) and every start-up and shut-down would ring for the rest of the episode.
"""

from __future__ import annotations

import math

from floatenv.envs.ballast import BallastDesign, Pump, Tank
from floatenv.envs.v1 import BallastV1Env, v1_scenario

INNER_RADIUS = 4.5  # m (9.4 m column, 0.2 m of wall and stiffening)
QUADRANT_CENTROID = 4 * INNER_RADIUS / (3 * math.pi)  # m from both axes
#: CG of the DeepCwind spar above the keel (floatenv.models.deepcwind_spar, kg = 41.23 m);
#: keel 120 m below SWL
KEEL_Z, SPAR_KG = -120.0, 41.23
TANK_BOTTOM_Z, TANK_HEIGHT, PUMP_RATE = -118.0, 40.0, 0.3


def spar_quadrant_design() -> BallastDesign:
    """Four quadrant tanks and a ring of pumps (module docstring)."""
    area = math.pi * INNER_RADIUS**2 / 4
    c = QUADRANT_CENTROID
    corners = ((c, c), (-c, c), (-c, -c), (c, -c))
    bottom = TANK_BOTTOM_Z - (KEEL_Z + SPAR_KG)
    tanks = tuple(Tank(f"quadrant_{i + 1}", x, y, bottom, area, TANK_HEIGHT, 0.5)
                  for i, (x, y) in enumerate(corners))
    pumps = tuple(Pump(i, (i + 1) % 4, PUMP_RATE) for i in range(4))
    return BallastDesign(tanks, pumps, breaking_load=9.0e6, head_loss=5.0, efficiency=0.7)


SPAR_V1_SCENARIO = v1_scenario("deepcwind_spar", model_params={"damping": "drag"})


class SparBallastV1Env(BallastV1Env):
    """Spar with off-axis quadrant tanks under the v1 loading (module docstring)."""

    name = "SparBallast-v1"
    tank_design = staticmethod(spar_quadrant_design)
    default_scenario = SPAR_V1_SCENARIO
    scenarios = {"deepcwind_spar": SPAR_V1_SCENARIO}
