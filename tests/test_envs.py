"""Gymnasium environments: API, determinism, bad input, termination and ballast physics.

Fast tests run on the 1:100 ``spar_heaveplate`` (every environment has a Froude-scaled design
for it); the full-scale default models are checked in the slow tests.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import replace

import gymnasium as gym
import mujoco
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import floatenv  # noqa: F401  (registers the ids)
from floatenv.envs import ENV_IDS
from floatenv.envs.base import EVAL_SEED_BASE

# the v0 environments on the fast 1:100 spar; the v1 ones: tests/test_envs_v1.py
V0_IDS = [env_id for env_id in ENV_IDS if env_id.endswith("-v0")]


DEV = "spar_heaveplate"


def fast_scenario(**changes):
    """The 1:100 development scenario with a short warm-up and episode (test speed)."""
    from floatenv.envs.scenarios import SPAR_HEAVEPLATE

    return replace(SPAR_HEAVEPLATE, **{"warmup_seconds": 0.5, "episode_seconds": 4.0,
                                       **changes})


def make(env_id: str, scenario=None, **kwargs):
    return gym.make(env_id, scenario=scenario or fast_scenario(), **kwargs)


def rollout(env, seed: int, steps: int, action=None):
    obs, _ = env.reset(seed=seed)
    out_obs, out_rew = [obs], []
    for k in range(steps):
        a = np.zeros(env.action_space.shape, np.float32) if action is None else action(k)
        obs, r, term, trunc, _ = env.step(a)
        out_obs.append(obs)
        out_rew.append(r)
        if term or trunc:
            break
    return np.array(out_obs), np.array(out_rew)


def test_ids_registered_on_import():
    for env_id in ENV_IDS:
        assert env_id in gym.registry


def test_import_floatenv_stays_cheap():
    import subprocess
    import sys

    code = "import sys, floatenv; print('torch' in sys.modules, 'stable_baselines3' in " \
           "sys.modules, 'mujoco' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True).stdout.split()
    assert out == ["False", "False", "False"]


@pytest.mark.parametrize("env_id", V0_IDS)
def test_check_env_without_warnings(env_id):
    env = make(env_id)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped, skip_render_check=True)
    assert not [str(w.message) for w in caught]
    env.close()


def test_same_seed_same_episode_across_runs():
    a_obs, a_rew = rollout(make("floatenv/SparTension-v0"), 5, 6,
                           lambda k: np.full(4, 0.5 * (-1) ** k, np.float32))
    b_obs, b_rew = rollout(make("floatenv/SparTension-v0"), 5, 6,
                           lambda k: np.full(4, 0.5 * (-1) ** k, np.float32))
    assert np.array_equal(a_obs, b_obs) and np.array_equal(a_rew, b_rew)
    c_obs, _ = rollout(make("floatenv/SparTension-v0"), 6, 6)
    assert not np.array_equal(a_obs[0], c_obs[0])


def test_same_seed_across_n_envs():
    """Copy 0 of a vector env seeded with s runs the same episode for 1 and 2 copies."""
    from stable_baselines3.common.vec_env import DummyVecEnv

    def fn():
        return make("floatenv/SparBallast-v0")

    results = []
    for n in (1, 2):
        venv = DummyVecEnv([fn] * n)
        venv.seed(11)
        obs = [venv.reset()[0]]
        rew = []
        for _ in range(5):
            o, r, _, _ = venv.step(np.zeros((n, 1), np.float32))
            obs.append(o[0])
            rew.append(r[0])
        results.append((np.array(obs), np.array(rew)))
        venv.close()
    assert np.array_equal(results[0][0], results[1][0])
    assert np.array_equal(results[0][1], results[1][1])


def test_training_episode_seeds_below_evaluation_seeds():
    env = make("floatenv/SparBallast-v0").unwrapped
    env.reset(seed=3)
    seeds = []
    for _ in range(8):
        env.reset()
        seeds.append(env.episode_seed)
    assert max(seeds) < EVAL_SEED_BASE


@pytest.mark.parametrize("bad", [np.nan, np.inf, 1.5, -2.0])
def test_bad_actions_are_value_errors(bad):
    env = make("floatenv/SparTension-v0")
    env.reset(seed=0)
    action = np.zeros(4, np.float32)
    action[1] = bad
    with pytest.raises(ValueError, match="action"):
        env.unwrapped.step(action)
    with pytest.raises(ValueError, match="shape"):
        env.unwrapped.step(np.zeros(3, np.float32))


def test_bad_options_and_sea_states_are_value_errors():
    env = make("floatenv/SemiBallast-v0").unwrapped
    with pytest.raises(ValueError, match="unknown key"):
        env.reset(seed=0, options={"seastate": {}})
    with pytest.raises(ValueError, match="unknown key"):
        env.reset(seed=0, options={"sea_state": {"height": 1.0}})
    with pytest.raises(ValueError, match="steeper than breaking"):
        env.reset(seed=0, options={"sea_state": {"hs": 0.5, "tp": 0.8}})
    with pytest.raises(ValueError, match="gamma"):
        env.set_sea_state(gamma=20.0)
    with pytest.raises(ValueError, match="total ballast volume"):
        env.reset(seed=0, options={"actuator_state": [1.0, 1.0, 1.0, 1.0]})
    from floatenv.envs.semi_ballast import SemiBallastEnv

    with pytest.raises(ValueError, match="render_mode"):
        SemiBallastEnv(scenario=fast_scenario(), render_mode="human")


def test_sea_state_through_options_and_setter():
    env = make("floatenv/SparBallast-v0").unwrapped
    _, info = env.reset(seed=1, options={"sea_state": {"hs": 0.03, "tp": 1.1, "wind": 0.2}})
    assert info["sea_state"]["hs"] == 0.03 and info["sea_state"]["wind"] == 0.2
    env.set_sea_state(hs=0.02, tp=1.0)
    _, info = env.reset(seed=2)
    assert (info["sea_state"]["hs"], info["sea_state"]["tp"]) == (0.02, 1.0)
    env.set_sea_state(None)
    _, info = env.reset(seed=2)
    assert info["sea_state"]["hs"] != 0.02


def test_drift_changes_hs_within_episode():
    env = make("floatenv/SparBallast-v0", drift=True,
               scenario=fast_scenario(episode_seconds=12.0)).unwrapped
    env.reset(seed=4)
    first = env.current_hs()
    for _ in range(env.n_steps - 1):
        env.step(np.zeros(1, np.float32))
    assert env.current_hs() != pytest.approx(first, rel=1e-3)
    assert env.episode.hs_end == pytest.approx(env.current_hs(), rel=0.02)


def test_reward_terms_and_info_units():
    env = make("floatenv/SparTension-v0").unwrapped
    env.reset(seed=0)
    _, reward, _, _, info = env.step(np.full(4, -0.5, np.float32))
    sc = env.scenario
    assert info["cost_heave"] == pytest.approx(info["heave_ms_m2"] / sc.heave_ref**2)
    assert info["cost_tilt"] == pytest.approx(info["tilt_ms_rad2"] / sc.tilt_ref**2)
    assert info["cost_energy"] == pytest.approx(info["energy_J"] / sc.energy_ref)
    assert reward == pytest.approx(-(info["cost_heave"] + info["cost_tilt"]
                                     + info["cost_energy"]))


def test_tank_limit_terminates_with_reason():
    env = make("floatenv/SparBallast-v0").unwrapped
    env.reset(seed=0, options={"actuator_state": [-1.0, 1.0]})  # lower tank empty
    _, reward, term, _, info = env.step(np.ones(1, np.float32))  # pump from the lower tank
    assert term and info["reason"] == "tank_limit"
    assert reward <= -10.0 * env.n_steps * 0.99
    env.reset(seed=0, options={"actuator_state": [-1.0, 1.0]})
    _, _, term, _, _ = env.step(-np.ones(1, np.float32))  # the other way is fine
    assert not term


def test_line_break_terminates_with_reason():
    from floatenv.envs import spar_tension

    env = make("floatenv/SparTension-v0").unwrapped
    env.actuators.design = spar_tension.WinchDesign(max_speed=0.02, travel=0.5,
                                                    breaking_load=1.0)
    env.actuators.lines.breaking_load[:] = 1.0
    env.reset(seed=0, options={"actuator_state": [-1.0, -1.0, -1.0, -1.0]})
    term, info = False, {}
    for _ in range(env.n_steps):
        _, _, term, trunc, info = env.step(np.full(4, -1.0, np.float32))
        if term or trunc:
            break
    assert term and info["reason"] == "line_break"


def test_ballast_moves_the_cg_and_mujoco_uses_it():
    """Water moved 5 cm sideways heels the semi as much as the equivalent applied moment
    M g Δx_G does statically, K⁻¹ (M g Δx_G e_pitch) of the design's linear stiffness: MuJoCo
    picks the new CoM up, the total mass is unchanged, and the episode starts at that
    equilibrium and stays there."""
    from floatenv.analysis.linear import linearise

    env = make("floatenv/SemiBallast-v0", scenario=fast_scenario(ramp_seconds=0.0)).unwrapped
    act = env.actuators
    mass0 = float(env.sim.model.body_mass[env.sim.body_id])
    state = act.static_state(np.array([0.6]), 0.0)
    env.reset(seed=0, options={"sea_state": {"hs": 0.0, "wind": 0.0},
                               "actuator_state": state})
    b = env.sim.body_id
    mass, com, _ = act.mass_properties(act.volumes)
    assert mass == pytest.approx(mass0, rel=1e-12)
    assert float(env.sim.model.body_mass[b]) == pytest.approx(mass0, rel=1e-12)
    com0 = env.sim.built.model.body_ipos[b]
    dx = com[0] - com0[0]
    expected_dx = np.sum(1025.0 * (act.volumes - act.nominal) * act.axis[:, 0]) / mass
    assert dx == pytest.approx(expected_dx, rel=1e-9) and dx > 0
    heel_start = env.sim.motions()[4]
    env.sim.step(2000)
    heel_ballast = env.sim.motions()[4]
    # the static heel of the same moment on the nominal design (linear, about its equilibrium)
    env.actuators.reset(env, None)
    linear = linearise(env.sim)
    moment = np.zeros(6)
    moment[4] = mass * 9.81 * dx
    # least squares: the development model has no yaw stiffness
    dq = np.linalg.lstsq(linear.stiffness, moment[linear.axes], rcond=None)[0]
    heel_moment = float((linear.transform @ dq)[4])
    assert heel_ballast > 0.002
    assert heel_ballast == pytest.approx(heel_moment, rel=0.02)
    assert heel_ballast == pytest.approx(heel_start, abs=1e-3 * heel_start)


def test_inertia_of_moved_water_is_consistent():
    env = make("floatenv/SparBallast-v0").unwrapped
    act = env.actuators
    b = env.sim.body_id
    mass, com, inertia = act.mass_properties(act.nominal)
    model = env.sim.built.model
    quat = model.body_iquat[b]
    rot = np.empty(9)
    mujoco.mju_quat2Mat(rot, quat)
    rot = rot.reshape(3, 3)
    nominal = rot @ np.diag(model.body_inertia[b]) @ rot.T
    assert np.allclose(inertia, nominal, rtol=1e-9, atol=1e-9)
    assert np.allclose(com, model.body_ipos[b], atol=1e-12)
    state = act.static_state(np.array([1.0]), 0.0)
    env.reset(seed=0, options={"actuator_state": state})
    assert env.sim.model.body_ipos[b][2] < model.body_ipos[b][2]  # water went down


def test_rgb_array_render():
    env = make("floatenv/SparBallast-v0", render_mode="rgb_array", width=96, height=64)
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (64, 96, 3) and frame.dtype == np.uint8
    env.close()


@pytest.mark.slow
@pytest.mark.parametrize("env_id", list(ENV_IDS))
def test_check_env_default_models(env_id):
    env = gym.make(env_id)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env.unwrapped, skip_render_check=True)
    assert not [str(w.message) for w in caught]
    env.close()


@pytest.mark.slow
def test_catenary_payout_close_to_anchor_shift():
    """The winch model of catenary lines (anchor moved by the pay-out) against the exact
    top-segment change of the seed-004 chain–polyester–chain line: within 4 % of the tension
    and 10 % of the change up to ±30 m."""
    from floatenv.models import build
    from floatenv.mooring.quasistatic import QuasiStaticMooring
    from floatenv.simulation import Simulation

    sim = Simulation(build("semisub_1500m"))
    try:
        qs: QuasiStaticMooring = sim.term("catenary")
        d = sim.data
        mujoco.mj_forward(sim.model, d)

        def tension() -> float:
            qs.forces(d)
            return float(qs.output(d, "fairlead_tension")[0])

        base = tension()
        _, _, unit = qs.spans(d)
        anchors = qs.anchors(d).copy()
        for delta in (-30.0, -10.0, 10.0, 30.0):
            qs.anchors(d)[:] = anchors - delta * unit
            shifted = tension()
            qs.anchors(d)[:] = anchors
            top = qs.top_length(0, d)
            qs.set_top_length(0, top + delta, d)
            direct = tension()
            qs.set_top_length(0, top, d)
            assert shifted == pytest.approx(direct, rel=0.04)
            assert shifted - base == pytest.approx(direct - base, rel=0.10)
    finally:
        sim.close()


def test_wind_heels_platform():
    env = make("floatenv/SparBallast-v0", scenario=fast_scenario(episode_seconds=10.0)).unwrapped
    env.reset(seed=0, options={"sea_state": {"hs": 0.0, "wind": 0.8, "heading": 0.0}})
    for _ in range(40):
        env.step(np.zeros(1, np.float32))
    pitch = env.sim.motions()[4]
    assert pitch > 0.005 and math.isfinite(pitch)


@pytest.mark.parametrize("size", [{}, {"num_envs": 2, "threads": 1},
                                  {"num_envs": 2, "threads": 1, "workers": 2}])
def test_bench_env_reports_ratio_to_hopper(size):
    from floatenv.envs.bench import bench_env

    out = bench_env("floatenv/SparBallast-v0", seconds=0.6, rounds=1,
                    env_kwargs={"scenario": fast_scenario()}, **size)
    for key in ("env_steps_per_s", "reference_steps_per_s", "ratio"):
        assert out[key] > 0
    assert out["ratio"] == pytest.approx(out["env_steps_per_s"] / out["reference_steps_per_s"])
    assert out["workers"] == size.get("workers", 1) and out["substeps"] > 1


def test_filtered_inclination_follows_the_steady_heel():
    """Observation entries 12–13: roll and pitch low-pass filtered (τ = 2 mean Tp = 2 s at
    1:100) / θ_ref — under a steady wind in still water they settle on the heel itself."""
    env = make("floatenv/SparBallast-v0", scenario=fast_scenario(episode_seconds=20.0,
                                                                 ramp_seconds=1.0)).unwrapped
    obs, _ = env.reset(seed=0, options={"sea_state": {"hs": 0.0, "wind": 0.8, "heading": 0.0}})
    pitches, filtered = [], []
    for _ in range(env.n_steps - 1):
        obs, _, _, _, info = env.step(np.zeros(1, np.float32))
        pitches.append(info["motions"][4])
        filtered.append(obs[13] * env.scenario.tilt_ref)
    half = len(pitches) // 2
    pitch = float(np.mean(pitches[half:]))  # the heel (the 1:100 spar still rocks about it)
    assert pitch > 0.005
    assert np.mean(filtered[half:]) == pytest.approx(pitch, rel=0.1)
    # the rocking at the 1:100 pitch period (≈ 5 s, ωτ ≈ 2.5) is damped by 1/√(1 + ω²τ²) ≈ 0.37
    assert np.std(filtered[half:]) < 0.5 * np.std(pitches[half:])
    assert abs(obs[12]) < 0.05 * abs(obs[13])
    cos_heading = 12 + 2 + env.probe_samples + 3  # motions, velocities, filter, probe, Hs Tp F
    assert obs[cos_heading] == pytest.approx(1.0)


def test_start_state_is_every_episode_start_unless_options_say_otherwise():
    env = make("floatenv/SemiBallast-v0", start_state=[0.1, -0.1, -0.1, 0.1]).unwrapped
    _, info = env.reset(seed=3)
    assert np.allclose(2 * np.array(info["actuators"]["fills"]) - 1, [0.1, -0.1, -0.1, 0.1])
    _, info = env.reset(seed=3, options={"actuator_state": [0.0, 0.0, 0.0, 0.0]})
    assert np.allclose(info["actuators"]["fills"], 0.5)
    env.set_start_state(None)
    _, info = env.reset(seed=3)
    assert np.allclose(info["actuators"]["fills"], 0.5)
    with pytest.raises(ValueError, match="total ballast volume"):
        env.set_start_state([0.5, 0.5, 0.5, 0.5])
    with pytest.raises(ValueError, match="tank fills"):
        make("floatenv/SemiBallast-v0", start_state=[0.0, 0.0])


def test_calm_episodes_start_at_rest_and_leave_the_others_unchanged():
    plain = make("floatenv/SparTension-v0").unwrapped
    calm = make("floatenv/SparTension-v0", calm_fraction=0.5,
                start_state=[0.2, 0.2, 0.2, 0.2]).unwrapped
    kinds = set()
    for seed in range(12):
        _, info = calm.reset(seed=seed)
        sea = info["sea_state"]
        if sea["hs"] == 0.0:
            assert sea["wind"] == 0.0
            assert np.allclose(calm.actuators.observation(calm)[:4], 0.0)  # nominal design
            kinds.add("calm")
        else:
            _, ref = plain.reset(seed=seed)
            assert sea == ref["sea_state"]
            kinds.add("sea")
    assert kinds == {"calm", "sea"}
    _, info = calm.reset(seed=0, options={"sea_state": {"hs": 0.03, "tp": 1.0}})
    assert info["sea_state"]["hs"] == 0.03  # a given sea state is never replaced
    for bad in (-0.1, 1.5, "half"):
        with pytest.raises(ValueError, match="calm_fraction"):
            make("floatenv/SparTension-v0", calm_fraction=bad)


def test_calm_weight_scales_only_the_reward_of_calm_episodes():
    """The weight multiplies the reward of the calm training episodes; info keeps the physical
    cost terms, and episodes with waves are untouched."""
    env = make("floatenv/SparTension-v0", calm_fraction=1.0, calm_weight=5.0).unwrapped
    action = np.full(env.action_space.shape, 0.5, np.float32)
    env.reset(seed=0)
    _, reward, _, _, info = env.step(action)
    cost = info["cost_heave"] + info["cost_tilt"] + info["cost_energy"]
    assert cost > 0.0 and reward == pytest.approx(-5.0 * cost, rel=1e-12)
    env.reset(seed=0, options={"sea_state": {"hs": 0.05, "tp": 1.6}})  # not calm: weight 1
    _, reward, _, _, info = env.step(action)
    assert reward == pytest.approx(-(info["cost_heave"] + info["cost_tilt"]
                                     + info["cost_energy"]), rel=1e-12)
    for bad in (0.5, float("nan"), 2000.0):
        with pytest.raises(ValueError, match="calm_weight"):
            make("floatenv/SparTension-v0", calm_weight=bad)


def test_min_command_switches_small_commands_off():
    env = make("floatenv/SparBallast-v0", min_command=0.1,
               start_state=[0.0, 0.0]).unwrapped
    env.reset(seed=5)
    _, _, _, _, info = env.step(np.full(1, 0.05, np.float32))
    assert info["energy_J"] == 0.0 and np.allclose(env.actuators.fills(), 0.5)
    _, _, _, _, info = env.step(np.full(1, -0.2, np.float32))
    assert info["energy_J"] > 0.0 and not np.allclose(env.actuators.fills(), 0.5)
    for bad in (-0.1, 0.6, "x"):
        with pytest.raises(ValueError, match="min_command"):
            make("floatenv/SparBallast-v0", min_command=bad)
        with pytest.raises(ValueError, match="min_command"):
            env.set_min_command(bad)
    assert env.min_command == 0.1  # a rejected value changes nothing
