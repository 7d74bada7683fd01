"""Vector environments: N platforms stepped together on MuJoCo's thread pool (``mujoco.batch``).

``gymnasium.make_vec("floatenv/SparBallast-v0", num_envs=16, threads=2)`` (or
:class:`PlatformVectorEnv` directly) returns a Gymnasium :class:`~gymnasium.vector.VectorEnv`.
Each sub-environment is a full :class:`~floatenv.envs.base.PlatformEnv` — its own sea state,
wind, tanks or winches, episode and random generator — whose control-step work (actions,
actuators, costs, observation) runs in Python as for a single environment, while the physics of
all of them (the control step's physics steps, hydrodynamics in the native plugin) runs in one
``mujoco.batch`` call on ``threads`` threads, each simulation on its own model (the ballast
moves each platform's mass).  So do the warm-ups of the rows that reset together, and the
feedback twins of a ``reward_baseline: feedback`` training (:mod:`floatenv.control.prior`),
rows of the same batch.  A batch row is the simulation's whole state, so the results are bit
for bit those of N single environments with the same seeds and actions.

Autoreset follows Gymnasium 1.x: ``"next_step"`` (the default: the step after an episode
ended resets that sub-environment, returns its first observation, reward 0 and ignores its
action) or ``"same_step"`` (the reset happens at once; the last observation is in
``infos["final_obs"]``, as stable-baselines3 expects).  A sub-environment whose physics
diverges ends its episode with ``info["reason"] = "diverged"``; the others go on.
"""

from __future__ import annotations

import os
from typing import Any

import gymnasium as gym
import mujoco
import numpy as np
from gymnasium.vector import AutoresetMode, VectorEnv
from gymnasium.vector.utils import batch_space, concatenate, create_empty_array
from mujoco import batch as mj_batch

from floatenv.envs import check_env_id
from floatenv.simulation import histories

_STATE = mujoco.mjtState.mjSTATE_INTEGRATION
AUTORESET_MODES = {"next_step": AutoresetMode.NEXT_STEP, "same_step": AutoresetMode.SAME_STEP}


def _count(name: str, value: Any, low: int, high: int) -> int:
    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) \
            or not low <= value <= high:
        raise ValueError(f"{name} must be an integer in [{low}, {high}], got {value!r}")
    return int(value)


def check_autoreset(mode: str) -> dict:
    """The vector env's ``metadata`` for autoreset ``mode``; ValueError naming the modes."""
    if mode not in AUTORESET_MODES:
        raise ValueError(f"autoreset_mode must be one of {', '.join(AUTORESET_MODES)}, got "
                         f"{mode!r}")
    return {"autoreset_mode": AUTORESET_MODES[mode]}


def action_batch(actions, num_envs: int, space: gym.spaces.Box) -> np.ndarray:
    """``actions`` as a float32 (num_envs, action size) array; ValueError naming the shape."""
    actions = np.asarray(actions, dtype=np.float32)
    expected = (num_envs, *space.shape)
    if actions.shape != expected:
        raise ValueError(f"actions must have shape {expected} (num_envs, action size), got "
                         f"{actions.shape}")
    return actions


def row_seeds(seed, num_envs: int) -> list[int | None]:
    """Each row's reset seed: None, ``seed + k`` for one integer, or one per row."""
    if seed is None:
        return [None] * num_envs
    if isinstance(seed, (int, np.integer)):
        return [int(seed) + i for i in range(num_envs)]
    seeds = list(seed)
    if len(seeds) != num_envs:
        raise ValueError(f"reset(seed=...) needs one seed per sub-environment ({num_envs}), "
                         f"got {len(seeds)}")
    return seeds


class RowAccess:
    """``call``, ``get_attr``, ``set_attr`` and ``observation_index`` of a floatenv vector env
    over its ``call_at``, ``get_attr_at`` and ``set_attr_at`` of some rows, and its
    :attr:`template` sub-environment."""

    num_envs: int
    template: Any  # a sub-environment made alike (the observation's layout)

    def call(self, name: str, *args: Any, **kwargs: Any) -> tuple:
        """Call a method (or read an attribute) of every sub-environment."""
        return tuple(self.call_at(name, range(self.num_envs), *args, **kwargs))

    def get_attr(self, name: str) -> tuple:
        return tuple(self.get_attr_at(name, range(self.num_envs)))

    def set_attr(self, name: str, values: Any) -> None:
        if not isinstance(values, (list, tuple)):
            values = [values] * self.num_envs
        if len(values) != self.num_envs:
            raise ValueError(f"set_attr needs one value per sub-environment ({self.num_envs}), "
                             f"got {len(values)}")
        for i, value in enumerate(values):
            self.set_attr_at(name, value, [i])

    def observation_index(self, kind: str) -> np.ndarray | None:
        """The observation entries a residual policy of ``kind`` sees
        (:func:`floatenv.control.prior.observation_index`)."""
        from floatenv.control.prior import observation_index

        return observation_index(self.template, kind)


class PlatformVectorEnv(RowAccess, VectorEnv):
    """``num_envs`` platform environments of ``env_id`` on ``threads`` threads (see the module
    docstring); ``env_kwargs`` go to every sub-environment."""

    def __init__(self, env_id: str, num_envs: int, threads: int | None = None,
                 autoreset_mode: str = "next_step", **env_kwargs: Any) -> None:
        check_env_id(env_id)
        self.num_envs = _count("num_envs", num_envs, 1, 4096)
        cpus = os.cpu_count() or 1
        self.threads = _count("threads", cpus if threads is None else threads, 1, 1024)
        self.metadata = check_autoreset(autoreset_mode)
        self._same_step = autoreset_mode == "same_step"
        self._make = lambda: gym.make(env_id, disable_env_checker=True, **env_kwargs).unwrapped
        self.envs = [self._make() for _ in range(self.num_envs)]
        first = self.template = self.envs[0]
        self.spec = first.spec
        self.render_mode = None
        self.single_observation_space = first.observation_space
        self.single_action_space = first.action_space
        self.observation_space = batch_space(first.observation_space, self.num_envs)
        self.action_space = batch_space(first.action_space, self.num_envs)
        self._done = np.zeros(self.num_envs, bool)
        self._obs = create_empty_array(self.single_observation_space, self.num_envs)
        self._priors = None
        self._twins = None
        self._set_rows()

    def _set_rows(self) -> None:
        """The batch's rows: the sub-environments, then their feedback twins (row
        ``num_envs + i`` is row i's twin), each simulation on its own model."""
        self._rows = self.envs + [twin.env for twin in self._twins or []]
        self._batch = mj_batch.Batch(self._rows[0].sim.model, len(self._rows),
                                     nthread=self.threads, persistent=True)
        self._batch.set_models([env.sim.model for env in self._rows])

    def set_prior(self, settings: dict | None) -> None:
        """From now on the actions are residuals on each sub-environment's feedback controller
        of these settings (:mod:`floatenv.control.prior`; None: the actions are the commands);
        training only: a ``residual_penalty`` comes off each step's reward, and with
        ``reward_baseline: feedback`` so does the reward of each row's feedback twin (from the
        next reset on)."""
        from floatenv.control.prior import FeedbackPrior, FeedbackTwin

        self._priors = [FeedbackPrior(env, settings) for env in self.envs] if settings \
            else None
        for twin in self._twins or []:  # a second call replaces the twins: free the old ones
            twin.env.close()
        self._twins = [FeedbackTwin(self._make(), settings) for _ in self.envs] \
            if settings and settings.get("reward_baseline", "none") == "feedback" else None
        self._sync_twins(range(self.num_envs))
        self._set_rows()

    def _sync_twins(self, indices) -> None:
        """The twins of rows ``indices`` take their agents' episode settings (a start state,
        pinned sea... set after construction, through ``env_method`` or ``set_attr``)."""
        for i in indices if self._twins is not None else ():
            self._twins[i].env.copy_settings(self.envs[i])

    def _reset_rows(self, rows: list[int], seeds: list | None = None,
                    options: dict | None = None) -> list[tuple[np.ndarray, dict]]:
        """Reset the sub-environments ``rows`` (and their feedback twins on the same
        episodes), their warm-ups run together on the batch; (observation, info) of each.
        A reset that raises (a bad option) leaves the rows before it reset, as one by one."""
        seeds = seeds if seeds is not None else [None] * len(rows)
        begun, error = [], None
        for i, seed in zip(rows, seeds, strict=True):
            try:
                self.envs[i].begin_reset(seed, options)
            except Exception as err:  # noqa: BLE001 (re-raised below, once the rest is done)
                error = err
                break
            begun.append(i)
        twins = [self.num_envs + i for i in begun] if self._twins is not None else []
        for i in begun if twins else ():  # the twin on the agent's episode (same seed)
            self._twins[i].env.begin_reset(self.envs[i].episode_seed, options)
        self._warm_up(begun + twins)
        out = [self.envs[i].end_reset() for i in begun]
        for i in begun if twins else ():
            self._twins[i].env.end_reset()
            self._twins[i].running = True
        if error is not None:
            raise error
        return out

    def _warm_up(self, rows: list[int]) -> None:
        """The warm-up blocks of the resetting batch ``rows``, each block's physics of all of
        them in one batch call (:meth:`PlatformEnv.warmup_block <floatenv.envs.base.PlatformEnv.
        warmup_block>`)."""
        while True:
            blocks: dict[int, list[int]] = {}  # rows by the length of their next block
            for i in rows:
                if steps := self._rows[i].warmup_block_steps():
                    blocks.setdefault(steps, []).append(i)
            if not blocks:
                return
            for steps, ids in blocks.items():
                diverged = self._physics(ids, steps)
                clean = [i for i in ids if i not in diverged]
                found = dict(zip(clean, histories([self._rows[i].sim for i in clean], steps),
                                 strict=True)) if clean else {}
                for i in ids:
                    self._rows[i].warmup_block(steps, diverged.get(i), found.get(i))

    # --------------------------------------------------------------------------- Gym API
    def reset(self, *, seed: int | list[int | None] | None = None,
              options: dict | None = None):
        seeds = row_seeds(seed, self.num_envs)
        infos: dict = {}
        observations = []
        for i, (obs, info) in enumerate(self._reset_rows(list(range(self.num_envs)), seeds,
                                                         options)):
            observations.append(obs)
            infos = self._add_info(infos, info, i)
        self._done[:] = False
        return concatenate(self.single_observation_space, observations, self._obs).copy(), \
            infos

    def step(self, actions):
        actions = action_batch(actions, self.num_envs, self.single_action_space)
        n = self.num_envs
        rewards = np.zeros(n)
        terminated = np.zeros(n, bool)
        truncated = np.zeros(n, bool)
        observations: list = [None] * n
        infos: dict = {}
        reasons: list = [None] * len(self._rows)  # the twins after the rows
        resetting = self._done.copy() if not self._same_step else np.zeros(n, bool)
        ids = [int(i) for i in np.flatnonzero(resetting)]
        for i, (obs, info) in zip(ids, self._reset_rows(ids), strict=True):
            observations[i] = obs
            infos = self._add_info(infos, info, i)
        stepping = [i for i in range(n) if not resetting[i]]
        priors = self._priors
        if priors is not None:  # the envs are at the coming step's state
            actions = actions.copy()
            for i in stepping:
                actions[i] = priors[i].command(actions[i])
        for i in stepping:  # the actions' control-step work (ValueError names a bad action)
            reasons[i] = self.envs[i].begin_step(actions[i])
        twins = [n + i for i in stepping if self._twins[i].running] if self._twins else []
        for k in twins:  # training only: each twin under the feedback alone (prior.py)
            reasons[k] = self._rows[k].begin_step(self._twins[k - n].prior())
        running = [k for k in stepping + twins if reasons[k] is None]
        diverged = self._physics(running)
        # each row's block history (floatenv.simulation.histories: one native call a row)
        blocks = dict(zip(running, histories([self._rows[k].sim for k in running],
                                             self.envs[0].substeps), strict=True)) \
            if running else {}
        ends: dict[int, dict] = {}
        for i in stepping:
            observations[i], rewards[i], terminated[i], truncated[i], ends[i] = \
                self.envs[i].end_step(reasons[i], diverged.get(i), blocks.get(i))
            if priors is not None and priors[i].penalty:  # training only (prior.py)
                rewards[i] -= priors[i].last_penalty
        for k in twins:  # the twin's reward comes off its agent's
            _, reward, twin_end, twin_cut, _ = self._rows[k].end_step(
                reasons[k], diverged.get(k), blocks.get(k))
            rewards[k - n] -= reward
            self._twins[k - n].running = not (twin_end or twin_cut)
        ended = [i for i in stepping if self._same_step and (terminated[i] or truncated[i])]
        restarts = dict(zip(ended, self._reset_rows(ended), strict=True))
        for i in stepping:
            info = ends[i]
            if i in restarts:
                info = dict(info, final_obs=observations[i])
                observations[i], reset_info = restarts[i]
                info["final_info"] = dict(reset_info)
            infos = self._add_info(infos, info, i)
        self._done = terminated | truncated
        return (concatenate(self.single_observation_space, observations, self._obs).copy(),
                rewards, terminated, truncated, infos)

    def _physics(self, ids: list[int], steps: int | None = None) -> dict[int, str]:
        """``steps`` physics steps (default a control step) for the sub-environments
        ``ids``, on the batch's threads; the reason of those that diverged."""
        if not ids:
            return {}
        batch, state = self._batch, self._batch.state
        steps = self._rows[ids[0]].substeps if steps is None else steps
        for i in ids:
            sim = self._rows[i].sim
            mujoco.mj_getState(sim.model, sim.data, state[i], _STATE)
        self._batch.set_models([env.sim.model for env in self._rows])  # masses may have moved
        bad = slice(int(mujoco.mjtWarning.mjWARN_BADQPOS), int(mujoco.mjtWarning.mjWARN_BADQACC)
                    + 1)
        warnings = batch.warning[:, bad, 1].sum(axis=1).copy()
        failed: set[int] = set()
        try:
            batch.step(ids=np.asarray(ids), nstep=steps)
        except mj_batch.SimulationError as err:
            failed = {int(k) for k in err.ids}
        # MuJoCo resets a simulation whose state became non-finite, with a warning
        failed |= {int(k) for k in np.flatnonzero(batch.warning[:, bad, 1].sum(axis=1)
                                                  != warnings)}
        out: dict[int, str] = {}
        for i in ids:
            env = self._rows[i]
            if i in failed:
                out[i] = "diverged"
                continue
            sim = env.sim
            mujoco.mj_setState(sim.model, sim.data, state[i], _STATE)
            sim._kinematics()
            try:
                sim.check_state()
            except Exception as err:  # SimulationDiverged (LimitExceeded names the limit)
                out[i] = getattr(err, "limit", "diverged")
        return out

    # ------------------------------------------------------------------------- helpers
    def call_at(self, name: str, indices, *args: Any, **kwargs: Any) -> list:
        """:meth:`call` on the sub-environments ``indices`` only."""
        indices = list(indices)
        out = []
        for i in indices:
            attr = getattr(self.envs[i], name)
            out.append(attr(*args, **kwargs) if callable(attr) else attr)
        self._sync_twins(indices)
        return out

    def get_attr_at(self, name: str, indices) -> list:
        return [getattr(self.envs[i], name) for i in indices]

    def set_attr_at(self, name: str, value: Any, indices) -> None:
        indices = list(indices)
        for i in indices:
            setattr(self.envs[i], name, value)
        self._sync_twins(indices)

    def close_extras(self, **kwargs: Any) -> None:
        for env in self._rows:
            env.close()


def make_vector_env(num_envs: int = 1, threads: int | None = None,
                    autoreset_mode: str = "next_step", workers: int = 1, *, env_id: str,
                    **env_kwargs: Any) -> VectorEnv:
    """``gymnasium.make_vec`` entry point (registered with every floatenv id); ``workers`` > 1:
    the rows split over that many processes (:mod:`floatenv.envs.shards`)."""
    env_kwargs.pop("render_mode", None)
    return vector_env(env_id, num_envs, threads, autoreset_mode, workers, **env_kwargs)


def vector_env(env_id: str, num_envs: int, threads: int | None = None,
               autoreset_mode: str = "next_step", workers: int = 1,
               **env_kwargs: Any) -> VectorEnv:
    """A :class:`PlatformVectorEnv`, or with ``workers`` > 1 a
    :class:`~floatenv.envs.shards.ShardedVectorEnv` of that many processes."""
    _count("workers", workers, 1, 4096)
    if workers == 1:
        return PlatformVectorEnv(env_id, num_envs, threads, autoreset_mode, **env_kwargs)
    from floatenv.envs.shards import ShardedVectorEnv

    return ShardedVectorEnv(env_id, num_envs, threads, autoreset_mode, workers, **env_kwargs)


class SB3VecEnv:
    """stable-baselines3 ``VecEnv`` over a :class:`PlatformVectorEnv` or a
    :class:`~floatenv.envs.shards.ShardedVectorEnv` (same-step autoreset,
    ``terminal_observation`` in the infos); ``enable_switch``: every sub-environment's action
    has the enable channel of :mod:`floatenv.envs.switch`; ``prior``: the actions are
    residuals on each sub-environment's feedback controller of these settings
    (:mod:`floatenv.control.prior`)."""

    def __new__(cls, venv, enable_switch: bool = False, prior: dict | None = None):
        from stable_baselines3.common.vec_env import VecEnv

        if prior:
            venv.set_prior(prior)
        # the observation entries the policy sees (a residual's "slow" observation)
        index = venv.observation_index((prior or {}).get("residual_observation", "full"))
        space = venv.single_observation_space
        if index is not None:
            space = gym.spaces.Box(space.low[index], space.high[index], (len(index),),
                                   space.dtype)

        def observed(obs):
            return obs if index is None else obs[..., index]

        class _Adapter(VecEnv):
            def __init__(self) -> None:
                n = int(venv.single_action_space.shape[0]) + (1 if enable_switch else 0)
                action_space = gym.spaces.Box(-1.0, 1.0, (n,), np.float32) if enable_switch \
                    else venv.single_action_space
                super().__init__(venv.num_envs, space, action_space)
                self.venv = venv
                self._actions = None

            def reset(self):
                seeds = [None if s is None else int(s) for s in self._seeds]
                obs, infos = venv.reset(seed=seeds, options=self._options[0] or None)
                self.reset_infos = [_split(infos, i) for i in range(self.num_envs)]
                self._reset_seeds()
                self._reset_options()
                return observed(obs)

            def step_async(self, actions) -> None:
                actions = np.asarray(actions, dtype=np.float32)
                if enable_switch:
                    from floatenv.envs.switch import switched

                    actions = np.stack([switched(a) for a in actions])
                self._actions = actions

            def step_wait(self):
                obs, rewards, terminated, truncated, infos = venv.step(self._actions)
                dones = terminated | truncated
                out = []
                for i in range(self.num_envs):
                    info = _split(infos, i)
                    if dones[i]:
                        info["terminal_observation"] = observed(info.pop("final_obs"))
                        info["TimeLimit.truncated"] = bool(truncated[i] and not terminated[i])
                        self.reset_infos[i] = info.pop("final_info", {})
                    out.append(info)
                return observed(obs), rewards.astype(np.float32), dones, out

            def close(self) -> None:
                venv.close()

            def get_attr(self, attr_name, indices=None):
                return venv.get_attr_at(attr_name, list(self._get_indices(indices)))

            def set_attr(self, attr_name, value, indices=None) -> None:
                venv.set_attr_at(attr_name, value, list(self._get_indices(indices)))

            def env_method(self, method_name, *method_args, indices=None, **method_kwargs):
                return venv.call_at(method_name, list(self._get_indices(indices)),
                                    *method_args, **method_kwargs)

            def env_is_wrapped(self, wrapper_class, indices=None):
                return [False for _ in self._get_indices(indices)]

            def get_images(self):
                return [None for _ in range(self.num_envs)]

        return _Adapter()


def _split(infos: dict, i: int) -> dict:
    """Sub-environment ``i``'s info out of a Gymnasium vector info dict (``_key`` masks)."""
    out = {}
    for key, values in infos.items():
        if key.startswith("_"):
            continue
        mask = infos.get(f"_{key}")
        if mask is not None and not mask[i]:
            continue
        out[key] = _split(values, i) if isinstance(values, dict) else values[i]
    return out
