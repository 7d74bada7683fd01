"""Headless video of an environment episode, optionally driven by a trained policy."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def render_env(env_id: str, seconds: float, fps: float = 15.0, width: int = 480,
               height: int = 270, policy: str | Path | None = None, seed: int = 0,
               env_kwargs: dict | None = None, progress=None) -> tuple[list[np.ndarray], dict]:
    """Frames (H, W, 3) of ``seconds`` [s] of simulated time after the warm-up, at ``fps``,
    with the policy's actions (or idle actuators); also returns a small summary."""
    import gymnasium as gym

    from floatenv.envs import check_env_id
    from floatenv.envs.base import EVAL_SEED_BASE

    check_env_id(env_id)
    if not (np.isfinite(seconds) and seconds > 0):
        raise ValueError(f"--seconds must be > 0, got {seconds}")
    if not (1 <= fps <= 120):
        raise ValueError(f"--fps must be in [1, 120], got {fps}")
    env = gym.make(env_id, render_mode="rgb_array", width=width, height=height,
                   **(env_kwargs or {}))
    base = env.unwrapped
    act = None
    if policy is not None:
        from floatenv.training import LoadedPolicy

        act = LoadedPolicy(policy, env_id, base)
        act.run_episodes_as_trained(base, env_kwargs)
    frames: list[np.ndarray] = []
    n_frames = int(np.ceil(seconds * fps))
    every = max(1, int(round(1.0 / (fps * base.dt))))
    counter = {"k": 0}

    def hook() -> None:
        counter["k"] += 1
        if counter["k"] % every == 0 and len(frames) < n_frames:
            frames.append(env.render())
            if progress:
                progress(len(frames), n_frames)

    episodes = 0
    try:
        obs, info = env.reset(seed=EVAL_SEED_BASE + seed)
        frames.append(env.render())
        base._frame_hook = hook
        while len(frames) < n_frames:
            action = act(obs) if act is not None else np.zeros(env.action_space.shape,
                                                               np.float32)
            obs, _, terminated, truncated, info = env.step(action)
            if terminated or truncated:
                episodes += 1
                base._frame_hook = None
                obs, info = env.reset()
                base._frame_hook = hook
        summary = {"frames": len(frames), "policy": str(policy) if policy else "passive",
                   "sea_state": base.episode.describe(), "episodes_completed": episodes}
    finally:
        base._frame_hook = None
        env.close()
    return frames, summary
