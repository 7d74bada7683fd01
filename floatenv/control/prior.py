"""Feedback prior of residual policies: the agent's action is added to a classical controller's.

A residual policy (Silver et al. 2018, *Residual policy learning*, arXiv:1812.06298; Johannink
et al. 2019, *Residual reinforcement learning for robot control*, ICRA) outputs a correction
``r`` in [−1, 1]ⁿ to the command of a fixed controller, and the actuators get

    a = clip(a_fb + s P r, −1, 1),

where ``a_fb`` is the :class:`~floatenv.control.baselines.Feedback` trim controller with the
environment's tuned filter and gain (``agents/<Env>/feedback_tuning.json``), ``s`` the
residual's scale (``residual_scale``, a share of full pump rate; 1 by default) and ``P`` either
the identity or, with ``residual_projection: no-circulation``, the projection of the pump flows
q = a q_max onto the row space of the tank–pump incidence matrix B (dV/dt = B q):

    P = diag(q_max)⁻¹ B⁺ B diag(q_max).

The null space of B is the pumps' cycle space: equal flows around a ring of pumps move no
water and only cost energy.  A residual free to move there drifts (nothing in the cost but the
energy opposes it; SemiBallast-v1's first agents kept all three pumps at 0.6 of full rate in
still water, ``agents/SemiBallast-v1/TRAINING.md``); projected, every residual moves water,
so every residual shows in the inclination the cost penalises.  The feedback command is
least-norm already (``Feedback._ballast``), so it has no circulation either.  A zero residual
is the feedback baseline exactly, so learning starts from the classical controller's cost and
searches for what it misses (the lead of the loading changes, the tank limits), instead of
rediscovering from noise that water goes to the low column.  The environment, its reward and
its episodes are unchanged: a residual agent is scored as any other policy.

With ``residual_observation: slow`` the residual sees only the slow part of the observation
(:data:`SLOW_GROUPS`: the filtered inclination, the sea-state and wind estimates, the tanks,
and the v1 loading).  The motions, velocities and wave probe change at wave frequency, and a
trim controller cannot act on anything at that frequency.  SemiBallast-v1's protocol-2 agent
turned them into pumping: 68 % of its residual's power was at periods below 30 s
(``agents/SemiBallast-v1/TRAINING.md``, protocol 3).

With ``residual_penalty: c`` (training only) the reward of every step loses
c·mean((a − clip(a_fb))²), the mean square of the command's deviation from the feedback's (a
share of full rate).  The cost's own opposition to a harmful residual reaches PPO only through
returns whose spread across sea states and loading is many times the ≈ 2 % a causal residual
can gain (``scripts/semi_v1_preview.py``); the penalty is a low-variance pull towards the
feedback command that a residual must out-earn (a weight-decay on the action, as in residual
policy learning's "stay near the base controller").  Validation and evaluation score the
environment's cost, without it.

With ``reward_baseline: feedback`` (training only) every training environment has a twin: the
same environment on the same episode (the same seed: sea, wind, loading, start) run by the tuned
feedback alone (:class:`FeedbackTwin`), and the reward of each step is the agent's minus the
twin's.  The twin's reward does not depend on the agent's actions, so the optimal policy is
unchanged (the expected return moves by a constant), but the spread of the returns across
episodes — many times the ≈ 2 % a causal residual can gain — cancels: what is left is what the
residual did (common random numbers; e.g. Glasserman & Yao 1992, *Some guidelines and
guarantees for common random numbers*, Management Science 38(6)).  It costs a second
simulation per training environment.  With a zero residual the agent is its twin and every
reward is 0 (tested).

The prior is deterministic and keeps its own state (the filtered inclination), which it
re-initialises whenever its environment is at the start of an episode
(:attr:`PlatformEnv.control_step <floatenv.envs.base.PlatformEnv.control_step>` = 0), so it
works under single environments, vector environments with autoreset, and evaluation alike.
"""

from __future__ import annotations

import numpy as np

#: the priors a policy can be trained on ("none": the policy's action is the command)
PRIORS = ("none", "feedback")
#: what the residual may do ("none": all of [−1, 1]ⁿ; "no-circulation": module docstring)
PROJECTIONS = ("none", "no-circulation")

#: the training reward's baseline ("none"; "feedback": the agent's minus its feedback twin's)
BASELINES = ("none", "feedback")
#: what the residual policy observes ("full": the environment's observation; "slow": below)
OBSERVATIONS = ("full", "slow")
#: the parts of the observation (PlatformEnv.observation_groups) a "slow" residual sees: no
#: motions, velocities or wave probe, whose wave-frequency content a residual on a trim
#: controller can only turn into pumping at wave frequency
SLOW_GROUPS = ("filtered_tilt", "estimates", "actuators", "loading")

RESIDUAL_SCALE_RANGE = (1e-3, 1.0)
"""Allowed residual_scale (share of full pump rate), in training configs and stored policies."""
RESIDUAL_PENALTY_RANGE = (0.0, 10.0)
"""Allowed residual_penalty (reward per unit mean-square deviation from feedback)."""


def observation_index(env, kind: str) -> np.ndarray | None:
    """Indices of the observation the residual policy sees (``kind`` in
    :data:`OBSERVATIONS`); None for the full observation."""
    if kind not in OBSERVATIONS:
        raise ValueError(f"residual_observation must be one of {', '.join(OBSERVATIONS)}, got "
                         f"{kind!r}")
    if kind == "full":
        return None
    groups = env.observation_groups()
    return np.concatenate([np.arange(groups[g].start, groups[g].stop) for g in SLOW_GROUPS
                           if g in groups])


def feedback_settings(env, env_id: str) -> dict:
    """The tuned trim controller's settings of ``env_id`` (v1: from its tuning record; v0: the
    v0 defaults): ``{"tau": s, "ballast_scale": -}``."""
    from floatenv.control.baselines import Feedback, is_loaded, load_or_tune_feedback

    if is_loaded(env):
        return load_or_tune_feedback(env, env_id)
    return {"tau": Feedback.tau, "ballast_scale": 0.25}


def check_environment(env) -> None:
    """ValueError unless ``env`` has a trim controller a residual can be added to (the ballast
    environments; the winch environments have none)."""
    if not hasattr(env.actuators, "volumes"):
        raise ValueError("prior feedback: only the ballast environments have a trim "
                         f"controller to add a residual to ({type(env).__name__} has "
                         "winches)")


class FeedbackPrior:
    """The feedback command of one environment at its current state (module docstring).

    ``settings``: the controller's ``{"tau", "ballast_scale"}`` and optionally the residual's
    ``"residual_scale"`` (default 1) and ``"residual_projection"`` (default "none"), as stored
    with a policy."""

    def __init__(self, env, settings: dict) -> None:
        from floatenv.control.baselines import Feedback

        check_environment(env)
        self.env = env
        self.settings = {"tau": float(settings["tau"]),
                         "ballast_scale": float(settings["ballast_scale"])}
        self.controller = Feedback(env, **self.settings)
        self.scale = float(settings.get("residual_scale", 1.0))
        self.projection = settings.get("residual_projection", "none")
        self.penalty = float(settings.get("residual_penalty", 0.0))
        low, high = RESIDUAL_SCALE_RANGE
        if self.projection not in PROJECTIONS or not low <= self.scale <= high:
            raise ValueError(f"prior feedback: residual_projection must be one of "
                             f"{', '.join(PROJECTIONS)} and residual_scale in [{low:g}, "
                             f"{high:g}], got {self.projection!r} and {self.scale!r}")
        low, high = RESIDUAL_PENALTY_RANGE
        if not low <= self.penalty <= high:
            raise ValueError(f"prior feedback: residual_penalty must be in [{low:g}, {high:g}], "
                             f"got {self.penalty!r}")
        #: the training penalty of the last command (module docstring; 0 without one)
        self.last_penalty = 0.0
        act = env.actuators
        #: the residual's map, None when it is the identity (the pre-shaping path, unchanged)
        self.map = None if self.projection == "none" and self.scale == 1.0 else self.scale * (
            circulation_free(act.incidence, act.max_rate) if self.projection == "no-circulation"
            else np.eye(len(act.max_rate)))

    def __call__(self) -> np.ndarray:
        """The controller's command for the coming control step (call once per step)."""
        if self.env.control_step == 0:  # a new episode (reset overwrites the whole state)
            self.controller.reset(None, None)
        return self.controller.act(None, None)

    def command(self, residual: np.ndarray) -> np.ndarray:
        """The actuators' command of the coming control step for the policy's ``residual``
        (advances the controller: call once per step)."""
        if self.map is not None:
            residual = self.map @ np.asarray(residual, np.float64).reshape(-1)
        feedback = self()
        command = with_residual(feedback, residual)
        if self.penalty:
            deviation = command - np.clip(np.asarray(feedback, np.float32), -1.0, 1.0)
            self.last_penalty = self.penalty * float(np.mean(np.square(deviation,
                                                                       dtype=np.float64)))
        return command


def circulation_free(incidence: np.ndarray, max_rate: np.ndarray) -> np.ndarray:
    """The map of pump commands a (q = a q_max) onto commands without circulation,
    diag(q_max)⁻¹ B⁺ B diag(q_max) (module docstring); idempotent, and B q is unchanged."""
    q_max = np.asarray(max_rate, float)
    b = np.asarray(incidence, float)
    return (np.linalg.pinv(b) @ b) * q_max[None, :] / q_max[:, None]


def with_residual(prior: np.ndarray, residual: np.ndarray) -> np.ndarray:
    """The actuators' command: prior plus residual, clipped to [−1, 1] (float32)."""
    a = np.asarray(prior, np.float32) + np.asarray(residual, np.float32).reshape(-1)
    return np.clip(a, -1.0, 1.0).astype(np.float32)


class FeedbackTwin:
    """The feedback controller alone on a copy of a training environment, kept on the
    agent's episode (module docstring, ``reward_baseline``).  The vector env steps the twins
    as rows of its batch beside their agents (:class:`~floatenv.envs.vector.
    PlatformVectorEnv`): it resets each with its agent's episode seed and steps it by
    :attr:`prior` while :attr:`running` (its reward counts 0 once its episode has ended
    before the agent's)."""

    def __init__(self, env, settings: dict) -> None:
        self.env = env
        self.prior = FeedbackPrior(env, settings)
        self.running = False
