"""Headless video of an environment episode, driven by a trained policy or a baseline, and of
two controllers side by side on the same episode (same seed: the same sea and wind).

A controller is a trained policy (``policy.zip`` or its directory, run as it was trained: its
start state and ``min_command``) or a baseline name of :mod:`floatenv.control.baselines`
(``passive``, ``best-fixed``, ``feedback``, ``oracle-static``, ``oracle-tracking``; the
oracles first search their setting on the episode, as in ``floatenv baseline``).  Episode k of
the video has the seed ``EVAL_SEED_BASE + seed + k``, i.e. ``--seed S`` shows held-out
evaluation episode S.  Each frame shows the platform with its tanks or winches and a side
panel of heave, pitch and the actions (:class:`floatenv.rendering.SceneRenderer`); with a
second controller the frames are the two views side by side (twice the width), each panel
drawing the other controller's traces in grey.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np


@dataclass
class Controller:
    """What drives an environment in a video: ``act(obs, info)``, the reset options of an
    episode seed and a hook after the reset."""

    name: str
    act: Callable
    options: Callable[[int], dict | None] = field(default=lambda seed: None)
    on_reset: Callable = field(default=lambda obs, info: None)


def _zero_action(env) -> Callable:
    shape = env.action_space.shape
    return lambda obs, info=None: np.zeros(shape, dtype=np.float32)


def make_controller(spec: str | Path | None, env, env_id: str, env_kwargs: dict | None = None,
                    log=None, option: str = "--policy") -> Controller:
    """The controller ``spec`` names on the unwrapped environment ``env`` (module docstring);
    None: the actuators stay idle from the environment's start state.  ValueError names
    ``option`` for a spec that is neither a policy file nor a baseline."""
    from floatenv.control.baselines import BASELINES, OracleStatic, OracleTracking, make_baseline

    if spec is None:
        return Controller("passive", _zero_action(env))
    text = str(spec)
    if text not in BASELINES and not Path(text).exists():
        raise ValueError(f"{option} {text!r}: no such policy file (policy.zip or its "
                         f"directory), nor a baseline ({', '.join(BASELINES)})")
    if text in BASELINES and not Path(text).exists():
        if text == "oracle-static":
            oracle = OracleStatic(env, env_id, log=log)

            def options(seed: int) -> dict:
                theta = oracle.run(seed)["oracle"]["theta"]
                env.reset(seed=seed)
                return {"actuator_state": env.actuators.static_state(
                    np.asarray(theta, float), env.episode.heading)}

            return Controller(text, _zero_action(env), options)
        if text == "oracle-tracking":
            tracking = OracleTracking(env, env_id, log=log)
            target: dict[str, np.ndarray] = {}

            def options(seed: int) -> dict:
                theta = tracking.known.get(seed)
                if theta is None:
                    theta = tracking.oracle.run(seed)["oracle"]["theta"]
                env.reset(seed=seed)
                target["state"] = env.actuators.static_state(np.asarray(theta, float),
                                                             env.episode.heading)
                return {"actuator_state": tracking.start}

            def act(obs, info=None) -> np.ndarray:
                return env.actuators.command_towards(target["state"],
                                                     env.control_dt).astype(np.float32)

            return Controller(text, act, options)
        baseline = make_baseline(text, env, env_id, log=log)
        return Controller(text, baseline.act, baseline.options, baseline.reset)
    from floatenv.training import LoadedPolicy

    try:
        policy = LoadedPolicy(spec, env_id, env)
    except ValueError as err:
        message = str(err)
        if option != "--policy" and message.startswith("--policy"):
            message = option + message[len("--policy"):]
        raise ValueError(message) from err
    policy.run_episodes_as_trained(env, env_kwargs)
    path = Path(policy.path)
    return Controller(f"PPO {path.parent.name}/{path.name}", lambda obs, info=None: policy(obs))


class _Run:
    """One environment, its controller and its renderer, stepped one control step at a time
    and recording a frame every ``every`` physics steps."""

    def __init__(self, env_id: str, spec, seed: int, env_kwargs: dict | None, width: int,
                 height: int, fps: float, seconds: float, n_frames: int, view: dict,
                 log=None, option: str = "--policy", titled: bool = True,
                 speed: float = 1.0) -> None:
        import gymnasium as gym

        from floatenv.envs.base import EVAL_SEED_BASE
        from floatenv.rendering import SceneRenderer

        self.env = gym.make(env_id, render_mode="rgb_array", width=width, height=height,
                            **(env_kwargs or {}))
        try:
            base = self.base = self.env.unwrapped
            self.controller = make_controller(spec, base, env_id, env_kwargs, log, option)
            self.seed0 = EVAL_SEED_BASE + int(seed)
            self.n_frames = n_frames
            self.every = max(1, int(round(speed / (fps * base.dt))))
            self.frames: list[np.ndarray] = []
            self.episodes = 0
            self.steps = 0
            self.cost = 0.0
            self.sea_state = None
            self._count = 0
            self._obs = self._info = None
            self._reset()  # the renderer fits the camera to the platform after the warm-up
            self.renderer = SceneRenderer(base.sim, width, height, env=base,
                                          panel_seconds=seconds,
                                          title=self.controller.name if titled else "",
                                          **view)
            base._renderer = self.renderer  # env.render() uses it; env.close() closes it
            self.frames.append(self.env.render())
            base._frame_hook = self._hook
        except BaseException:
            self.env.close()
            raise

    def _hook(self) -> None:
        self._count += 1
        if self._count % self.every == 0 and len(self.frames) < self.n_frames:
            self.frames.append(self.env.render())

    def _reset(self) -> None:
        seed = self.seed0 + self.episodes
        ctl = self.controller
        self._obs, self._info = self.env.reset(seed=seed, options=ctl.options(seed))
        ctl.on_reset(self._obs, self._info)
        if self.sea_state is None:
            self.sea_state = self.base.episode.describe()

    @property
    def done(self) -> bool:
        return len(self.frames) >= self.n_frames

    def step(self) -> None:
        action = self.controller.act(self._obs, self._info)
        self.renderer.set_action(action)
        self._obs, reward, terminated, truncated, self._info = self.env.step(action)
        self.steps += 1
        self.cost -= float(reward)
        if terminated or truncated:
            self.episodes += 1
            self.base._frame_hook = None
            self._reset()
            self.base._frame_hook = self._hook

    def summary(self) -> dict:
        return {"controller": self.controller.name, "control_steps": self.steps,
                "episodes_completed": self.episodes,
                "cost_per_step": self.cost / max(self.steps, 1)}

    def close(self) -> None:
        self.base._frame_hook = None
        self.env.close()


def render_env(env_id: str, seconds: float, fps: float = 15.0, width: int = 480,
               height: int = 270, policy: str | Path | None = None, seed: int = 0,
               env_kwargs: dict | None = None, progress=None, *,
               compare: str | Path | None = None, camera_distance: float | None = None,
               azimuth: float | None = None, elevation: float | None = None,
               panel: bool | None = None, log=None, speed: float = 1.0
               ) -> tuple[list[np.ndarray], dict]:
    """Frames (H, W, 3) of ``seconds`` [s] of simulated time after the warm-up, at ``fps``
    (``speed`` simulated seconds per second of video: a time lapse; a frame every
    speed / (fps dt) physics steps),
    driven by ``policy`` (a policy file or a baseline name; None: idle actuators); with
    ``compare`` (another controller) the two runs of the same episodes side by side
    (H, 2 W, 3).  Camera and panel options as in :class:`floatenv.rendering.SceneRenderer`.
    Also returns a summary: frames, controllers, sea state, cost per control step of each run
    over the video."""
    from floatenv.envs import check_env_id
    from floatenv.rendering import check_camera, panel_shown

    check_env_id(env_id)
    if not (np.isfinite(seconds) and seconds > 0):
        raise ValueError(f"--seconds must be > 0, got {seconds}")
    if not (1 <= fps <= 120):
        raise ValueError(f"--fps must be in [1, 120], got {fps}")
    if not (np.isfinite(speed) and 1 <= speed <= 200):
        raise ValueError(f"--speed must be in [1, 200] simulated s per video s, got {speed}")
    if seed is None:
        seed = 0
    if not (isinstance(seed, (int, np.integer)) and seed >= 0):
        raise ValueError(f"--seed must be an integer ≥ 0, got {seed!r}")
    check_camera(camera_distance, azimuth, elevation)
    view = {"camera_distance": camera_distance, "azimuth": azimuth, "elevation": elevation,
            "panel": panel}
    n_frames = int(np.ceil(seconds * fps / speed))
    runs: list[_Run] = []
    try:
        specs = [(policy, "--policy")] + ([(compare, "--compare")] if compare is not None
                                          else [])
        # the controller's name heads its panel, or the view when two are compared
        titled = compare is not None or panel_shown(width, panel)
        for spec, option in specs:
            runs.append(_Run(env_id, spec, seed, env_kwargs, width, height, fps, seconds,
                             n_frames, view, log, option, titled, speed))
        if len(runs) == 2:
            runs[0].renderer.link(runs[1].renderer)
        while not all(run.done for run in runs):
            for run in runs:
                if not run.done:
                    run.step()
            if progress:
                progress(min(len(run.frames) for run in runs), n_frames)
        if len(runs) == 2:
            frames = [np.concatenate(pair, axis=1)
                      for pair in zip(runs[0].frames, runs[1].frames, strict=True)]
        else:
            frames = runs[0].frames
        first = runs[0]
        summary = {"frames": len(frames), "policy": first.controller.name,
                   "compare": runs[1].controller.name if len(runs) == 2 else None,
                   "sea_state": first.sea_state, "episodes_completed": first.episodes,
                   "runs": [run.summary() for run in runs]}
    finally:
        for run in runs:
            run.close()
    return frames, summary
