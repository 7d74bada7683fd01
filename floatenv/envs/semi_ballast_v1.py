"""``floatenv/SemiBallast-v1`` — the OC4-DeepCwind semi-submersible with the NREL 5 MW and a
WindFloat-style active ballast ("hull trim") system, under 30-minute episodes of
time-varying wind, turbine operation and sea (:mod:`floatenv.envs.v1`).

Why this actuator: the rotor thrust at hub height is the largest slowly varying load on a
floating wind turbine.  On ``oc4_semi`` the static pitch under the rated thrust (711 kN at
11.4 m/s, NREL 5 MW) is 3.5° (the model's own statics: 65.6 MN m of overturning moment at zero
tilt against a pitch stiffness of 1.07·10⁹ N m/rad), and it changes with the wind speed, the
wind direction and every start-up and shut-down.  Water moved between the three offset
columns, 43.3 m apart (column to the centroid of the other two), is a restoring moment
ρ g ΔV · 43.3 m of either sign in any direction: 151 m³ cancel the rated heel.  This is what
the active ballast of Principle Power's WindFloat does — a closed-loop system that pumps water
between the columns to keep the platform level as the wind's speed and direction change
(Roddier et al. 2010, *WindFloat: a floating foundation for offshore wind turbines*,
J. Renewable Sustainable Energy 2, 033104) — and it acts on the cost's pitch (and roll) term;
heave is not loaded statically (the rated thrust lowers the platform by 1 cm through the
mooring) and no ballast system can follow the wave-frequency heave.

Design (assumed, of real equipment's order — the published WindFloat descriptions give the
function, not the pump ratings): one tank in each offset column (100 m² of the 12 m column's
113 m², 6 m tall from z = −13 m, just above the base column: 600 m³), a third full in the
design (200 m³ each, 615 t of the platform's 13 473 t, which already includes its ballast
water); three 0.2 m³/s (720 m³/h) centrifugal transfer pumps in a ring between the columns
(two of them feed or empty one column at 0.4 m³/s: the rated heel is cancelled in ≈ 6.3 min),
5 m of pipe loss head, efficiency 0.7 (≈ 32 kW per pump at full rate).  Capacity: 174 MN m
towards a column pair, 87 MN m towards a single column — at least 1.3 × the largest rotor
overturning moment (67 MN m at the thrust peak of 725 kN).  No published rating of the
WindFloat transfer pumps was found; the rate is sized by the requirement (cancel the rated heel
within minutes, the time scale of a start-up, shut-down or gust front), not taken from a
datasheet.

Headroom (agents/FINDINGS.md, 2026-12-18 v1; records in ``agents/SemiBallast-v1/``): on the
held-out episodes oracle-tracking is 77.5 % [64.9, 90.1] below best-fixed (paired, 50
episodes), far past the 20 % issue 15 asks of a shipped environment; the trim it follows never
puts a tank at a limit (50 episodes).  The gain is in pitch and roll (inclination RMS 1.39° →
0.44°); heave RMS hardly changes (0.224 → 0.205 m): ballast cannot follow wave-frequency heave.
The tuned trim feedback (``feedback_tuning.json``) is −75.0 % on the same episodes:
oracle-tracking is only 10 % [5, 15] below it, the room left for a learned policy.
"""

from __future__ import annotations

import math

from floatenv.envs.ballast import BallastDesign, Pump, Tank
from floatenv.envs.v1 import BallastV1Env, v1_scenario
from floatenv.models.oc4_semi import mass_properties

#: offset columns of the OC4 semi (Robertson et al. 2014): 28.87 m from the centre line
COLUMN_RADIUS = 28.86751
COLUMN_AZIMUTHS = (60.0, 180.0, 300.0)  # deg
#: CG of the platform with the rigid NREL 5 MW, above SWL [m] (−9.79 m)
OC4_CG_Z = mass_properties(True)[1]
TANK_BOTTOM_Z = -13.0  # m, world, at the design draft
TANK_AREA, TANK_HEIGHT, TANK_FILL = 100.0, 6.0, 1.0 / 3.0
PUMP_RATE = 0.2  # m³/s


def oc4_trim_design() -> BallastDesign:
    """The three column tanks and the ring of transfer pumps (module docstring)."""
    tanks = tuple(Tank(f"column_{i + 1}", COLUMN_RADIUS * math.cos(math.radians(a)),
                       COLUMN_RADIUS * math.sin(math.radians(a)), TANK_BOTTOM_Z - OC4_CG_Z,
                       TANK_AREA, TANK_HEIGHT, TANK_FILL)
                  for i, a in enumerate(COLUMN_AZIMUTHS))
    pumps = tuple(Pump(i, (i + 1) % 3, PUMP_RATE) for i in range(3))
    # the OC4 lines' MBL is not defined (equivalent chain): observations scale tensions by
    # 10 MN, the order of a 76.6 mm R4 chain's MBL
    return BallastDesign(tanks, pumps, breaking_load=1.0e7, head_loss=5.0, efficiency=0.7)


OC4_V1_SCENARIO = v1_scenario("oc4_semi")


class SemiBallastV1Env(BallastV1Env):
    """OC4 semi with column trim tanks under the v1 loading (module docstring)."""

    name = "SemiBallast-v1"
    tank_design = staticmethod(oc4_trim_design)
    default_scenario = OC4_V1_SCENARIO
    scenarios = {"oc4_semi": OC4_V1_SCENARIO}
