"""Gymnasium environments: ballast and mooring-tension control of floating platforms.

Registered on ``import floatenv`` (entry points are strings: nothing heavy is imported until
``gymnasium.make``):

=============================  =====================================  ===================
id                             actuators                              default model
=============================  =====================================  ===================
``floatenv/SparBallast-v0``    upper/lower vertical tanks, 1 pump     ``deepcwind_spar``
``floatenv/SemiBallast-v0``    one tank per column, 4 ring pumps      ``semisub_1500m``
``floatenv/SparTension-v0``    a winch on each of 3 taut lines        ``deepcwind_spar``
``floatenv/SemiTension-v0``    a winch on each of 12 catenary lines   ``semisub_1500m``
``floatenv/SemiBallast-v1``    one tank per offset column, 3 pumps    ``oc4_semi``
``floatenv/SparBallast-v1``    4 quadrant tanks, 4 ring pumps         ``deepcwind_spar``
=============================  =====================================  ===================

``floatenv/SparBallast-v1`` is a **candidate that does not ship** (:data:`NOT_SHIPPED`): it
is registered only so that its headroom study can be reproduced (``floatenv baseline``); its
oracle-tracking is 10.9 % below best-fixed, short of the 20 % that issue 15 asks of a shipped
environment (agents/FINDINGS.md, 2026-12-18 v1).

The v1 environments (:mod:`floatenv.envs.v1`) run 30-minute episodes under time-varying
wind, NREL 5 MW start-ups and shut-downs, gust fronts, wind–wave misalignment and a changing
sea (:mod:`floatenv.envs.loading`); every v0 environment is kept unchanged.

``gymnasium.make(ENV_ID, model="spar_heaveplate")`` runs any of them on another model that
has a design (the 1:100 spar is the fast development case).  See :mod:`floatenv.envs.base`.
"""

from __future__ import annotations

import re
import warnings

ENV_IDS = {
    "floatenv/SparBallast-v0": "floatenv.envs.spar_ballast:SparBallastEnv",
    "floatenv/SemiBallast-v0": "floatenv.envs.semi_ballast:SemiBallastEnv",
    "floatenv/SparTension-v0": "floatenv.envs.spar_tension:SparTensionEnv",
    "floatenv/SemiTension-v0": "floatenv.envs.semi_tension:SemiTensionEnv",
    # v1: 30-minute episodes under time-varying wind, turbine and sea (floatenv.envs.v1)
    "floatenv/SemiBallast-v1": "floatenv.envs.semi_ballast_v1:SemiBallastV1Env",
    "floatenv/SparBallast-v1": "floatenv.envs.spar_ballast_v1:SparBallastV1Env",
}

#: registered ids that fail the headroom rule of issue 15 (oracle-tracking ≥ 20 % below
#: best-fixed) and are not shipped environments: why, with the evidence in agents/FINDINGS.md
NOT_SHIPPED = {
    "floatenv/SparBallast-v1": "headroom: oracle-tracking only 10.9 % below best-fixed (50 "
                               "held-out episodes); the tanks' lever is the hull radius and "
                               "they sit at a limit on 78 % of control steps",
}


def register_envs() -> None:
    """Register the environment ids with Gymnasium (idempotent); ``gymnasium.make_vec`` of
    any of them gives the batched :class:`floatenv.envs.vector.PlatformVectorEnv`."""
    from functools import partial

    import gymnasium as gym

    for env_id, entry in ENV_IDS.items():
        if env_id not in gym.registry:
            gym.register(id=env_id, entry_point=entry, disable_env_checker=False,
                         vector_entry_point=partial(_make_vector_env, env_id=env_id))
    # Gymnasium advises moving from v0 to the newest version; where that version does not
    # ship (NOT_SHIPPED) the advice is wrong, and v0 stays the environment to use
    for env_id in NOT_SHIPPED:
        old = re.escape(env_id.rsplit("-v", 1)[0] + "-v0")
        warnings.filterwarnings("ignore", message=f".*The environment {old} is out of date",
                                category=DeprecationWarning)


def _make_vector_env(env_id: str, **kwargs):
    from floatenv.envs.vector import make_vector_env

    return make_vector_env(env_id=env_id, **kwargs)


def check_env_id(env_id: str) -> str:
    """``env_id`` if it is one of ours; ValueError listing the ids otherwise."""
    if env_id not in ENV_IDS:
        raise ValueError(f"unknown environment {env_id!r}; floatenv environments: "
                         f"{', '.join(ENV_IDS)}")
    return env_id
