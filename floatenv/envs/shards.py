"""Sharded vector environments: the rows of a vector env split over worker processes.

A :class:`~floatenv.envs.vector.PlatformVectorEnv` steps the physics of all its rows on
``mujoco.batch`` threads, but the control-step work of each row (actions, actuators, costs,
limits, observation) is Python, which holds the interpreter lock: N rows run it one after
another on one core while the other cores idle.  :class:`ShardedVectorEnv` runs ``workers``
such vector envs ("shards") in as many processes, each with its share of the rows and of the
threads, so the Python of the shards runs on that many cores at once.  On the 2-vCPU development
machine the gain did not hold up in repeated runs (0.95–1.3× the steps of one vector env of
16 on 2 threads; README, Performance); it is meant for machines with more cores.

Row k of the sharded env is row k of the unsharded one: the same seed (``seed + k``), the same
sub-environment code, each row's physics on its own model and data, so the results are bit for
bit the same (``tests/test_vector.py``).  Actions are checked in the main process before any
shard steps, so a bad action batch is refused whole and no shard moves.  The API is
Gymnasium's :class:`~gymnasium.vector.VectorEnv`, the infos those of Gymnasium 1.x (each key
with its ``_key`` mask), with the same autoreset modes; the stable-baselines3 adapter
(:class:`~floatenv.envs.vector.SB3VecEnv`) takes it as it takes the unsharded env.
"""

from __future__ import annotations

import multiprocessing as mp
import os
from multiprocessing.connection import Connection
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium.vector import VectorEnv
from gymnasium.vector.utils import batch_space

from floatenv.envs import check_env_id
from floatenv.envs.base import checked_action
from floatenv.envs.vector import RowAccess, _count, action_batch, check_autoreset, row_seeds


def shard_sizes(num_envs: int, workers: int) -> list[int]:
    """Rows per shard: as even as possible, the first shards one row more."""
    base, extra = divmod(num_envs, workers)
    return [base + (1 if k < extra else 0) for k in range(workers)]


class ShardedVectorEnv(RowAccess, VectorEnv):
    """``num_envs`` platform environments of ``env_id`` in ``workers`` processes, ``threads``
    threads in all (at least one per shard); see the module docstring."""

    def __init__(self, env_id: str, num_envs: int, threads: int | None = None,
                 autoreset_mode: str = "next_step", workers: int = 2,
                 **env_kwargs: Any) -> None:
        check_env_id(env_id)
        self.num_envs = _count("num_envs", num_envs, 1, 4096)
        cpus = os.cpu_count() or 1
        self.threads = _count("threads", cpus if threads is None else threads, 1, 1024)
        self.workers = _count("workers", workers, 1, self.num_envs)
        self.metadata = check_autoreset(autoreset_mode)
        # one local environment for the spaces and the observation's layout (never stepped)
        self.template = gym.make(env_id, disable_env_checker=True, **env_kwargs).unwrapped
        self.spec = self.template.spec
        self.render_mode = None
        self.single_observation_space = self.template.observation_space
        self.single_action_space = self.template.action_space
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self.sizes = shard_sizes(self.num_envs, self.workers)
        self._offsets = np.cumsum([0, *self.sizes])
        shard_threads = max(1, self.threads // self.workers)
        ctx = mp.get_context("spawn")  # no fork of a process with MuJoCo and torch threads
        self._pipes: list[Connection] = []
        self._processes = []
        for size in self.sizes:
            parent, child = ctx.Pipe()
            proc = ctx.Process(target=_serve, daemon=True,
                               args=(child, env_id, size, shard_threads, autoreset_mode,
                                     env_kwargs))
            proc.start()
            child.close()
            self._pipes.append(parent)
            self._processes.append(proc)
        self._gather(self._pipes)  # each shard built (or its error raised here)
        self._closed = False

    # --------------------------------------------------------------------------- Gym API
    def reset(self, *, seed: int | list[int | None] | None = None,
              options: dict | None = None):
        seeds = row_seeds(seed, self.num_envs)
        for k, pipe in enumerate(self._pipes):
            pipe.send(("reset", (seeds[self._offsets[k]:self._offsets[k + 1]], options)))
        parts = self._gather(self._pipes)
        return np.concatenate([obs for obs, _ in parts]), \
            merge_infos([info for _, info in parts], self.sizes)

    def step(self, actions):
        actions = action_batch(actions, self.num_envs, self.single_action_space)
        if not (np.all(np.isfinite(actions)) and np.all(np.abs(actions) <= 1.0 + 1e-6)):
            for a in actions:  # refused whole, before any shard moves (ValueError names it)
                checked_action(a, self.single_action_space.shape)
        for k, pipe in enumerate(self._pipes):
            pipe.send(("step", actions[self._offsets[k]:self._offsets[k + 1]]))
        parts = self._gather(self._pipes)
        obs, rewards, terminated, truncated, infos = zip(*parts, strict=True)
        return (np.concatenate(obs), np.concatenate(rewards), np.concatenate(terminated),
                np.concatenate(truncated), merge_infos(list(infos), self.sizes))

    # ------------------------------------------------------------------------- helpers
    def set_prior(self, settings: dict | None) -> None:
        """:meth:`PlatformVectorEnv.set_prior <floatenv.envs.vector.PlatformVectorEnv.set_prior>`
        in every shard."""
        self._broadcast("set_prior", settings)

    def call_at(self, name: str, indices, *args: Any, **kwargs: Any) -> list:
        return self._at("call_at", indices, name, args, kwargs)

    def get_attr_at(self, name: str, indices) -> list:
        return self._at("get_attr_at", indices, name)

    def set_attr_at(self, name: str, value: Any, indices) -> None:
        self._at("set_attr_at", indices, name, value)

    def _at(self, command: str, indices, *payload: Any) -> list:
        """``command`` on the rows ``indices`` (global), in their order."""
        indices = [int(i) for i in indices]
        for i in indices:
            if not 0 <= i < self.num_envs:
                raise IndexError(f"sub-environment index must be in [0, {self.num_envs}), got "
                                 f"{i}")
        shard = np.searchsorted(self._offsets, indices, side="right") - 1
        used = sorted(set(shard.tolist()))
        for k in used:
            local = [i - int(self._offsets[k]) for i, s in zip(indices, shard, strict=True)
                     if s == k]
            self._pipes[k].send((command, (local, *payload)))
        results = dict(zip(used, self._gather([self._pipes[k] for k in used]), strict=True))
        if command == "set_attr_at":
            return []
        cursor = dict.fromkeys(used, 0)
        out = []
        for s in shard.tolist():
            out.append(results[s][cursor[s]])
            cursor[s] += 1
        return out

    def _broadcast(self, command: str, payload: Any) -> list:
        for pipe in self._pipes:
            pipe.send((command, payload))
        return self._gather(self._pipes)

    def _gather(self, pipes: list[Connection]) -> list:
        """Every pipe's answer (all are read, so the shards stay in step with their pipes);
        the first shard's error is raised once all have answered."""
        answers = []
        for pipe in pipes:
            try:
                answers.append(pipe.recv())
            except EOFError:
                answers.append(("error", RuntimeError("a vector-env shard process died")))
        for status, value in answers:
            if status == "error":
                raise value
        return [value for _, value in answers]

    def close_extras(self, **kwargs: Any) -> None:
        if getattr(self, "_closed", True):
            return
        self._closed = True
        for pipe in self._pipes:
            try:
                pipe.send(("close", None))
                pipe.recv()
            except (BrokenPipeError, EOFError, OSError):
                pass
            pipe.close()
        for proc in self._processes:
            proc.join(timeout=10)
            if proc.is_alive():
                proc.terminate()
        self.template.close()


def _serve(pipe: Connection, env_id: str, size: int, threads: int, autoreset_mode: str,
           env_kwargs: dict) -> None:
    """A shard's process: one PlatformVectorEnv answering the main process's commands."""
    from floatenv.envs.vector import PlatformVectorEnv

    try:
        venv = PlatformVectorEnv(env_id, size, threads, autoreset_mode, **env_kwargs)
    except Exception as err:  # noqa: BLE001 — sent back, raised in the main process
        pipe.send(("error", err))
        return
    pipe.send(("ok", None))
    handlers = {
        "reset": lambda p: venv.reset(seed=p[0], options=p[1]),
        "step": venv.step,
        "set_prior": venv.set_prior,
        "call_at": lambda p: venv.call_at(p[1], p[0], *p[2], **p[3]),
        "get_attr_at": lambda p: venv.get_attr_at(p[1], p[0]),
        "set_attr_at": lambda p: venv.set_attr_at(p[1], p[2], p[0]),
    }
    while True:
        try:
            command, payload = pipe.recv()
        except (EOFError, KeyboardInterrupt):
            break
        if command == "close":
            venv.close()
            pipe.send(("ok", None))
            break
        try:
            pipe.send(("ok", handlers[command](payload)))
        except Exception as err:  # noqa: BLE001 — sent back, raised in the main process
            pipe.send(("error", err))
    pipe.close()


def merge_infos(parts: list[dict], sizes: list[int]) -> dict:
    """The Gymnasium vector infos of the whole batch from those of its shards (each key with
    its ``_key`` mask; nested dicts merged alike): what one vector env of all the rows returns."""
    n = int(sum(sizes))
    offsets = np.cumsum([0, *sizes])
    keys: list[str] = []
    for part in parts:
        keys += [k for k in part if not k.startswith("_") and k not in keys]
    out: dict = {}
    for key in keys:
        values = [part.get(key) for part in parts]
        if any(isinstance(v, dict) for v in values):
            array = merge_infos([v if isinstance(v, dict) else {} for v in values], sizes)
        else:
            template = next(v for v in values if v is not None)
            array = np.full(n, None, dtype=object) if template.dtype == object \
                else np.zeros((n, *template.shape[1:]), dtype=template.dtype)
            for k, v in enumerate(values):
                if v is not None:
                    array[offsets[k]:offsets[k + 1]] = v
        mask = np.zeros(n, dtype=np.bool_)
        for k, part in enumerate(parts):
            if f"_{key}" in part:
                mask[offsets[k]:offsets[k + 1]] = part[f"_{key}"]
        out[key], out[f"_{key}"] = array, mask
    return out
