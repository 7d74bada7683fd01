"""Base of the v1 environments: 30-minute episodes under time-varying wind, turbine and sea.

:class:`LoadedPlatformEnv` is a :class:`~floatenv.envs.base.PlatformEnv` (same physics step,
control step, reward, limits, actuators, vector env and state API) whose episodes carry the
loading of :mod:`floatenv.envs.loading`: drifting mean wind speed and direction, gust fronts,
start-ups and shut-downs of the NREL 5 MW turbine along its thrust curve, wind–wave
misalignment and a sea state that changes within the episode.  Every v0 environment stays as
it was; this class only overrides the per-episode draw, the sea, the wind of each control step
(one :class:`~floatenv.wind.WindLoad` setting per control step, never per physics step) and the
sea-state part of the observation.

Reset options, besides the v0 ones (``sea_state``: the *first* sea's ``hs, tp, gamma,
heading``; ``wind`` only 0 = no wind at all; ``actuator_state``):

=================  ==========================================================================
``wind``           ``{speed, speed_end [m/s] in [0, 40], direction [rad] in [−π, π],
                   direction_change [rad] in [−π/2, π/2]}`` — the drifting mean wind
``wind_schedule``  ``[[t s, U m/s, ψ rad], ...]`` — an explicit piecewise-linear schedule
                   (t in [0, episode], increasing; U in [0, 40]; |ψ| ≤ 2π) instead of the drift
``gust``           ``{amplitude [m/s] in [0, 15], time [s], rise [10, 600] s, decay [60, 3600]
                   s, veer [rad] in [−π/2, π/2]}`` — a gust front (amplitude 0: none)
``shutdown``       ``{time [s], downtime [s] in [0, 3600]}`` — a fault shut-down and restart
``misalignment``   wave heading − wind direction [rad] in [−π, π]
``sea_change``     ``{hs [m] in [0, 20], tp [s] in [1, 30], gamma [1, 10], heading [rad],
                   start [s], duration [s] in [0, 3600]}`` — the second sea state and when
                   it takes over (hs beyond breaking for tp is refused)
=================  ==========================================================================

A value outside its range is a ValueError naming the option (``gust.amplitude must be a
number in [0, 15] m/s, got 20``); options not given are drawn as usual, and the draws do not
shift (a given option leaves every other draw of the episode unchanged).

Observation: that of v0 with the sea-state estimate of the *current* conditions — Hs / Hs_max,
Tp / Tp_max, total wind force / 1 MN, cos ψ, sin ψ (ψ the wind direction) — and four more
entries: hub wind speed / cut-out, the cos and sin of the dominant sea's wave heading, and
the turbine's operating share f (2f − 1: −1 parked, +1 running), as the turbine's own SCADA
and a wave buoy would report them.

Static baselines read ``episode.heading``: here the episode's mean wind direction, weighted
by the overturning moment F z_cp of each control step (the direction a static trim for that
episode should face); ``episode.wind`` is the mean wind force [N] and ``wind_end`` the last.
"""

from __future__ import annotations

import inspect
import math
from dataclasses import dataclass

import gymnasium as gym
import numpy as np

from floatenv.envs.base import (
    OBS_CLIP,
    EnvironmentRange,
    EpisodeSea,
    PlatformEnv,
    Scenario,
    check_sea_values,
)
from floatenv.envs.loading import (
    CUT_OUT,
    LOADING_OPTION_KEYS,
    EpisodeLoading,
    LoadingRange,
    check_loading_options,
    draw_loading,
)

#: the sea is rewritten during a transition whenever the second sea's share w has moved by this
SEA_WEIGHT_STEP = 0.05
#: wind force of the observation's scale [N]
WIND_FORCE_REF = 1.0e6
EXTRA_OBS = 4


def v1_scenario(model: str, **fields) -> Scenario:
    """The v1 scenario of ``model``: 30-minute episodes after a 120 s warm-up (60 s ramp),
    2 s control steps of 0.1 s physics, 32 wave components, the cost's references (1 m heave,
    2° inclination, 10 MJ) and the first sea state's range — the operational range of the v0
    environments; the wind direction at the start lies in a ±45° sector about +x
    (``LoadingRange.direction``; the range's heading is that sector, for the best-fixed trim).
    ``fields`` override or add :class:`Scenario` fields (e.g. ``model_params``)."""
    common = dict(ranges=EnvironmentRange(hs=(1.0, 6.0), tp=(6.0, 14.0), gamma=(1.0, 5.0),
                                          heading=LoadingRange().direction, wind=(0.0, 8.0e5)),
                  control_dt=2.0, episode_seconds=1800.0, ramp_seconds=60.0,
                  warmup_seconds=120.0, heave_ref=1.0, tilt_ref=math.radians(2.0),
                  energy_ref=1.0e7, wind_height=90.0, n_components=32, physics_dt=0.1)
    return Scenario(model=model, **{**common, **fields})


@dataclass
class LoadedEpisode(EpisodeSea):
    """:class:`EpisodeSea` plus the episode's loading and its two sea states' components."""

    loading: EpisodeLoading | None = None
    seas: tuple | None = None  # (SeaState | None, SeaState | None)

    def describe(self) -> dict:
        out = super().describe()
        out["loading"] = self.loading.describe() if self.loading is not None else None
        return out


class LoadedPlatformEnv(PlatformEnv):
    """A platform environment with the v1 loading (module docstring)."""

    loading_range: LoadingRange = LoadingRange()
    _EPISODE_FIELDS = PlatformEnv._EPISODE_FIELDS + ("_sea_w", "_loading_given")

    def __init__(self, *args, **kwargs) -> None:
        if kwargs.get("drift"):
            raise ValueError("drift: the v1 environments carry their own time-varying loading "
                             "(reset options wind, wind_schedule, gust, shutdown, sea_change); "
                             "drift must be False")
        self._sea_w = 0.0
        self._loading_given: dict = {}
        super().__init__(*args, **kwargs)
        n = self.observation_space.shape[0] + EXTRA_OBS
        self.observation_space = gym.spaces.Box(-OBS_CLIP, OBS_CLIP, (n,), np.float32)
        self._estimate_at = self.observation_groups()["estimates"].start
        self.step_times = (np.arange(self.n_steps) + 0.5) * self.control_dt
        self.duration = self.n_steps * self.control_dt

    # ------------------------------------------------------------------------- options
    def set_sea_state(self, sea_state: dict | None = None, **values: float) -> None:
        merged = dict(sea_state or {}, **values)
        _no_wind_force(merged)
        super().set_sea_state(sea_state, **values)

    def begin_reset(self, seed: int | None = None, options: dict | None = None) -> None:
        options = dict(options or {})
        if "drift" in options:
            raise ValueError("option drift: the v1 environments carry their own time-varying "
                             "loading; use the options " + ", ".join(LOADING_OPTION_KEYS))
        loading = {k: options.pop(k) for k in LOADING_OPTION_KEYS if k in options}
        self._loading_given = check_loading_options(loading, self.duration)
        if "sea_state" in options:
            _no_wind_force(check_sea_values(options["sea_state"]))
        super().begin_reset(seed, options)

    # ---------------------------------------------------------------------------- draws
    def _draw_episode(self, rng: np.random.Generator, given: dict[str, float]) -> EpisodeSea:
        hs, tp, gamma = self._draw_sea(rng)
        phase_seed = int(rng.integers(0, 2**31 - 1))
        values = {"hs": hs, "tp": tp, "gamma": gamma}
        values.update({k: v for k, v in given.items() if k != "wind"})
        check_sea_values(values)
        sea0 = {"hs": values["hs"], "tp": values["tp"], "gamma": values["gamma"],
                "seed": phase_seed, "heading": values.get("heading")}
        loading = draw_loading(rng, self.loading_range, self.duration, self.step_times, sea0,
                               self._loading_given, still=values["hs"] <= 0.0,
                               calm_wind=given.get("wind") == 0.0)
        s = loading.schedule
        moment = s.force * s.height
        heading = float(math.atan2(moment @ np.sin(s.direction), moment @ np.cos(s.direction))) \
            if moment.sum() > 0 else float(s.direction[0])
        episode = LoadedEpisode(loading.sea.hs[0], loading.sea.tp[0], loading.sea.gamma[0],
                                heading, float(np.mean(s.force)), phase_seed,
                                loading.sea.hs[1], float(s.force[-1]), loading=loading)
        episode.seas = tuple(self._sea_of(loading, i) for i in range(2))
        self._sea_w = float(loading.sea.weight(0.0))
        return episode

    def _sea_of(self, loading: EpisodeLoading, i: int):
        from floatenv.waves import SeaState

        c = loading.sea
        if c.hs[i] <= 0.0:
            return None
        return SeaState.irregular("jonswap", hs=c.hs[i], tp=c.tp[i], gamma=c.gamma[i],
                                  heading=c.heading[i], depth=self.built.depth, seed=c.seeds[i],
                                  n_components=self.scenario.n_components)

    def _sea(self, hs: float):
        """The sea of the current share w of the second sea state (``hs`` is not used: the
        superposition sets it)."""
        from floatenv.waves import SeaState

        w = self._sea_w
        parts = [(sea, weight) for sea, weight in zip(self.episode.seas, (1.0 - w, w),
                                                      strict=True)
                 if sea is not None and weight > 0.0]
        if not parts:
            return SeaState.still(self.built.depth)
        return SeaState.from_components(
            np.concatenate([s.amplitude * math.sqrt(wt) for s, wt in parts]),
            np.concatenate([s.omega for s, _ in parts]),
            np.concatenate([s.phase for s, _ in parts]),
            np.concatenate([np.broadcast_to(s.heading, s.amplitude.shape) for s, _ in parts]),
            self.built.depth)

    # ------------------------------------------------------------------------- the step
    def _index(self) -> int:
        return min(self._t, self.n_steps - 1)

    def begin_step(self, action) -> str | None:
        if self.episode is not None:
            w = float(self.episode.loading.sea.weight(self.step_times[self._index()]))
            if w != self._sea_w and (abs(w - self._sea_w) >= SEA_WEIGHT_STEP
                                     or w in (0.0, 1.0)):
                self._sea_w = w
                self.sim.set_sea(self._sea(0.0))
        return super().begin_step(action)

    def end_step(self, reason: str | None, diverged: str | None, history=None):
        obs, reward, terminated, truncated, info = super().end_step(reason, diverged, history)
        s, k = self.episode.loading.schedule, min(self._t - 1, self.n_steps - 1)
        info["wind_speed_m_s"] = float(s.speed[k])
        info["wind_direction_rad"] = float(s.direction[k])
        info["thrust_N"] = float(s.thrust[k])
        info["operating"] = float(s.fraction[k])
        return obs, reward, terminated, truncated, info

    def current_hs(self) -> float:
        return self.episode.loading.sea.hs_at(self._t * self.control_dt)

    def current_wind(self) -> float:
        return float(self.episode.loading.schedule.force[self._index()])

    def _wind_arm(self) -> None:
        """Body-frame point of the hull centreline at the mean surface and the body-frame
        vertical: the wind acts at ``origin + z_cp axis`` (z_cp changes per step)."""
        data = self.sim.data
        b = self._body
        rot = data.xmat[b].reshape(3, 3)
        self._arm = (rot.T @ (np.array([data.xpos[b][0], data.xpos[b][1], 0.0]) - data.xpos[b]),
                     rot.T @ np.array([0.0, 0.0, 1.0]))

    def _apply_wind(self) -> None:
        s, k = self.episode.loading.schedule, self._index()
        origin, axis = self._arm
        self.wind.set(self.sim.data, force=float(s.force[k]), heading=float(s.direction[k]),
                      hub=origin + float(s.height[k]) * axis)

    # ----------------------------------------------------------------------- observation
    def observation_groups(self) -> dict[str, slice]:
        """The v0 parts, then ``loading``: wind speed, wave heading (cos, sin) and the turbine's
        operating state."""
        groups = super().observation_groups()
        end = groups["actuators"].stop
        return {**groups, "loading": slice(end, end + EXTRA_OBS)}

    def _observation(self, motions: np.ndarray | None = None) -> np.ndarray:
        obs = super()._observation(motions)
        r = self.scenario.ranges
        ep = self.episode
        s, k = ep.loading.schedule, self._index()
        c = ep.loading.sea
        w = self._sea_w
        tp = (1 - w) * c.tp[0] + w * c.tp[1]
        beta = c.heading[1] if w >= 0.5 else c.heading[0]
        psi = float(s.direction[k])
        obs[self._estimate_at:self._estimate_at + 5] = [
            self.current_hs() / max(r.hs[1], 1e-9), tp / r.tp[1],
            s.force[k] / WIND_FORCE_REF, math.cos(psi), math.sin(psi)]
        extra = [s.speed[k] / CUT_OUT, math.cos(beta), math.sin(beta), 2 * s.fraction[k] - 1]
        out = np.concatenate([obs, np.asarray(extra, np.float32)])
        return np.clip(np.nan_to_num(out, nan=0.0), -OBS_CLIP, OBS_CLIP).astype(np.float32)

    def _reset_info(self) -> dict:
        info = super()._reset_info()
        info["options_given"] = sorted(self._loading_given)
        return info

    def _overlay_text(self) -> str:
        if self.episode is None:
            return ""
        s, k = self.episode.loading.schedule, self._index()
        state = "running" if s.fraction[k] > 0.5 else "parked"
        return (f"wind {s.speed[k]:.1f} m/s {math.degrees(s.direction[k]):.0f} deg, "
                f"thrust {s.thrust[k] / 1e3:.0f} kN ({state})")


class BallastV1Env(LoadedPlatformEnv):
    """A v1 environment ``name`` with ballast tanks: ``tank_design()`` (a
    :class:`~floatenv.envs.ballast.BallastDesign`) on the model of ``default_scenario``."""

    name: str
    tank_design: staticmethod

    def _make_actuators(self):
        from floatenv.envs.ballast import BallastSystem

        model = self.default_scenario.model
        if self.scenario.model != model:
            raise ValueError(f"{self.name}: no tank layout for model {self.scenario.model!r}; "
                             f"models with one: {model}")
        return BallastSystem(self, self.tank_design(), static_mode="azimuth")


# the keyword arguments are PlatformEnv's: say so to inspect.signature (floatenv train checks
# a config's env_kwargs against the environment's signature)
LoadedPlatformEnv.__init__.__signature__ = inspect.signature(PlatformEnv.__init__)


def _no_wind_force(values: dict) -> None:
    """v1 winds come from the loading schedule: ``sea_state.wind`` may only be 0 (no wind)."""
    if "wind" in values and float(values["wind"]) != 0.0:
        raise ValueError("sea_state.wind: in the v1 environments the wind comes from the "
                         "loading schedule (options wind, wind_schedule, gust, shutdown); "
                         f"sea_state.wind may only be 0 (no wind at all), got {values['wind']!r}")
