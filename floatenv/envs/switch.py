"""Controller enable switch: one more action channel that runs or holds all actuators.

An active ballast or line-tension system is switched on by its operator when there is motion
to reduce and stays off otherwise, as heave compensators and active ballast systems are; with
the actuators' rate commands alone a learned policy has no way to be *exactly* idle: a mean
command a little off zero integrates into moved water or line length, and in still water the
cost of that (a few per cent of a wave episode's) is too small for PPO to learn away
(``agents/FINDINGS.md``; with the switch, doing nothing is one decision instead of every
actuator's mean inside the dead band, and the calm training episodes' reward is weighted up,
``calm_weight``).  :class:`EnableSwitch` appends a channel ``s`` in [−1, 1] to the
action: the pumps or winches follow the other channels while ``s > 0`` and are held (zero
command: no flow, winch on its brake) while ``s ≤ 0``.  The environment itself, its
observation, reward and episodes are unchanged.
"""

from __future__ import annotations

import gymnasium as gym
import numpy as np

from floatenv.envs.base import checked_action


def switched(action: np.ndarray) -> np.ndarray:
    """The actuator commands of an action with its enable channel last: the commands if the
    channel is > 0, else zeros (float32, one element shorter)."""
    a = np.asarray(action, dtype=np.float32).reshape(-1)
    return a[:-1].copy() if a[-1] > 0.0 else np.zeros(a.size - 1, dtype=np.float32)


class EnableSwitch(gym.ActionWrapper):
    """Action space of ``env`` plus one enable channel (last): see the module docstring."""

    def __init__(self, env: gym.Env) -> None:
        super().__init__(env)
        n = int(env.action_space.shape[0])
        self.action_space = gym.spaces.Box(-1.0, 1.0, (n + 1,), np.float32)

    def action(self, action) -> np.ndarray:
        return switched(checked_action(action, self.action_space.shape))
