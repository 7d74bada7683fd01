"""Time-varying loading of the v1 environments: wind, turbine operation and a changing sea.

An episode of a v1 environment (``floatenv/*-v1``) lasts 30 min of simulated time and carries
the loading a floating wind turbine meets over that time, drawn per episode from
:class:`LoadingRange` with the episode's own generator (or given by reset options, checked by
:func:`check_loading_options`):

* **mean wind** at hub height U(t) [m/s] that drifts (a smooth step from U₀ to U₁ over the
  episode, S(x) = 3x² − 2x³) and a mean **direction** ψ(t) [rad, the direction the wind blows
  *towards*, from +x toward +y] that veers by Δψ; or an explicit ``wind_schedule``
  (piecewise linear in (t, U, ψ));
* a **gust front** (a convective outflow or squall line): the wind rises by A_g over t_rise
  (smooth step), then decays as exp(−(t − t_g − t_rise)/t_decay), and veers by Δψ_g for good;
* **turbine operation** of the NREL 5 MW (Jonkman et al. 2009, NREL/TP-500-38060: cut-in
  3 m/s, rated 11.4 m/s, cut-out 25 m/s, rotor diameter 126 m, hub height 90 m): the rotor
  thrust follows the steady-state thrust curve :data:`THRUST_CURVE` while the turbine runs; it
  shuts down above cut-out (and restarts below :data:`RESTART_SPEED`), idles below cut-in, and
  may trip on a fault for a downtime.  A shut-down feathers the blades at the 8 °/s pitch-rate
  limit of the turbine's controller (Jonkman et al. 2009, 90° in ≈ 11 s; the thrust is
  ramped to zero over :data:`SHUTDOWN_SECONDS`), a start-up brings the rotor back over
  :data:`STARTUP_SECONDS` (assumed);
* **tower drag** (always): ½ ρ_a C_d ∫ D(z) U(z)² dz over the OC4/NREL 5 MW tower (10 m → 87.6
  m, diameter 6.5 m → 3.87 m), power-law shear U(z) = U (z / z_hub)^0.14;
* **wind–wave misalignment**: the waves of the first sea state travel at ψ₀ + δ;
* a **sea state that changes**: a second JONSWAP sea (Hs, Tp, heading of its own) replaces the
  first over a transition; the two are superposed with amplitudes √(1 − w) and √w, w a smooth
  step in time, so the wave energy moves from one to the other without a jump in the surface.

The wind load (thrust + tower drag) is one horizontal force F = T + D_t along ψ at the centre of
pressure z_cp = (T z_hub + D_t z_t) / F, set once per control step (the term
:class:`floatenv.wind.WindLoad`); it is quasi-steady: no turbulence and no aerodynamic damping
of the platform's motion (both act on time scales a ballast system cannot follow).

The schedule is computed at reset for every control step (its middle), so that an oracle
baseline can read the future (:mod:`floatenv.control.loading_oracle`) and a controller only the
present (the observation).

Thrust curve: steady-state rotor thrust of the NREL 5 MW from its FAST/OpenFAST steady-state
simulations as tabulated by NREL (``NREL/turbine-models``, ``Offshore/NREL_5MW_126_RWT_
corrected.csv``: rotor thrust with the rotor-weight contribution of the shaft tilt removed;
711 kN at rated, 725 kN at its peak, 275 kN at cut-out).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from floatenv.checks import reject_unknown
from floatenv.constants import GRAVITY
from floatenv.waves.sea import MAX_SIGNIFICANT_STEEPNESS

# ------------------------------------------------------------------------ NREL 5 MW turbine
#: Jonkman et al. (2009), NREL/TP-500-38060, Table 1-1
CUT_IN, RATED, CUT_OUT = 3.0, 11.4, 25.0  # m/s
HUB_HEIGHT = 90.0  # m above SWL
ROTOR_DIAMETER = 126.0  # m
#: restart after a high-wind cut-out once the mean wind is below this [m/s] (assumed: a
#: hysteresis is usual practice; the reference turbine defines none)
RESTART_SPEED = 20.0
#: thrust ramp of a shut-down [s]: blades to feather at the 8 °/s pitch-rate limit (90°/8 °/s)
SHUTDOWN_SECONDS = 12.0
#: thrust ramp of a start-up [s] (assumed: rotor run-up and pitch from feather to fine)
STARTUP_SECONDS = 60.0
#: (wind speed [m/s], rotor thrust [kN]) — NREL/turbine-models NREL_5MW_126_RWT_corrected.csv
THRUST_CURVE = np.array([
    (3.0, 77.66), (4.0, 121.90), (5.0, 174.88), (6.0, 236.23), (7.0, 304.55),
    (8.0, 384.00), (9.0, 485.21), (10.0, 597.48), (10.5, 650.02), (11.0, 696.60),
    (11.3, 725.25), (11.4, 711.09), (11.5, 677.65), (11.6, 654.72), (11.8, 621.40),
    (12.0, 595.94), (13.0, 514.41), (14.0, 463.93), (15.0, 426.43), (16.0, 397.20),
    (17.0, 373.66), (18.0, 354.36), (19.0, 338.30), (20.0, 324.77), (21.0, 312.72),
    (22.0, 301.23), (23.0, 291.13), (24.0, 282.71), (25.0, 275.29)])

# ----------------------------------------------------------------------------- tower drag
AIR_DENSITY = 1.225  # kg/m³ (the NREL 5 MW's design air density)
#: OC4 tower (Robertson et al. 2014, NREL/TP-5000-60601): base 10 m, D 6.5 m; top 87.6 m, D 3.87 m
TOWER_BASE, TOWER_TOP = 10.0, 87.6
TOWER_D_BASE, TOWER_D_TOP = 6.5, 3.87
#: smooth circular cylinder at supercritical Reynolds number (DNV-RP-C205, steady flow)
TOWER_CD = 0.65
#: power-law exponent of the normal wind profile offshore (IEC 61400-3)
SHEAR_EXPONENT = 0.14


def _tower_drag_factors() -> tuple[float, float]:
    """(F_t / U_hub² [N s²/m²], centre of pressure [m]) of the tower drag (trapezoid rule on
    200 strips of the tapered tower under the power-law profile)."""
    z = np.linspace(TOWER_BASE, TOWER_TOP, 201)
    d = TOWER_D_BASE + (TOWER_D_TOP - TOWER_D_BASE) * (z - TOWER_BASE) / (TOWER_TOP - TOWER_BASE)
    q = 0.5 * AIR_DENSITY * TOWER_CD * d * (z / HUB_HEIGHT) ** (2 * SHEAR_EXPONENT)
    force = float(np.trapezoid(q, z))
    return force, float(np.trapezoid(q * z, z)) / force


TOWER_DRAG_FACTOR, TOWER_CP_HEIGHT = _tower_drag_factors()


def rotor_thrust(speed) -> np.ndarray:
    """Steady-state rotor thrust [N] of the running NREL 5 MW at mean hub wind ``speed``
    [m/s] (linear in :data:`THRUST_CURVE`; 0 outside [cut-in, cut-out], where it does not run)."""
    u = np.asarray(speed, float)
    thrust = np.interp(u, THRUST_CURVE[:, 0], THRUST_CURVE[:, 1]) * 1e3
    return np.where((u >= CUT_IN) & (u <= CUT_OUT), thrust, 0.0)


def tower_drag(speed) -> np.ndarray:
    """Drag of the tower [N] at mean hub wind ``speed`` [m/s] (see the module docstring)."""
    return TOWER_DRAG_FACTOR * np.asarray(speed, float) ** 2


def smoothstep(x) -> np.ndarray:
    """S(x) = 3x² − 2x³ on [0, 1], 0 below, 1 above."""
    x = np.clip(np.asarray(x, float), 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


# --------------------------------------------------------------------------- distribution
@dataclass(frozen=True)
class LoadingRange:
    """Per-episode draws of the loading (uniform unless said otherwise; SI, angles in rad).

    Wind: the initial mean hub-height speed is Rayleigh with mean ``mean_wind`` (IEC
    61400-1 class I: V_ave = 10 m/s), capped at ``max_wind``; it drifts by a uniform
    ``wind_drift`` over the episode; the direction starts in ``direction`` and veers by
    ``direction_drift``.  A gust front comes with probability ``gust_probability``, a fault
    shut-down with ``fault_probability``; the second sea state's Hs and Tp are the first's times
    ``hs_ratio`` and ``tp_ratio`` (redrawn while steeper than breaking).
    """

    mean_wind: float = 10.0
    max_wind: float = 30.0
    wind_drift: tuple[float, float] = (-4.0, 4.0)
    direction: tuple[float, float] = (-math.radians(45.0), math.radians(45.0))
    direction_drift: tuple[float, float] = (-math.radians(30.0), math.radians(30.0))
    gust_probability: float = 0.4
    gust_amplitude: tuple[float, float] = (4.0, 12.0)
    gust_rise: tuple[float, float] = (30.0, 120.0)
    gust_decay: tuple[float, float] = (300.0, 1200.0)
    gust_veer: tuple[float, float] = (-math.radians(40.0), math.radians(40.0))
    fault_probability: float = 0.25
    downtime: tuple[float, float] = (120.0, 900.0)
    misalignment: tuple[float, float] = (-math.radians(60.0), math.radians(60.0))
    hs_ratio: tuple[float, float] = (0.6, 1.6)
    tp_ratio: tuple[float, float] = (0.85, 1.2)
    sea_veer: tuple[float, float] = (-math.radians(30.0), math.radians(30.0))
    sea_change_duration: tuple[float, float] = (300.0, 900.0)

    def describe(self) -> dict:
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in self.__dict__.items()}


# ------------------------------------------------------------------------- episode options
#: the option groups of a v1 reset and their keys, allowed ranges and units
OPTION_RANGES: dict[str, dict[str, tuple[float, float, str]]] = {
    "wind": {"speed": (0.0, 40.0, "m/s"), "speed_end": (0.0, 40.0, "m/s"),
             "direction": (-math.pi, math.pi, "rad"),
             "direction_change": (-math.pi / 2, math.pi / 2, "rad")},
    "gust": {"amplitude": (0.0, 15.0, "m/s"), "time": (0.0, math.inf, "s"),
             "rise": (10.0, 600.0, "s"), "decay": (60.0, 3600.0, "s"),
             "veer": (-math.pi / 2, math.pi / 2, "rad")},
    "shutdown": {"time": (0.0, math.inf, "s"), "downtime": (0.0, 3600.0, "s")},
    "sea_change": {"hs": (0.0, 20.0, "m"), "tp": (1.0, 30.0, "s"),
                   "heading": (-math.pi, math.pi, "rad"), "gamma": (1.0, 10.0, "-"),
                   "start": (0.0, math.inf, "s"), "duration": (0.0, 3600.0, "s")},
}
LOADING_OPTION_KEYS = ("wind", "wind_schedule", "gust", "shutdown", "misalignment", "sea_change")
MISALIGNMENT_RANGE = (-math.pi, math.pi)
#: the gust amplitude's upper bound: the extreme coherent gust of IEC 61400-1 (15 m/s)
MAX_GUST = 15.0


def _number(name: str, value: Any, low: float, high: float, unit: str) -> float:
    try:
        number = float(value)
    except (TypeError, ValueError):
        number = math.nan
    if not (math.isfinite(number) and low <= number <= high):
        raise ValueError(f"{name} must be a number in [{low:g}, {high:g}] {unit}, "
                         f"got {value!r}")
    return number


def check_wind_schedule(schedule: Any, duration: float) -> np.ndarray:
    """The ``wind_schedule`` option as an (n, 3) array of (t [s], U [m/s], ψ [rad]) rows with
    0 ≤ t ≤ duration strictly increasing, 0 ≤ U ≤ 40 m/s and |ψ| ≤ 2π; ValueError naming the
    row otherwise."""
    try:
        rows = np.asarray(schedule, dtype=float)
    except (TypeError, ValueError):
        rows = np.zeros((0, 0))
    if rows.ndim != 2 or rows.shape[1] != 3 or len(rows) < 1:
        raise ValueError("wind_schedule must be a list of [time s, speed m/s, direction rad] "
                         f"rows, got {schedule!r}")
    for i, (t, u, psi) in enumerate(rows):
        if not (math.isfinite(t) and 0.0 <= t <= duration):
            raise ValueError(f"wind_schedule[{i}] time must be in [0, {duration:g}] s, "
                             f"got {float(t):g}")
        if not (math.isfinite(u) and 0.0 <= u <= 40.0):
            raise ValueError(f"wind_schedule[{i}] speed must be in [0, 40] m/s, "
                             f"got {float(u):g}")
        if not (math.isfinite(psi) and abs(psi) <= 2 * math.pi):
            raise ValueError(f"wind_schedule[{i}] direction must be in [-2pi, 2pi] rad, "
                             f"got {float(psi):g}")
    if np.any(np.diff(rows[:, 0]) <= 0):
        raise ValueError("wind_schedule times must increase strictly, got "
                         f"{rows[:, 0].tolist()}")
    return rows


def check_loading_options(options: dict, duration: float) -> dict:
    """The loading options of a reset, checked: groups ``wind``, ``gust``, ``shutdown``,
    ``sea_change`` (dicts of :data:`OPTION_RANGES`), ``wind_schedule`` (rows of (t, U, ψ)) and
    ``misalignment`` [rad]; a ValueError names the option, its allowed range and unit.
    Times may not exceed the episode ``duration`` [s]."""
    out: dict = {}
    for group, keys in OPTION_RANGES.items():
        if group not in options:
            continue
        given = options[group]
        if not isinstance(given, dict):
            raise ValueError(f"option {group} must be a dict with keys {', '.join(keys)}, got "
                             f"{type(given).__name__}")
        reject_unknown(f"option {group}", given, keys)
        checked = {}
        for key, value in given.items():
            low, high, unit = keys[key]
            checked[key] = _number(f"{group}.{key}", value, low,
                                   duration if math.isinf(high) else high, unit)
        out[group] = checked
    if "wind_schedule" in options:
        out["wind_schedule"] = check_wind_schedule(options["wind_schedule"], duration)
    if "misalignment" in options:
        out["misalignment"] = _number("misalignment", options["misalignment"],
                                      *MISALIGNMENT_RANGE, "rad (wave heading − wind direction)")
    sea = out.get("sea_change", {})
    if sea.get("hs", 0.0) > 0.0 and "tp" in sea:
        _check_steepness("sea_change", sea["hs"], sea["tp"])
    return out


def _check_steepness(name: str, hs: float, tp: float) -> None:
    steep = 2 * math.pi * hs / (GRAVITY * tp * tp)
    if steep > MAX_SIGNIFICANT_STEEPNESS:
        hs_max = MAX_SIGNIFICANT_STEEPNESS * GRAVITY * tp * tp / (2 * math.pi)
        raise ValueError(f"{name}: hs = {hs:g} m is steeper than breaking for tp = {tp:g} s "
                         f"(2π hs/(g tp²) = {steep:.3f} > 1/15); allowed hs ≤ {hs_max:.3g} m")


# ----------------------------------------------------------------------------- schedules
@dataclass
class WindEvents:
    """The wind and turbine events of one episode (SI: m/s, rad, s)."""

    speed: float
    speed_end: float
    direction: float
    direction_change: float
    gust_amplitude: float = 0.0
    gust_time: float = 0.0
    gust_rise: float = 60.0
    gust_decay: float = 600.0
    gust_veer: float = 0.0
    shutdown_time: float | None = None
    downtime: float = 0.0
    schedule: np.ndarray | None = None  # explicit (t, U, ψ) rows replace the drift

    def describe(self) -> dict:
        out = {k: v for k, v in self.__dict__.items() if k != "schedule"}
        out["schedule"] = None if self.schedule is None else self.schedule.tolist()
        return out


def wind_history(ev: WindEvents, times: np.ndarray, duration: float
                 ) -> tuple[np.ndarray, np.ndarray]:
    """Mean hub wind speed U [m/s] and direction ψ [rad] at ``times`` [s]."""
    t = np.asarray(times, float)
    if ev.schedule is not None:
        rows = ev.schedule
        speed = np.interp(t, rows[:, 0], rows[:, 1])
        direction = np.interp(t, rows[:, 0], rows[:, 2])
    else:
        s = smoothstep(t / max(duration, 1e-9))
        speed = ev.speed + (ev.speed_end - ev.speed) * s
        direction = ev.direction + ev.direction_change * s
    if ev.gust_amplitude > 0.0:
        rise = smoothstep((t - ev.gust_time) / ev.gust_rise)
        after = np.maximum(t - ev.gust_time - ev.gust_rise, 0.0)
        speed = speed + ev.gust_amplitude * rise * np.exp(-after / ev.gust_decay)
        direction = direction + ev.gust_veer * rise
    return np.maximum(speed, 0.0), direction


def operating_fraction(ev: WindEvents, speed: np.ndarray, times: np.ndarray) -> np.ndarray:
    """Share f ∈ [0, 1] of the curve's thrust the turbine produces at each time (1: running,
    0: parked or idling): it wants to run inside [cut-in, cut-out] unless it tripped (fault
    ``shutdown_time`` for ``downtime``) or cut out in high wind (latched until the wind falls
    below :data:`RESTART_SPEED`); f moves towards that at 1/:data:`STARTUP_SECONDS` up and
    1/:data:`SHUTDOWN_SECONDS` down.  Starts in the state the first wind asks for."""
    t = np.asarray(times, float)
    out = np.zeros(len(t))
    latched = bool(speed[0] > CUT_OUT) if len(t) else False
    f = 0.0
    for k, (tk, u) in enumerate(zip(t, speed, strict=True)):
        if u > CUT_OUT:
            latched = True
        elif u < RESTART_SPEED:
            latched = False
        fault = ev.shutdown_time is not None and ev.shutdown_time <= tk \
            < ev.shutdown_time + ev.downtime
        want = 1.0 if (CUT_IN <= u <= CUT_OUT and not latched and not fault) else 0.0
        if k == 0:
            f = want
        else:
            dt = tk - t[k - 1]
            rate = dt / STARTUP_SECONDS if want > f else dt / SHUTDOWN_SECONDS
            f = min(f + rate, want) if want > f else max(f - rate, want)
        out[k] = f
    return out


@dataclass
class WindSchedule:
    """The wind load per control step (at the step's middle): speed U [m/s], direction ψ
    [rad], operating fraction f, rotor thrust T [N], tower drag D [N], total force F [N] and
    its height z_cp [m] above the mean surface."""

    times: np.ndarray
    speed: np.ndarray
    direction: np.ndarray
    fraction: np.ndarray
    thrust: np.ndarray
    drag: np.ndarray

    @property
    def force(self) -> np.ndarray:
        return self.thrust + self.drag

    @property
    def height(self) -> np.ndarray:
        """Centre of pressure z_cp = (T z_hub + D z_t) / (T + D) [m] (hub height at F = 0)."""
        f = self.force
        safe = np.where(f > 0, f, 1.0)
        return np.where(f > 0, (self.thrust * HUB_HEIGHT + self.drag * TOWER_CP_HEIGHT) / safe,
                        HUB_HEIGHT)


def wind_schedule(ev: WindEvents, times: np.ndarray, duration: float) -> WindSchedule:
    """The :class:`WindSchedule` of ``ev`` at ``times`` [s]."""
    speed, direction = wind_history(ev, times, duration)
    fraction = operating_fraction(ev, speed, times)
    thrust = fraction * rotor_thrust(np.clip(speed, CUT_IN, CUT_OUT))
    return WindSchedule(np.asarray(times, float), speed, direction, fraction, thrust,
                        tower_drag(speed))


@dataclass
class SeaChange:
    """Two JONSWAP sea states and the transition between them (SI: m, s, rad)."""

    hs: tuple[float, float]
    tp: tuple[float, float]
    gamma: tuple[float, float]
    heading: tuple[float, float]
    seeds: tuple[int, int]
    start: float
    duration: float

    def weight(self, t) -> np.ndarray:
        """w(t) ∈ [0, 1]: the second sea's share of the wave energy."""
        if self.duration <= 0.0:
            return np.where(np.asarray(t, float) >= self.start, 1.0, 0.0)
        return smoothstep((np.asarray(t, float) - self.start) / self.duration)

    def hs_at(self, t: float) -> float:
        w = float(self.weight(t))
        return math.sqrt((1 - w) * self.hs[0] ** 2 + w * self.hs[1] ** 2)

    def describe(self) -> dict:
        return {k: list(v) if isinstance(v, tuple) else v for k, v in self.__dict__.items()}


@dataclass
class EpisodeLoading:
    """Everything time-varying of one v1 episode: the wind events and their schedule per
    control step, the sea change and the wind–wave misalignment [rad]."""

    events: WindEvents
    schedule: WindSchedule
    sea: SeaChange
    misalignment: float
    extras: dict = field(default_factory=dict)

    def describe(self) -> dict:
        s = self.schedule
        return {"wind": self.events.describe(), "sea_change": self.sea.describe(),
                "misalignment": self.misalignment,
                "thrust_mean_N": float(np.mean(s.thrust)), "thrust_max_N": float(s.thrust.max()),
                "speed_range_m_s": [float(s.speed.min()), float(s.speed.max())],
                "operating_share": float(np.mean(s.fraction)),
                "start_ups": int(np.sum(np.diff((s.fraction > 0.5).astype(int)) > 0)),
                "shut_downs": int(np.sum(np.diff((s.fraction > 0.5).astype(int)) < 0))}


def draw_loading(rng: np.random.Generator, r: LoadingRange, duration: float, times: np.ndarray,
                 sea0: dict, given: dict, still: bool, calm_wind: bool) -> EpisodeLoading:
    """Draw one episode's loading (the draws always happen, in a fixed order, so that a given
    option leaves every other draw as it was); ``sea0``: the first sea (hs, tp, gamma, phase
    seed); ``still``: still water throughout; ``calm_wind``: no wind at all."""
    u0 = min(float(r.mean_wind * math.sqrt(4 / math.pi) * math.sqrt(-math.log(
        1.0 - rng.uniform()))), r.max_wind)  # Rayleigh of mean r.mean_wind
    u1 = float(np.clip(u0 + rng.uniform(*r.wind_drift), 0.0, r.max_wind))
    psi0 = float(rng.uniform(*r.direction))
    dpsi = float(rng.uniform(*r.direction_drift))
    gust = rng.uniform() < r.gust_probability
    g_amp, g_time = float(rng.uniform(*r.gust_amplitude)), float(rng.uniform(0, 0.8 * duration))
    g_rise, g_decay = float(rng.uniform(*r.gust_rise)), float(rng.uniform(*r.gust_decay))
    g_veer = float(rng.uniform(*r.gust_veer))
    fault = rng.uniform() < r.fault_probability
    f_time, f_down = float(rng.uniform(0, 0.9 * duration)), float(rng.uniform(*r.downtime))
    delta = float(rng.uniform(*r.misalignment))
    hs_ratio, tp_ratio = float(rng.uniform(*r.hs_ratio)), float(rng.uniform(*r.tp_ratio))
    sea_veer = float(rng.uniform(*r.sea_veer))
    s_start = float(rng.uniform(0.0, 0.7 * duration))
    s_dur = float(rng.uniform(*r.sea_change_duration))
    gamma1 = float(rng.uniform(1.0, 5.0))
    seed1 = int(rng.integers(0, 2**31 - 1))

    wind = given.get("wind", {})
    ev = WindEvents(wind.get("speed", u0), wind.get("speed_end", wind.get("speed", u1)
                                                     if "speed" in wind else u1),
                    wind.get("direction", psi0), wind.get("direction_change", dpsi))
    g = given.get("gust", {})
    if gust or g:
        ev.gust_amplitude = g.get("amplitude", g_amp)
        ev.gust_time, ev.gust_rise = g.get("time", g_time), g.get("rise", g_rise)
        ev.gust_decay, ev.gust_veer = g.get("decay", g_decay), g.get("veer", g_veer)
    s = given.get("shutdown", {})
    if fault or s:
        ev.shutdown_time, ev.downtime = s.get("time", f_time), s.get("downtime", f_down)
    if "wind_schedule" in given:
        ev.schedule = given["wind_schedule"]
    if calm_wind:
        ev = WindEvents(0.0, 0.0, ev.direction, 0.0)
    schedule = wind_schedule(ev, times, duration)
    delta = given.get("misalignment", delta)

    change = given.get("sea_change", {})
    hs0, tp0 = sea0["hs"], sea0["tp"]
    tp1 = change.get("tp", float(np.clip(tp0 * tp_ratio, 3.0, 25.0)))
    hs_lim = MAX_SIGNIFICANT_STEEPNESS * GRAVITY * tp1 * tp1 / (2 * math.pi)
    hs1 = change.get("hs", min(hs0 * hs_ratio, 0.98 * hs_lim))
    if still:
        hs0 = hs1 = 0.0
    at_change = float(np.interp(s_start, times, schedule.direction)) if len(times) else psi0
    heading0 = sea0["heading"] if sea0.get("heading") is not None else ev.direction + delta
    heading1 = change.get("heading", at_change + delta + sea_veer)
    sea = SeaChange((hs0, hs1), (tp0, tp1), (sea0["gamma"], change.get("gamma", gamma1)),
                    (_wrap(heading0), _wrap(heading1)), (sea0["seed"], seed1),
                    change.get("start", s_start), change.get("duration", s_dur))
    return EpisodeLoading(ev, schedule, sea, delta)


def _wrap(angle: float) -> float:
    """``angle`` [rad] in (−π, π]."""
    return float(math.atan2(math.sin(angle), math.cos(angle)))
