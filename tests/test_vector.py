"""Vector environments on ``mujoco.batch``: the batch of N equals N single environments bit
for bit, Gymnasium 1.x autoreset, per-sub-environment divergence, bad input, and the
stable-baselines3 adapter."""

from __future__ import annotations

from dataclasses import replace

import gymnasium as gym
import mujoco
import numpy as np
import pytest

import floatenv  # noqa: F401  (registers the ids)
from floatenv.envs.scenarios import SPAR_HEAVEPLATE, SPAR_SCENARIO
from floatenv.envs.vector import PlatformVectorEnv, SB3VecEnv

ENV = "floatenv/SparBallast-v0"
SHORT = replace(SPAR_HEAVEPLATE, episode_seconds=1.0, warmup_seconds=0.4)  # 5 control steps
KWARGS = {"model": "spar_heaveplate", "scenario": SHORT, "backend": "native"}


def singles(n: int) -> list:
    return [gym.make(ENV, **KWARGS) for _ in range(n)]


def test_make_vec_gives_the_batched_vector_env():
    venv = gym.make_vec(ENV, num_envs=3, threads=2, **KWARGS)
    assert isinstance(venv.unwrapped, PlatformVectorEnv)
    assert venv.action_space.shape == (3, 1)
    assert venv.observation_space.shape[0] == 3
    venv.close()


def test_batch_equals_single_environments_through_autoreset():
    """Same seeds and actions: the same observations, rewards, ends and resets (next-step
    autoreset: the step after an end resets and ignores the action)."""
    n = 3
    venv = PlatformVectorEnv(ENV, n, threads=2, **KWARGS)
    envs = singles(n)
    obs, _ = venv.reset(seed=40)
    ref = np.array([e.reset(seed=40 + i)[0] for i, e in enumerate(envs)])
    np.testing.assert_array_equal(obs, ref)
    rng = np.random.default_rng(1)
    done = np.zeros(n, bool)
    ends = 0
    for _ in range(13):
        actions = rng.uniform(-1, 1, (n, 1)).astype(np.float32)
        obs, rew, term, trunc, info = venv.step(actions)
        for i, env in enumerate(envs):
            if done[i]:
                o, _ = env.reset()
                r, te, tr = 0.0, False, False
            else:
                o, r, te, tr, _ = env.step(actions[i])
            np.testing.assert_array_equal(obs[i], o)
            assert rew[i] == r and term[i] == te and trunc[i] == tr
        done = term | trunc
        ends += int(done.sum())
    assert ends >= n  # episodes ended and were reset
    venv.close()


def test_rows_observe_their_own_line_tensions():
    """The tendon lines' tensions in a row's observation are its state's after the batch
    stepped it, as in a single environment (the batch leaves the data's tendons alone)."""
    taut = {"scenario": replace(SPAR_SCENARIO, episode_seconds=30.0, warmup_seconds=10.0),
            "backend": "native"}  # the default spar: its lines are taut
    venv = PlatformVectorEnv(ENV, 2, threads=2, **taut)
    envs = [gym.make(ENV, **taut) for _ in range(2)]
    venv.reset(seed=11)
    for i, env in enumerate(envs):
        env.reset(seed=11 + i)
    actions = np.ones((2, 1), np.float32)
    for _ in range(3):
        venv.step(actions)
        for i, env in enumerate(envs):
            env.step(actions[i])
            tension = venv.envs[i].sim.line_tensions()
            assert np.all(tension > 0.0)
            np.testing.assert_array_equal(tension, env.unwrapped.sim.line_tensions())
    venv.close()


def test_same_step_autoreset_returns_the_final_observation():
    venv = PlatformVectorEnv(ENV, 2, threads=1, autoreset_mode="same_step", **KWARGS)
    venv.reset(seed=3)
    for _ in range(5):
        obs, _, term, trunc, info = venv.step(np.zeros((2, 1), np.float32))
    assert np.all(term | trunc)
    final = np.stack(info["final_obs"])
    assert final.shape == obs.shape
    assert not np.array_equal(final, obs)  # obs is already the next episode's
    venv.close()


def test_a_diverging_sub_environment_ends_alone():
    venv = PlatformVectorEnv(ENV, 3, threads=2, **KWARGS)
    envs = singles(3)
    venv.reset(seed=7)
    for i, e in enumerate(envs):
        e.reset(seed=7 + i)
    bad = venv.envs[1].sim
    bad.data.qvel[:] = np.nan  # as if its physics had blown up
    actions = np.zeros((3, 1), np.float32)
    obs, _, term, _, info = venv.step(actions)
    assert term[1] and info["reason"][1] == "diverged" and info["_reason"][1]
    assert not term[0] and not term[2]
    for i in (0, 2):
        np.testing.assert_array_equal(obs[i], envs[i].step(actions[i])[0])
    assert np.all(np.isfinite(obs))
    venv.close()


@pytest.mark.parametrize("kwargs,message", [
    ({"num_envs": 0}, "num_envs"), ({"num_envs": 2, "threads": 0}, "threads"),
    ({"num_envs": 2, "autoreset_mode": "never"}, "autoreset_mode")])
def test_bad_sizes_are_named(kwargs, message):
    with pytest.raises(ValueError, match=message):
        PlatformVectorEnv(ENV, **kwargs, **KWARGS)


def test_bad_action_batch_names_the_expected_shape():
    venv = PlatformVectorEnv(ENV, 2, threads=1, **KWARGS)
    venv.reset(seed=0)
    with pytest.raises(ValueError, match=r"\(2, 1\)"):
        venv.step(np.zeros((3, 1), np.float32))
    with pytest.raises(ValueError, match="finite"):
        venv.step(np.full((2, 1), np.nan, np.float32))
    venv.close()


def test_stable_baselines3_adapter():
    from stable_baselines3.common.env_checker import check_env  # noqa: F401
    from stable_baselines3.common.vec_env import VecEnv

    venv = SB3VecEnv(PlatformVectorEnv(ENV, 2, threads=1, autoreset_mode="same_step",
                                       **KWARGS), enable_switch=True)
    assert isinstance(venv, VecEnv) and venv.action_space.shape == (2,)
    venv.seed(5)
    obs = venv.reset()
    assert obs.shape == (2, venv.observation_space.shape[0])
    dones = np.zeros(2, bool)
    for _ in range(5):
        obs, rewards, dones, infos = venv.step(np.ones((2, 2), np.float32))
    assert dones.all() and all("terminal_observation" in i for i in infos)
    assert venv.env_method("set_min_command", 0.1) == [None, None]
    assert venv.get_attr("min_command") == [0.1, 0.1]
    venv.close()


def test_vector_rows_run_the_native_plugin():
    """The batch steps the native force terms (no Python on its threads)."""
    venv = PlatformVectorEnv(ENV, 2, threads=2, **KWARGS)
    venv.reset(seed=0)
    from floatenv import native

    data = venv._batch.get_data(0)
    assert native.get_mode(venv.envs[0].sim.model, data) == native.NATIVE
    assert mujoco.mj_stateSize(venv.envs[0].sim.model, mujoco.mjtState.mjSTATE_INTEGRATION) \
        == venv._batch.state.shape[1]
    venv.close()


@pytest.mark.parametrize("env_id", ["floatenv/SparTension-v0", "floatenv/SemiBallast-v1"])
def test_histories_of_many_rows_equal_each_simulations_own(env_id):
    """floatenv.simulation.histories gives each simulation's own history bit for bit, with
    different equilibria, winch lengths and tanks: the native block history, and the numpy
    reference in one pass over all rows, the same numbers (tendon lines; catenary lines:
    none in the history)."""
    from floatenv.simulation import histories

    envs = [gym.make(env_id).unwrapped for _ in range(3)]
    for k, env in enumerate(envs):
        env.reset(seed=20 + k)
        for _ in range(3):
            env.step(np.full(env.action_space.shape, 0.3 * (k - 1), np.float32))
    sims, n = [env.sim for env in envs], envs[0].substeps
    for together in (histories(sims, n), histories(sims, n, reference=True)):
        for sim, h in zip(sims, together, strict=True):
            alone = sim.history(n)
            for a, b in ((h.time, alone.time), (h.motions, alone.motions),
                         (h.tendon_tension, alone.tendon_tension)):
                np.testing.assert_array_equal(a, b)
        assert together[0].tendon_tension.shape == (n, len(sims[0].built.lines))
        assert not np.array_equal(together[0].motions, together[2].motions)
        assert np.abs(together[0].motions[:, 3:]).max() > 1e-4  # the rotations are exercised
    assert np.all(histories(sims, n)[1].tendon_tension >= 0.0)


def test_native_history_refuses_what_the_reference_refuses():
    from floatenv.models import build
    from floatenv.simulation import Simulation

    sim = Simulation(build("spar_heaveplate"), history=4)
    sim.step(6)
    for last in (0, 5):
        with pytest.raises(ValueError, match=r"last must be in \[1, 4\]"):
            sim.history(last)
    sim.close()
    bare = Simulation(build("spar_heaveplate"))
    with pytest.raises(ValueError, match="keeps no history"):
        bare.history(1)
    bare.close()


def test_rotation_vectors_per_row_reference():
    from floatenv.rigid import rotation_vector, rotation_vectors

    rng = np.random.default_rng(4)
    q = rng.normal(size=(50, 4))
    q /= np.linalg.norm(q, axis=1)[:, None]
    ref = rng.normal(size=(50, 4))
    ref /= np.linalg.norm(ref, axis=1)[:, None]
    rows = rotation_vectors(q, ref)
    for k in range(50):
        np.testing.assert_allclose(rows[k], rotation_vector(q[k], ref[k]), atol=1e-12)
    np.testing.assert_array_equal(rotation_vectors(q, ref[0]),
                                  rotation_vectors(q, np.tile(ref[0], (50, 1))))


def _assert_infos_equal(a: dict, b: dict) -> None:
    assert set(a) == set(b)
    for key, value in a.items():
        if isinstance(value, dict):
            _assert_infos_equal(value, b[key])
        elif value.dtype == object:
            assert len(value) == len(b[key])
            for x, y in zip(value, b[key], strict=True):
                if isinstance(x, np.ndarray):
                    np.testing.assert_array_equal(x, y)
                else:
                    assert x == y
        else:
            assert value.dtype == b[key].dtype
            np.testing.assert_array_equal(value, b[key])


@pytest.mark.parametrize("mode", ["next_step", "same_step"])
def test_shards_equal_one_vector_env(mode):
    """Five rows as shards of 3 and 2 in two processes: the same observations, rewards, ends
    and infos as one vector env of five, bit for bit, through episode ends; the attribute and
    method calls reach the right rows; a bad action batch is refused before any shard moves."""
    from floatenv.envs.shards import ShardedVectorEnv

    n = 5
    one = PlatformVectorEnv(ENV, n, threads=1, autoreset_mode=mode, **KWARGS)
    sharded = gym.make_vec(ENV, num_envs=n, threads=2, autoreset_mode=mode, workers=2,
                           **KWARGS)
    try:
        assert isinstance(sharded.unwrapped, ShardedVectorEnv) and sharded.unwrapped.sizes \
            == [3, 2]
        (o1, i1), (o2, i2) = one.reset(seed=21), sharded.reset(seed=21)
        np.testing.assert_array_equal(o1, o2)
        _assert_infos_equal(i1, i2)
        rng = np.random.default_rng(2)
        for _ in range(7):
            actions = rng.uniform(-1, 1, (n, 1)).astype(np.float32)
            for a, b in zip(one.step(actions), sharded.step(actions), strict=True):
                if isinstance(a, dict):
                    _assert_infos_equal(a, b)
                else:
                    np.testing.assert_array_equal(a, b)
        venv = sharded.unwrapped
        venv.set_attr_at("min_command", 0.2, [1, 4])
        assert venv.get_attr_at("min_command", [4, 0, 1]) == [0.2, 0.0, 0.2]
        assert venv.call_at("set_min_command", [3], 0.1) == [None]
        assert venv.get_attr("min_command") == (0.0, 0.2, 0.0, 0.1, 0.2)
        t = venv.get_attr("control_step")
        bad = np.zeros((n, 1), np.float32)
        bad[4] = np.nan
        with pytest.raises(ValueError, match="finite"):
            sharded.step(bad)
        assert venv.get_attr("control_step") == t  # no shard moved
        with pytest.raises(ValueError, match=r"\(5, 1\)"):
            sharded.step(np.zeros((4, 1), np.float32))
    finally:
        one.close()
        sharded.close()


@pytest.mark.parametrize("workers", [0, 4, 1.5])
def test_bad_worker_counts_are_named(workers):
    from floatenv.envs.shards import ShardedVectorEnv

    with pytest.raises(ValueError, match=r"workers must be an integer in \[1, 3\]"):
        ShardedVectorEnv(ENV, 3, workers=workers, **KWARGS)


def test_sb3_adapter_over_shards_with_a_prior():
    """The training path: the SB3 adapter over two shards, the actions residuals on the
    feedback prior with a penalty, gives the rewards of the adapter over one vector env."""
    from floatenv.envs.shards import ShardedVectorEnv

    prior = {"kind": "feedback", "tau": 20.0, "ballast_scale": 0.25, "residual_penalty": 0.5}
    venvs = [SB3VecEnv(PlatformVectorEnv(ENV, 3, 1, "same_step", **KWARGS), prior=prior),
             SB3VecEnv(ShardedVectorEnv(ENV, 3, 2, "same_step", 2, **KWARGS), prior=prior)]
    try:
        for v in venvs:
            v.seed(9)
        np.testing.assert_array_equal(venvs[0].reset(), venvs[1].reset())
        residual = np.array([[0.0], [0.4], [-0.3]], np.float32)
        for _ in range(6):
            (o1, r1, d1, i1), (o2, r2, d2, i2) = (v.step(residual) for v in venvs)
            np.testing.assert_array_equal(o1, o2)
            np.testing.assert_array_equal(r1, r2)
            np.testing.assert_array_equal(d1, d2)
        assert venvs[1].env_method("set_min_command", 0.1, indices=[2]) == [None]
        assert venvs[1].get_attr("min_command") == [0.0, 0.0, 0.1]
    finally:
        for v in venvs:
            v.close()
