"""Shared base of the floatenv control environments (Gymnasium API).

One control step lasts ``control_dt`` seconds of physics (many MuJoCo steps of the model's
time step): the action is held over it (zero-order hold), the actuators (pumps, winches) are
integrated at every physics step, and the reward is the mean over the physics steps of

    cost = w_h (ζ₃ / h_ref)² + w_p (ζ₄² + ζ₅²) / θ_ref² + E / E_ref          (reward = −cost)

with heave ζ₃ [m], roll ζ₄ and pitch ζ₅ [rad] at the CG relative to the still-water,
no-wind equilibrium (the pitch term counts the inclination, roll included, because the wave
heading varies), and E [J] the electrical energy of the actuators over the step.  ``info``
carries every term in physical units.

Each episode draws its environment from :class:`EnvironmentRange` with the episode's own
generator: a long-crested JONSWAP sea (Hs, Tp, γ, heading; steeper than 2π Hs/(g Tp²) = 1/15
is redrawn) and a steady wind load F [N] (wind-turbine thrust or topside wind) acting at
``wind_height`` above the mean surface along the wave heading; with ``drift=True`` Hs and F
change linearly during the episode.  Waves and wind grow over ``ramp_seconds``; the first
``warmup_seconds`` of physics run inside :meth:`reset` with the actuators idle, so an episode
starts from a developed sea.

Observation (float32, clipped to ±20), all scaled to order one: the six motions at the CG
(heave, surge, sway / h_ref; angles / θ_ref) and their velocities (/ the same scales × ω_ref,
ω_ref = 2π / mean Tp); roll and pitch low-pass filtered (first order, τ = 2 mean Tp = 20 s
at full scale, / θ_ref: the steady heel under the waves, as a ballast control system's
inclinometers are filtered); a wave probe at the origin — the last 8 elevations over two
control steps / Hs_max (with ``preview``, also the next 8, as a wave radar would give); the
current Hs / Hs_max, Tp / Tp_max, wind load / wind_max and the heading's cos and sin (a
sea-state estimate as from a wave buoy and the turbine or wind sensors); the actuator state
(tank fills 2f − 1, or line pay-out / travel) and every line's tension / breaking load.
Actions: [−1, 1] per pump or winch, mapped to a flow rate or a line speed.

Start: every episode starts from ``start_state`` (an actuator state, e.g. the best-fixed
setting the agents in ``agents/`` start from; None: the nominal design) unless the reset
options give one; the physics then starts at that state's still-water static equilibrium
(heel, trim, offset: :meth:`floatenv.simulation.Simulation.static_equilibrium`), not at the
design's pose,
from which moved ballast or line would release a lightly damped free oscillation (a semi's
pitch swinging ±1.2° through the episode) that a controller could be rewarded for damping.
``calm_fraction`` (training only) makes that share of the episodes still water without wind,
starting from the nominal design, so that an agent also learns to leave a platform at rest
alone; the choice comes from its own generator, so the other episodes are the same as with
``calm_fraction = 0``.  ``calm_weight`` (training only) multiplies the reward of those calm
episodes: their whole cost (a policy that pumps or winches needlessly pays a few hundredths per
step) is a few per cent of a wave episode's, and without it their gradient is lost in the
spread of the wave episodes' returns; ``info["cost_*"]`` stay the physical, unweighted terms.

Seeds: ``reset(seed=s)`` makes episode ``s`` (its environment drawn from
``default_rng(s)``); a reset without a seed draws the next episode seed from the environment's
generator in ``[0, EVAL_SEED_BASE)``.  Evaluation uses seeds ≥ ``EVAL_SEED_BASE``, training
``--seed`` must be smaller, so evaluation episodes are disjoint from training episodes by
construction.
"""

from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field, replace
from typing import Any

import gymnasium as gym
import numpy as np

from floatenv.checks import reject_unknown
from floatenv.constants import GRAVITY
from floatenv.waves.sea import MAX_SIGNIFICANT_STEEPNESS

#: evaluation episode seeds start here; training seeds (and their derived episodes) lie below
EVAL_SEED_BASE = 1_000_000_000
#: cost per remaining control step added when an episode terminates early (line break, tank
#: limit, divergence), so that ending an episode never pays
TERMINAL_COST_PER_STEP = 10.0
OBS_CLIP = 20.0
#: time constant of the filtered inclination in the observation, in mean peak periods of the
#: scenario's range (20 s at full scale: Tp 6–14 s)
TILT_FILTER_PERIODS = 2.0
OPTION_KEYS = ("sea_state", "actuator_state", "drift")
SEA_KEYS = ("hs", "tp", "gamma", "heading", "wind")


@dataclass(frozen=True)
class EnvironmentRange:
    """Per-episode draws (uniform): Hs [m], Tp [s], γ [-], heading [rad], wind force [N]."""

    hs: tuple[float, float]
    tp: tuple[float, float]
    gamma: tuple[float, float] = (1.0, 5.0)
    heading: tuple[float, float] = (-math.radians(20.0), math.radians(20.0))
    wind: tuple[float, float] = (0.0, 0.0)
    drift: tuple[float, float] = (0.7, 1.3)  # end/start ratio of Hs and wind when drifting

    def describe(self) -> dict:
        return {"hs_m": list(self.hs), "tp_s": list(self.tp), "gamma": list(self.gamma),
                "heading_rad": list(self.heading), "wind_N": list(self.wind),
                "drift_ratio": list(self.drift)}


@dataclass(frozen=True)
class Scenario:
    """Everything model-specific an environment needs besides its actuators.

    Attributes:
        model: registered model name; ``model_params`` its parameters.
        ranges: the episode distribution.
        control_dt: control step [s]; ``episode_seconds`` episode length [s] (after warm-up).
        ramp_seconds, warmup_seconds: wave/wind start-up ramp and the warm-up run in reset [s].
        heave_ref [m], tilt_ref [rad], energy_ref [J per control step]: cost scales.
        wind_height: height of the wind load's point of action above the mean surface [m].
        n_components: wave components per sea state.
        physics_dt: physics time step [s] (None: the model's).
        max_tilt: inclination [rad] beyond which the episode ends (``"inclination"``; the
            model's own limits, :mod:`floatenv.limits`, apply too).
    """

    model: str
    ranges: EnvironmentRange
    control_dt: float
    episode_seconds: float
    ramp_seconds: float
    warmup_seconds: float
    heave_ref: float
    tilt_ref: float
    energy_ref: float
    wind_height: float = 0.0
    model_params: dict = field(default_factory=dict)
    n_components: int = 40
    physics_dt: float | None = None
    max_tilt: float = math.radians(25.0)
    weights: tuple[float, float] = (1.0, 1.0)  # heave, tilt


@dataclass
class EpisodeSea:
    """The environment of one episode (SI: m, s, rad, N)."""

    hs: float
    tp: float
    gamma: float
    heading: float
    wind: float
    phase_seed: int
    hs_end: float
    wind_end: float

    def describe(self) -> dict:
        return {"hs": self.hs, "tp": self.tp, "gamma": self.gamma, "heading": self.heading,
                "wind": self.wind, "phase_seed": self.phase_seed, "hs_end": self.hs_end,
                "wind_end": self.wind_end}


def check_sea_values(values: dict[str, Any]) -> dict[str, float]:
    """Validate a sea-state dict (keys ``hs, tp, gamma, heading, wind``); ValueError names the
    key and its allowed range (including the breaking limit 2π Hs/(g Tp²) ≤ 1/15)."""
    if not isinstance(values, dict):
        raise ValueError(f"sea_state must be a dict with keys {', '.join(SEA_KEYS)}, "
                         f"got {type(values).__name__}")
    reject_unknown("sea_state", values, SEA_KEYS)
    out: dict[str, float] = {}
    for key, value in values.items():
        try:
            number = float(value)
        except (TypeError, ValueError):
            raise ValueError(f"sea_state.{key} must be a number, got {value!r}") from None
        if not math.isfinite(number):
            raise ValueError(f"sea_state.{key} must be finite, got {value!r}")
        out[key] = number
    if "hs" in out and not 0.0 <= out["hs"] <= 30.0:
        raise ValueError(f"sea_state.hs must be in [0, 30] m, got {out['hs']:g}")
    if "tp" in out and not 0.2 <= out["tp"] <= 30.0:
        raise ValueError(f"sea_state.tp must be in [0.2, 30] s, got {out['tp']:g}")
    if "gamma" in out and not 1.0 <= out["gamma"] <= 10.0:
        raise ValueError(f"sea_state.gamma must be in [1, 10], got {out['gamma']:g}")
    if "heading" in out and not -math.pi <= out["heading"] <= math.pi:
        raise ValueError(f"sea_state.heading must be in [-pi, pi] rad, got {out['heading']:g}")
    if "wind" in out and not 0.0 <= out["wind"] <= 1e8:
        raise ValueError(f"sea_state.wind must be in [0, 1e8] N, got {out['wind']:g}")
    if "hs" in out and "tp" in out and out["hs"] > 0:
        steep = 2 * math.pi * out["hs"] / (GRAVITY * out["tp"] ** 2)
        if steep > MAX_SIGNIFICANT_STEEPNESS:
            hs_max = MAX_SIGNIFICANT_STEEPNESS * GRAVITY * out["tp"] ** 2 / (2 * math.pi)
            raise ValueError(f"sea_state: hs = {out['hs']:g} m is steeper than breaking for "
                             f"tp = {out['tp']:g} s (2π hs/(g tp²) = {steep:.3f} > 1/15); "
                             f"allowed hs ≤ {hs_max:.3g} m")
    return out


def checked_action(action, shape: tuple[int, ...]) -> np.ndarray:
    """``action`` as a float array clipped to [−1, 1]; ValueError (naming the allowed shape or
    range) for a wrong shape, NaN/inf or a value outside [−1, 1]."""
    try:
        if action is None or isinstance(action, (str, bytes, dict)):
            raise TypeError
        a = np.asarray(action, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"action must be an array of shape {shape} with values in [-1, 1], "
                         f"got {action!r}") from None
    if a.shape != shape and not (a.ndim == 0 and shape == (1,)):  # a (1, n) row is refused
        raise ValueError(f"action must have shape {shape}, got {a.shape}")
    a = a.reshape(-1)
    if not np.all(np.isfinite(a)):
        raise ValueError(f"action must be finite (no NaN/inf), got {a.tolist()}")
    if np.any(np.abs(a) > 1.0 + 1e-6):
        raise ValueError(f"action must lie in [-1, 1] (the action space), got {a.tolist()}")
    return np.clip(a, -1.0, 1.0)


def _actuator_array(state: Any) -> np.ndarray | None:
    """An actuator state as a float array (None passes through); ValueError, not TypeError,
    for something that is not numbers (the actuators check its shape and range)."""
    if state is None:
        return None
    try:
        return np.asarray(state, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"actuator_state must be a list of numbers (tank fills 2f − 1 or line "
                         f"pay-outs), got {state!r}") from None


def _number_in(name: str, value: Any, low: float, high: float) -> float:
    """``float(value)`` if it lies in [low, high], else a ValueError naming ``name``."""
    try:
        number = float(value)
    except (TypeError, ValueError):
        number = math.nan
    if not low <= number <= high:
        raise ValueError(f"{name} must be in [{low:g}, {high:g}], got {value!r}")
    return number


class PlatformEnv(gym.Env):
    """Base class: a moored platform in a random sea with actuators (see the module docstring).

    Subclasses set :attr:`scenario` and build their actuator system in :meth:`_make_actuators`
    (an object with ``n_actions``, ``n_obs``, ``reset``, ``begin_step``, ``substep``,
    ``observation``, ``describe``, ``static_state``; see :mod:`floatenv.envs.ballast` and
    :mod:`floatenv.envs.tension`).

    Args:
        model: model name (default: the scenario's); ``model_params`` its parameters.
        scenario: override the whole scenario (e.g. ``replace(env.scenario, control_dt=2.0)``).
        drift: let Hs and the wind drift linearly within each episode.
        preview: add a wave-elevation preview (8 future samples at the probe) to the
            observation, as from a wave radar.
        start_state: actuator state every episode starts from (tank fills 2f − 1 or line
            pay-outs, as ``options["actuator_state"]``); None: the nominal design.
        calm_fraction: share of still-water, no-wind episodes (from the nominal design) among
            those whose sea state is not given, in [0, 1] (training; see the module docstring).
        calm_weight: factor on the reward of those calm episodes, in [1, 1000] (training).
        min_command: smallest |action| that runs a pump or winch, in [0, 0.5]; below it the
            actuator is off (pumps have a minimum flow, winches hold on their brake), so an
            idle policy need not output exactly zero.  Default 0; the shipped agents are
            trained with 0.05 (``agents/ppo.yml``), stored with the policy, and evaluated with it.
        render_mode: ``None`` or ``"rgb_array"``; ``width``/``height`` the image size [px].
        backend: ``"native"`` or ``"python"`` force terms
            (:class:`~floatenv.simulation.Simulation`).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}
    default_scenario: Scenario
    scenarios: dict[str, Scenario] = {}
    probe_samples = 8

    def __init__(self, model: str | None = None, model_params: dict | None = None,
                 scenario: Scenario | None = None, drift: bool = False, preview: bool = False,
                 start_state=None, calm_fraction: float = 0.0, calm_weight: float = 1.0,
                 min_command: float = 0.0, render_mode: str | None = None, width: int = 480,
                 height: int = 270, backend: str | None = None) -> None:
        from floatenv.models import build
        from floatenv.simulation import Simulation
        from floatenv.wind import WindLoad

        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        self._init_kwargs = {
            "model": model, "model_params": model_params, "scenario": scenario, "drift": drift,
            "preview": preview, "start_state": start_state, "calm_fraction": calm_fraction,
            "calm_weight": calm_weight, "min_command": min_command, "render_mode": render_mode,
            "width": width, "height": height, "backend": backend}
        sc = scenario or self.scenarios.get(model or "", self.default_scenario)
        if model is not None and model != sc.model:  # no scenario of its own: keep the default's
            sc = replace(sc, model=model, model_params={})
        if model_params is not None:
            sc = replace(sc, model_params=dict(model_params))
        self.scenario = sc
        self.render_mode = render_mode
        self.drift = bool(drift)
        self.preview = bool(preview)
        self._size = (int(width), int(height))
        self.built = build(sc.model, **sc.model_params)
        self.wind = WindLoad(self.built.model, self.built.body)
        dt = float(sc.physics_dt or self.built.model.opt.timestep)
        self.substeps = max(1, int(round(sc.control_dt / dt)))
        # the physics steps of a control step run in one MuJoCo call; their motions and tendon
        # tensions come from MuJoCo's sensor history afterwards
        self.sim = Simulation(self.built, ramp_time=sc.ramp_seconds, timestep=sc.physics_dt,
                              loads=[self.wind], backend=backend, history=self.substeps)
        if self.sim.limits is not None:  # the actuators check the lines (their designs' MBL)
            self.sim.limits = self.sim.limits.without_lines()
        self.dt = float(self.sim.model.opt.timestep)
        self.control_dt = self.substeps * self.dt
        self.n_steps = max(1, int(round(sc.episode_seconds / self.control_dt)))
        self.warmup_steps = int(round(sc.warmup_seconds / self.dt))
        self.actuators = self._make_actuators()
        n_obs = 14 + self.probe_samples * (2 if self.preview else 1) + 5 \
            + self.actuators.n_obs
        self.observation_space = gym.spaces.Box(-OBS_CLIP, OBS_CLIP, (n_obs,), np.float32)
        self.action_space = gym.spaces.Box(-1.0, 1.0, (self.actuators.n_actions,), np.float32)
        self._pinned: dict[str, float] | None = None
        self._start_state = None
        self.set_start_state(start_state)
        self.calm_fraction = _number_in("calm_fraction", calm_fraction, 0.0, 1.0)
        self.calm_weight = _number_in("calm_weight", calm_weight, 1.0, 1000.0)
        self._reward_weight = 1.0
        self.set_min_command(min_command)
        self._tilt_filtered = np.zeros(2)
        tau = TILT_FILTER_PERIODS * float(np.mean(sc.ranges.tp))
        self._tilt_alpha = min(self.dt / tau, 1.0)
        self._filter_weights: dict[int, tuple] = {}
        self._renderer = None
        self._frame_hook = None
        self.episode: EpisodeSea | None = None
        self.episode_seed: int | None = None
        self._t = 0
        self._pending: str | None = None  # a limit crossed in the warm-up ends the first step
        self._probe = np.zeros(2 * self.probe_samples)
        self._probe_offsets = None  # sample times from now (control_dt fixed from here on)
        self._probe_sea = self._probe_phase = None
        self._omega_ref = 2 * math.pi / float(np.mean(sc.ranges.tp))
        self._obs_scale = None
        body = self.sim.body_id
        self._hub_body = None
        self._body = body

    # ---------------------------------------------------------------------- subclass hooks
    def _make_actuators(self):  # pragma: no cover - abstract
        raise NotImplementedError

    # --------------------------------------------------------------------------- sea state
    def set_sea_state(self, sea_state: dict | None = None, **values: float) -> None:
        """Fix the environment of the following episodes (keys ``hs, tp, gamma, heading,
        wind``; missing keys are still drawn), usable through ``VecEnv.env_method``;
        ``set_sea_state(None)`` returns to random draws."""
        if sea_state is None and not values:
            self._pinned = None
            return
        merged = dict(sea_state or {}, **values)
        self._pinned = check_sea_values(merged)

    def _draw_sea(self, rng: np.random.Generator) -> tuple[float, float, float]:
        """(Hs, Tp, γ) from the scenario's ranges, (Hs, Tp) redrawn while steeper than
        Hs/λ_p = MAX_SIGNIFICANT_STEEPNESS (deep-water λ_p = g Tp² / 2π)."""
        r = self.scenario.ranges
        for _ in range(100):
            hs = rng.uniform(*r.hs)
            tp = rng.uniform(*r.tp)
            if 2 * math.pi * hs / (GRAVITY * tp * tp) <= MAX_SIGNIFICANT_STEEPNESS:
                break
        return hs, tp, rng.uniform(*r.gamma)

    def _draw_episode(self, rng: np.random.Generator, given: dict[str, float]) -> EpisodeSea:
        r = self.scenario.ranges
        hs, tp, gamma = self._draw_sea(rng)
        heading = rng.uniform(*r.heading)
        wind = rng.uniform(*r.wind)
        phase_seed = int(rng.integers(0, 2**31 - 1))
        hs_ratio, wind_ratio = rng.uniform(*r.drift, size=2)
        values = {"hs": hs, "tp": tp, "gamma": gamma, "heading": heading, "wind": wind}
        values.update(given)
        check_sea_values(values)
        return EpisodeSea(values["hs"], values["tp"], values["gamma"], values["heading"],
                          values["wind"], phase_seed,
                          values["hs"] * (hs_ratio if self.drift else 1.0),
                          values["wind"] * (wind_ratio if self.drift else 1.0))

    def _sea(self, hs: float):
        from floatenv.waves import SeaState

        ep = self.episode
        if hs <= 0:
            return SeaState.still(self.built.depth)
        return SeaState.irregular("jonswap", hs=hs, tp=ep.tp, gamma=ep.gamma,
                                  heading=ep.heading, depth=self.built.depth,
                                  seed=ep.phase_seed, n_components=self.scenario.n_components)

    def _fraction(self) -> float:
        return min(self._t / self.n_steps, 1.0)

    def current_hs(self) -> float:
        ep = self.episode
        return ep.hs + (ep.hs_end - ep.hs) * self._fraction()

    def current_wind(self) -> float:
        ep = self.episode
        return ep.wind + (ep.wind_end - ep.wind) * self._fraction()

    @property
    def start_state(self) -> np.ndarray | None:
        """The actuator state episodes start from (None: the nominal design)."""
        return None if self._start_state is None else self._start_state.copy()

    # what the setters, set_attr and reset options change for the following episodes
    SETTING_FIELDS = ("_pinned", "drift", "_start_state", "calm_fraction", "calm_weight",
                      "min_command")

    def copy_settings(self, other: PlatformEnv) -> None:
        """Take ``other``'s settings of the following episodes (:attr:`SETTING_FIELDS`: the
        pinned sea state, drift, start state, calm episodes, min_command), as a feedback
        twin keeps its agent's (:mod:`floatenv.control.prior`)."""
        for name in self.SETTING_FIELDS:
            setattr(self, name, copy.deepcopy(getattr(other, name)))

    def set_min_command(self, min_command: float) -> None:
        """Smallest |action| [-] that runs a pump or winch, in [0, 0.5] (``env_method``-usable)."""
        self.min_command = _number_in("min_command", min_command, 0.0, 0.5)

    def set_start_state(self, state=None) -> None:
        """The actuator state the following episodes start from (None: the nominal design);
        checked now (ValueError names the allowed shape and range), usable through
        ``VecEnv.env_method``."""
        if state is None:
            self._start_state = None
            return
        state = _actuator_array(state)
        self.actuators.reset(self, state)  # validates (and is redone at every reset)
        self._start_state = np.asarray(state, float).copy()

    def _calm(self) -> bool:
        """Whether this episode is a calm one (own generator: the sea draws do not shift)."""
        if self.calm_fraction <= 0.0:
            return False
        return bool(np.random.default_rng([self.episode_seed, 7]).uniform()
                    < self.calm_fraction)

    # ------------------------------------------------------------------------- Gym API
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        self.begin_reset(seed, options)
        while steps := self.warmup_block_steps():
            self.warmup_block(steps, self._physics(steps))
        return self.end_reset()

    def begin_reset(self, seed: int | None = None, options: dict | None = None) -> None:
        """:meth:`reset` up to its warm-up: the options checked (ValueError names the
        option), the episode drawn, the sea, actuators and simulation reset.  The vector env
        then runs the warm-up blocks of all resetting rows together (:meth:`warmup_block`)
        and ends with :meth:`end_reset`."""
        if seed is not None and not (isinstance(seed, (int, np.integer))
                                     and not isinstance(seed, bool) and 0 <= seed < 2**63):
            raise ValueError(f"seed must be None or an integer in [0, 2**63), got {seed!r}")
        super().reset(seed=seed)
        options = dict(options or {})
        reject_unknown("reset options", options, OPTION_KEYS)
        given = dict(self._pinned or {})
        if "sea_state" in options:
            given.update(check_sea_values(options["sea_state"]))
        if "drift" in options:
            if not isinstance(options["drift"], (bool, np.bool_)):
                raise ValueError(f"option drift must be True or False, got {options['drift']!r}")
            self.drift = bool(options["drift"])
        if seed is not None:
            self.episode_seed = int(seed)
        else:
            self.episode_seed = int(self.np_random.integers(0, EVAL_SEED_BASE))
        rng = np.random.default_rng(self.episode_seed)
        start = _actuator_array(options.get("actuator_state", self._start_state))
        self._reward_weight = 1.0
        if not given and self._calm():
            given = {"hs": 0.0, "wind": 0.0}
            start = options.get("actuator_state")
            self._reward_weight = self.calm_weight
        self.episode = self._draw_episode(rng, given)
        self._t = 0
        self._last_hs = self.episode.hs
        try:
            sea = self._sea(self.episode.hs)
        except ValueError as err:  # beyond breaking on this model's depth
            self.episode = None  # step() asks for a reset rather than run a half-made episode
            raise ValueError(f"sea_state: {err}") from None
        self.sim.set_sea(sea)
        # actuators first: the model's mass and line lengths must be this episode's before
        # Simulation.reset runs mj_forward (its qacc feeds the first step's added-mass term)
        self.actuators.reset(self, start)
        # a moved start (ballast, line lengths) starts at its own static equilibrium: from the
        # design's pose it would release a free oscillation that the warm-up does not damp
        self.sim.reset(settle=start is not None)
        self._tilt_filtered = np.zeros(2)
        self._wind_arm()
        self._apply_wind()
        self._energy_total = 0.0
        self._sum_sq = np.zeros(3)  # heave², pitch², tilt² integrals over the episode
        self._n_samples = 0
        self._max_tension_ratio = 0.0
        self._pending = None
        self._warmup_left = self.warmup_steps

    def warmup_block_steps(self) -> int:
        """Physics steps of the next warm-up block, 0 once the warm-up is over: blocks of a
        control step, so the tilt filter sees every physics step."""
        return 0 if self._pending is not None else min(self._warmup_left, self.substeps)

    def warmup_block(self, steps: int, diverged: str | None, history=None) -> None:
        """Account for a warm-up block of ``steps`` physics steps just run (``diverged``
        and ``history`` as for :meth:`end_step`): a sea beyond the platform's limits ends
        the warm-up, and the episode at its first step."""
        reason = diverged or self._block_history(steps, history)[2]
        if reason:
            self._pending = reason
        self._warmup_left -= steps

    def end_reset(self) -> tuple[np.ndarray, dict]:
        """The first observation and the reset info, after the warm-up."""
        self._update_probe()
        return self._observation(), self._reset_info()

    @property
    def control_step(self) -> int:
        """Control steps taken in the current episode (0 right after :meth:`reset`)."""
        return self._t

    def _reset_info(self) -> dict:
        return {"episode_seed": self.episode_seed, "sea_state": self.episode.describe(),
                "actuators": self.actuators.describe()}

    def step(self, action):
        reason = self.begin_step(action)
        if self._renderer is not None:
            self._renderer.set_action(action)
        diverged = None if reason else self._physics(self.substeps)
        return self.end_step(reason, diverged)

    def begin_step(self, action) -> str | None:
        """The control-step work before the physics: the action checked (ValueError naming
        the shape or range), the sea's drift, the pumps or winches, the wind; returns the
        reason the step cannot run (e.g. ``"tank_limit"``) or None."""
        if self.episode is None:
            raise RuntimeError("call reset() before step()")
        a = checked_action(action, self.action_space.shape)
        if self.min_command > 0.0:
            a = np.where(np.abs(a) < self.min_command, 0.0, a)
        if self.drift and self._t % 10 == 0 and self._t:
            hs = self.current_hs()
            if abs(hs - self._last_hs) > 1e-9:
                self.sim.set_sea(self._sea(hs))
                self._last_hs = hs
        if self._pending is not None:
            return self._pending
        reason = self.actuators.begin_step(self, a)
        self._apply_wind()
        return reason

    def end_step(self, reason: str | None, diverged: str | None, history=None):
        """The control-step work after the physics (``reason`` from :meth:`begin_step`,
        ``diverged`` from the physics, ``history`` the block's
        :class:`~floatenv.simulation.History` if already read, as the vector env does for all
        its rows at once): costs, limits, observation; the Gymnasium step tuple."""
        sums = np.zeros(3)
        energy = 0.0
        n = 0
        if reason is None:
            motions, tensions, bad = self._block_history(self.substeps, history)
            n, limit = self._check_limits(motions, tensions)
            reason = limit or bad or diverged  # the first cause: a limit crossed in the block
            m = motions[:n]
            sums = np.array([m[:, 2] @ m[:, 2], m[:, 4] @ m[:, 4],
                             m[:, 3] @ m[:, 3] + m[:, 4] @ m[:, 4]])
            self._sum_sq += sums
            self._n_samples += n
            energy = self.actuators.energy(self, tensions[:n], n * self.dt)
        self._t += 1
        mean = sums / max(n, 1)
        w_h, w_p = self.scenario.weights
        sc = self.scenario
        heave_cost = w_h * mean[0] / sc.heave_ref**2
        tilt_cost = w_p * mean[2] / sc.tilt_ref**2
        energy_cost = energy / sc.energy_ref
        cost = heave_cost + tilt_cost + energy_cost
        terminated = reason is not None
        penalty = TERMINAL_COST_PER_STEP * (self.n_steps - self._t + 1) if terminated else 0.0
        if not np.isfinite(cost):
            cost, terminated, reason = 0.0, True, "diverged"
        self._energy_total += energy
        motions_now = self.sim.motions()
        info = {
            "heave_ms_m2": float(mean[0]), "pitch_ms_rad2": float(mean[1]),
            "tilt_ms_rad2": float(mean[2]), "energy_J": float(energy),
            "cost_heave": float(heave_cost), "cost_tilt": float(tilt_cost),
            "cost_energy": float(energy_cost), "terminal_penalty": float(penalty),
            "hs_m": float(self.current_hs()), "wind_N": float(self.current_wind()),
            "max_tension_ratio": float(self._max_tension_ratio),
            "reward_weight": self._reward_weight,  # calm_weight in calm training episodes
            "motions": motions_now.tolist(),
        }
        if terminated:
            info["reason"] = reason
        truncated = (not terminated) and self._t >= self.n_steps
        if not terminated:
            self._update_probe()
        obs = self._observation(motions_now)
        return obs, float(-(cost + penalty) * self._reward_weight), terminated, truncated, info

    # ---------------------------------------------------------------------------- physics
    def _wind_arm(self) -> None:
        """Body-frame point of the wind load (above the hull centreline at wind_height)."""
        data = self.sim.data
        b = self._body
        rot = data.xmat[b].reshape(3, 3)
        point = np.array([data.xpos[b][0], data.xpos[b][1], self.scenario.wind_height])
        self.wind.set(data, hub=rot.T @ (point - data.xpos[b]))

    def _apply_wind(self) -> None:
        """This control step's wind (the term ramps it in with the waves)."""
        self.wind.set(self.sim.data, force=self.current_wind(), heading=self.episode.heading)

    def _physics(self, steps: int) -> str | None:
        """Advance ``steps`` physics steps in one MuJoCo call (one at a time only while a
        video records frames); ``"diverged"`` if the state became non-finite or ran away, the
        limit's name if it crossed one of the model's limits (:mod:`floatenv.limits`)."""
        from floatenv.simulation import SimulationDiverged

        try:
            if self._frame_hook is None:
                self.sim.step(steps)
            else:
                for _ in range(steps):
                    self.sim.step(1)
                    self._frame_hook()
        except SimulationDiverged as err:
            return getattr(err, "limit", "diverged")
        return None

    def _block_history(self, steps: int, history=None
                       ) -> tuple[np.ndarray, np.ndarray, str | None]:
        """The motions (steps, 6) and tendon-line tensions (steps, L) of the last ``steps``
        physics steps, each at the state it started from (MuJoCo's sensor history: the first
        is the previous block's end state), cut at a non-finite one (then ``"diverged"``);
        the filtered inclination follows them."""
        history = self.sim.history(steps) if history is None else history
        motions, tensions = history.motions, history.tendon_tension
        reason = None
        if not math.isfinite(motions.sum() + tensions.sum()):  # the rows only when needed
            finite = np.all(np.isfinite(motions), axis=1) & np.all(np.isfinite(tensions), axis=1)
            reason = "diverged"
            keep = int(np.argmin(finite))
            motions, tensions = motions[:keep], tensions[:keep]
        self._filter_tilt(motions[:, 3:5])
        return motions, tensions, reason

    def _filter_tilt(self, tilt: np.ndarray) -> None:
        """First-order low pass of roll and pitch, one update per physics step:
        f ← f + α (x − f) (as an inclinometer's filter)."""
        n = len(tilt)
        if n == 0:
            return
        # closed form of n updates: f_n = (1 − α)ⁿ f_0 + Σ_k α (1 − α)^(n−1−k) x_k
        weights = self._filter_weights.get(n)
        if weights is None:
            a = self._tilt_alpha
            weights = (a * (1.0 - a) ** np.arange(n - 1, -1, -1), (1.0 - a) ** n)
            self._filter_weights[n] = weights
        self._tilt_filtered = weights[1] * self._tilt_filtered + weights[0] @ tilt

    def _check_limits(self, motions: np.ndarray, tensions: np.ndarray) -> tuple[int, str | None]:
        """The samples of a block that count (up to and including the first beyond a limit)
        and the reason: inclination beyond ``max_tilt`` ("inclination"), one of the model's
        limits (:mod:`floatenv.limits`: "inclination", "seabed", "deck") or what the actuators
        report (a broken line, "line_break")."""
        tilt = np.hypot(motions[:, 3], motions[:, 4])
        over = np.flatnonzero(tilt > self.scenario.max_tilt)
        first, reason = len(motions), None
        if over.size:
            first, reason = int(over[0]) + 1, "inclination"
        if self.sim.limits is not None:
            index, name, _ = self.sim.limits.first_crossing(motions[:first])
            if name is not None:
                first, reason = index + 1, name
        index, limit = self.actuators.check(self, tensions[:first])
        if limit is not None and index + 1 <= first:
            first, reason = index + 1, limit
        return first, reason

    # ------------------------------------------------------------------------ observation
    def _probe_elevation(self, times: np.ndarray) -> np.ndarray:
        from floatenv.forcemodel import ramp as start_up

        sea = self.sim.sea
        if sea.n_components == 0:
            return np.zeros(len(times))
        if self._probe_sea is not sea:  # the probe's phases θ₀ (origin) of this sea, once
            self._probe_sea = sea
            self._probe_phase = sea._spatial_phase(np.zeros(1), np.zeros(1))[0]
        # SeaState.time_series(0, 0, times) with its phases kept
        eta = np.cos(np.multiply.outer(times, sea.omega) + self._probe_phase) @ sea.amplitude
        if times.min() >= self.sim.ramp_time:  # after the start-up: factor 1
            return eta
        return np.array([start_up(t, self.sim.ramp_time) for t in times]) * eta

    def _update_probe(self) -> None:
        """Wave probe at the origin: the last 8 samples over two control steps (and, with
        ``preview``, the next 8)."""
        if self._probe_offsets is None:  # t − s (k−1), …, t − s, t, t + s, …, t + k s
            k = self.probe_samples
            spacing = 2 * self.control_dt / k
            self._probe_offsets = np.concatenate([-(spacing * np.arange(k)[::-1]),
                                                  spacing * (np.arange(k) + 1)])
        self._probe = self._probe_elevation(self.sim.data.time + self._probe_offsets)

    def observation_groups(self) -> dict[str, slice]:
        """The observation's parts by name, in order (the module docstring's layout):
        ``motions``, ``velocities``, ``filtered_tilt``, ``wave_probe``, ``estimates`` (sea
        state, wind), ``actuators``."""
        sizes = {"motions": 6, "velocities": 6, "filtered_tilt": 2,
                 "wave_probe": self.probe_samples * (2 if self.preview else 1), "estimates": 5,
                 "actuators": self.actuators.n_obs}
        bounds = np.cumsum([0, *sizes.values()])
        return {name: slice(int(a), int(b))
                for name, a, b in zip(sizes, bounds[:-1], bounds[1:], strict=True)}

    def _observation(self, motions: np.ndarray | None = None) -> np.ndarray:
        sc = self.scenario
        r = sc.ranges
        m = self.sim.motions() if motions is None else motions
        v = self.sim.velocities()
        if self._obs_scale is None or self._obs_scale[0] is not sc:
            lin = max(sc.heave_ref, 1e-9)
            scale = np.array([lin, lin, lin, sc.tilt_ref, sc.tilt_ref, sc.tilt_ref])
            self._obs_scale = (sc, scale, scale * self._omega_ref)
        _, scale, rate_scale = self._obs_scale
        hs_ref = max(r.hs[1], 1e-9)
        k = self.probe_samples
        probe = self._probe[: 2 * k if self.preview else k] / hs_ref
        wind_ref = max(r.wind[1], 1.0)
        heading = self.episode.heading
        estimate = [self.current_hs() / hs_ref, self.episode.tp / r.tp[1],
                    self.current_wind() / wind_ref, math.cos(heading), math.sin(heading)]
        obs = np.concatenate([m / scale, v / rate_scale,
                              self._tilt_filtered / sc.tilt_ref, probe, estimate,
                              self.actuators.observation(self)])
        # as np.clip(np.nan_to_num(obs, nan=0), ...): ±inf to the bounds, NaN to 0
        np.clip(obs, -OBS_CLIP, OBS_CLIP, out=obs)
        obs[np.isnan(obs)] = 0.0
        return obs.astype(np.float32)

    # ------------------------------------------------------------------------------ state
    _EPISODE_FIELDS = ("episode", "episode_seed", "_t", "_last_hs", "_tilt_filtered",
                       "_energy_total", "_sum_sq", "_n_samples", "_max_tension_ratio",
                       "_reward_weight", "_probe", "drift", "_pinned", "_start_state",
                       "_pending", "calm_fraction", "calm_weight", "min_command")

    def get_state(self) -> dict:
        """Everything the environment continues from: the simulation's state
        (:meth:`Simulation.get_state <floatenv.simulation.Simulation.get_state>`), the
        actuators', the episode's (sea, counters, filters, cost integrals) and the random
        generator's.  :meth:`set_state` on an environment made with the same arguments then
        continues bit for bit."""
        return {"sim": self.sim.get_state(), "actuators": self.actuators.get_state(),
                "episode": {k: copy.deepcopy(getattr(self, k, None))
                            for k in self._EPISODE_FIELDS},
                "np_random": copy.deepcopy(self.np_random.bit_generator.state)}

    def set_state(self, state: dict) -> None:
        """Continue from a :meth:`get_state` of this environment or of one made alike."""
        if not isinstance(state, dict) or set(state) != {"sim", "actuators", "episode",
                                                         "np_random"}:
            raise ValueError("state must come from PlatformEnv.get_state()")
        for key, value in state["episode"].items():
            setattr(self, key, copy.deepcopy(value))
        self.actuators.set_state(self, state["actuators"])
        self.sim.set_state(state["sim"])
        self.np_random.bit_generator.state = copy.deepcopy(state["np_random"])

    def __getstate__(self) -> dict:
        """Pickling and ``copy.deepcopy`` rebuild the environment from its arguments and
        restore its state (a working copy that continues bit for bit)."""
        if getattr(self.sim, "_closed", False):
            raise TypeError(f"{type(self).__name__} was closed: it cannot be copied")
        return {"kwargs": self._init_kwargs,
                "state": self.get_state() if self.episode is not None else None}

    def __setstate__(self, saved: dict) -> None:
        self.__init__(**saved["kwargs"])
        if saved["state"] is not None:
            self.set_state(saved["state"])

    # ---------------------------------------------------------------------------- metrics
    def episode_metrics(self) -> dict:
        """RMS heave [m], pitch and inclination [rad] over the recorded part of the episode,
        the actuator energy [J] and the largest tension / breaking load."""
        n = max(self._n_samples, 1)
        rms = np.sqrt(self._sum_sq / n)
        return {"heave_rms_m": float(rms[0]), "pitch_rms_rad": float(rms[1]),
                "tilt_rms_rad": float(rms[2]), "energy_J": float(self._energy_total),
                "max_tension_ratio": float(self._max_tension_ratio)}

    # ----------------------------------------------------------------------------- render
    def render(self):
        if self.render_mode != "rgb_array":
            return None
        if self._renderer is None:
            from floatenv.rendering import SceneRenderer

            self._renderer = SceneRenderer(self.sim, *self._size, env=self)
        return self._renderer.render(extra=self._overlay_text())

    def _overlay_text(self) -> str:
        if self.episode is None:
            return ""
        wind = self.current_wind()
        return f"wind {wind / 1e3:.0f} kN" if wind >= 1e3 else f"wind {wind:.3g} N"

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        if getattr(self, "sim", None) is not None:
            self.sim.close()
