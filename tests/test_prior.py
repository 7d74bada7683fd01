"""Residual policies on the feedback prior, and SAC, through the real training code path."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

import floatenv  # noqa: F401
from floatenv.control.baselines import Feedback
from floatenv.control.episodes import run_episode
from floatenv.control.prior import FeedbackPrior, with_residual
from floatenv.envs.base import EVAL_SEED_BASE
from floatenv.training import LoadedPolicy, evaluate, load_config, train
from tests.test_training import FAST

SETTINGS = {"kind": "feedback", "tau": 20.0, "ballast_scale": 0.25}
ENV = "floatenv/SparBallast-v0"


def test_zero_residual_is_the_feedback_baseline():
    env = gym.make(ENV, scenario=FAST).unwrapped
    baseline = Feedback(env, tau=20.0, ballast_scale=0.25)
    seed = EVAL_SEED_BASE + 7
    expected = baseline.run(seed)
    prior = FeedbackPrior(env, SETTINGS)
    got = run_episode(env, lambda obs, info: with_residual(prior(), np.zeros(1)), seed,
                      baseline.options(seed))
    assert got["cost"] == expected["cost"] and got["energy_J"] == expected["energy_J"]
    assert expected["energy_J"] > 0.0  # the feedback did pump


def test_vector_prior_resets_with_each_sub_environment():
    """Two sub-environments under same-step autoreset, zero residuals, across episode ends:
    each reward sequence is that of a single environment with the prior."""
    from floatenv.envs.vector import PlatformVectorEnv, SB3VecEnv

    venv = SB3VecEnv(PlatformVectorEnv(ENV, 2, 1, "same_step", scenario=FAST), prior=SETTINGS)
    venv.seed(11)
    venv.reset()
    n = gym.make(ENV, scenario=FAST).unwrapped.n_steps
    rewards = np.array([venv.step(np.zeros((2, 1)))[1]
                        for _ in range(2 * n + 3)])
    venv.close()
    for i in range(2):
        env = gym.make(ENV, scenario=FAST).unwrapped
        prior = FeedbackPrior(env, SETTINGS)
        env.reset(seed=11 + i)
        single = []
        while len(single) < 2 * n + 3:
            _, r, term, trunc, _ = env.step(with_residual(prior(), np.zeros(1)))
            single.append(r)
            if term or trunc:
                env.reset()
        assert np.array_equal(rewards[:, i], np.float32(single))


def test_prior_needs_a_ballast_environment():
    env = gym.make("floatenv/SparTension-v0").unwrapped
    with pytest.raises(ValueError, match="prior feedback: only the ballast"):
        FeedbackPrior(env, SETTINGS)


@pytest.mark.parametrize("text, message", [
    ("  algorithm: ppo\n  buffer_size: 1000\n", "not hyperparameters of algorithm ppo"),
    ("  algorithm: sac\n  n_epochs: 3\n", "not hyperparameters of algorithm sac"),
    ("  algorithm: a2c\n", "algorithm must be one of ppo, sac"),
    ("  ent_coef: auto\n", "for PPO"),
    ("  algorithm: sac\n  ent_coef: autox\n", "'auto' or 'auto_<initial>'"),
    ("  prior: feedback\n  enable_switch: true\n", "set enable_switch false"),
    ("  prior: pid\n", "prior must be one of none, feedback"),
])
def test_bad_algorithm_settings_name_the_key(tmp_path, text, message):
    path = tmp_path / "c.yml"
    path.write_text(f"{ENV}:\n{text}")
    with pytest.raises(ValueError, match=message):
        load_config(path, ENV)


def test_sac_entry_starts_from_sac_defaults(tmp_path):
    path = tmp_path / "c.yml"
    path.write_text(f"{ENV}:\n  algorithm: sac\n")
    params = load_config(path, ENV)
    assert (params["batch_size"], params["gamma"], params["ent_coef"]) == (256, 0.99, "auto")
    assert "n_epochs" not in params and load_config(None, ENV)["algorithm"] == "ppo"


def _train_residual(tmp_path, name: str, entry: str, steps: int) -> tuple[dict, object]:
    """``train`` of a tiny config ``entry`` (YAML lines under ENV) into tmp_path/name, one
    checkpoint every 32 steps and one validation episode: (summary, output directory)."""
    config = tmp_path / f"{name}.yml"
    config.write_text(f"{ENV}:\n{entry}")
    out = tmp_path / name
    summary = train(ENV, steps, 2, out, seed=1, config=config, env_kwargs={"scenario": FAST},
                    progress_bar=False, checkpoint_every=32, validation_episodes=1,
                    log=lambda m: None)
    return summary, out


def _acts_as_a_residual(act, env, index=None) -> None:
    """The loaded policy's command is the feedback prior's plus its clipped raw action (on
    the observation at ``index``, default all), and it evaluates to a finite cost."""
    obs, _ = env.reset(seed=EVAL_SEED_BASE)
    seen = obs if index is None else obs[index]
    raw, _ = act.model.predict(act.norm.normalize_obs(seen), deterministic=True)
    reference = FeedbackPrior(env, SETTINGS)()
    assert np.array_equal(act(obs), with_residual(reference, np.clip(raw, -1, 1)))
    result = evaluate(ENV, act.path, 1, 0, env_kwargs={"scenario": FAST})
    assert np.isfinite(result["cost_mean"])


def test_sac_residual_trains_loads_and_evaluates(tmp_path):
    from stable_baselines3 import SAC

    summary, out = _train_residual(
        tmp_path, "sac", "  algorithm: sac\n  prior: feedback\n  learning_starts: 16\n"
        "  batch_size: 16\n  buffer_size: 1000\n  ent_coef: auto_0.1\n"
        "  policy_kwargs: dict(net_arch=[16, 16])\n", 64)
    assert summary["algorithm"] == "sac" and summary["prior"]["kind"] == "feedback"
    assert sorted(p.name for p in (out / "checkpoints").glob("*.zip")) == [
        "sac_32_steps.zip", "sac_64_steps.zip"]
    curve = (out / "validation_curve.json").read_text()
    assert '"algorithm": "sac"' in curve
    env = gym.make(ENV, scenario=FAST).unwrapped
    act = LoadedPolicy(out / "policy.zip", ENV, env)
    assert isinstance(act.model, SAC) and act.prior is not None
    _acts_as_a_residual(act, env)


def test_an_override_cannot_switch_the_algorithm(tmp_path):
    with pytest.raises(ValueError, match="set it in the config file"):
        train(ENV, 64, 1, tmp_path / "x", overrides={"algorithm": "sac"}, progress_bar=False,
              env_kwargs={"scenario": FAST}, validation_episodes=0, log=lambda m: None)


def test_circulation_free_map_keeps_the_water_moved_and_drops_the_ring():
    """On SemiBallast-v1's ring of three pumps: equal commands (pure circulation) map to zero,
    the map is a projection, and every tank's dV/dt = B q is the one of the raw command."""
    from floatenv.control.prior import circulation_free

    act = gym.make("floatenv/SemiBallast-v1").unwrapped.actuators
    p = circulation_free(act.incidence, act.max_rate)
    assert np.allclose(p @ np.ones(3), 0.0, atol=1e-12)
    assert np.allclose(p @ p, p, atol=1e-12)
    rng = np.random.default_rng(3)
    for a in rng.uniform(-1, 1, (5, 3)):
        flows = act.incidence @ (a * act.max_rate)
        assert np.allclose(act.incidence @ ((p @ a) * act.max_rate), flows, atol=1e-12)
    # a line of two pumps has no cycle: nothing is removed
    b = np.array([[-1.0, 0.0], [1.0, -1.0], [0.0, 1.0]])
    assert np.allclose(circulation_free(b, np.array([0.2, 0.1])), np.eye(2), atol=1e-12)


def test_scaled_projected_residual_on_the_ring():
    env = gym.make("floatenv/SemiBallast-v1").unwrapped
    settings = {**SETTINGS, "residual_scale": 0.5, "residual_projection": "no-circulation"}
    prior, reference = FeedbackPrior(env, settings), FeedbackPrior(env, SETTINGS)
    env.reset(seed=EVAL_SEED_BASE)
    fb = reference()
    # circulation is removed, the rest halved
    assert np.array_equal(prior.command(np.full(3, 0.8)), with_residual(fb, np.zeros(3)))
    r = np.array([0.6, -0.3, 0.0])
    expected = with_residual(fb, 0.5 * (r - r.mean()))
    assert np.allclose(prior.command(r), expected, atol=1e-6)
    for bad in ({"residual_scale": 0.0}, {"residual_scale": 1e-4}, {"residual_scale": 1.5},
                {"residual_projection": "nullspace"}):  # the config's range (0.001–1) holds
        with pytest.raises(ValueError, match=r"residual_projection must be one of .* and "
                                             r"residual_scale in \[0.001, 1\]"):
            FeedbackPrior(env, {**SETTINGS, **bad})


@pytest.mark.parametrize("text, message", [
    ("  residual_scale: 0.5\n", "only a residual policy has a residual"),
    ("  prior: feedback\n  residual_scale: 0\n", r"residual_scale must be in \[0.001, 1\]"),
    ("  prior: feedback\n  residual_projection: ring\n",
     "residual_projection must be one of none, no-circulation"),
    ("  prior: feedback\n  residual_observation: fast\n",
     "residual_observation must be one of full, slow"),
    ("  residual_observation: slow\n", "only a residual policy has a residual"),
    ("  residual_penalty: 0.1\n", "only a residual policy has a residual"),
    ("  prior: feedback\n  residual_penalty: -0.1\n", r"residual_penalty must be in \[0, 10\]"),
])
def test_bad_residual_settings_name_the_key(tmp_path, text, message):
    path = tmp_path / "c.yml"
    path.write_text(f"{ENV}:\n{text}")
    with pytest.raises(ValueError, match=message):
        load_config(path, ENV)


@pytest.mark.parametrize("env_id", ["floatenv/SparBallast-v0", "floatenv/SemiTension-v0",
                                    "floatenv/SemiBallast-v1"])
def test_observation_groups_tile_the_observation(env_id):
    """The named parts cover the observation once, in order; the slow residual's index
    leaves out exactly the motions, velocities and wave probe."""
    from floatenv.control.prior import observation_index

    env = gym.make(env_id).unwrapped
    groups = env.observation_groups()
    bounds = [(g.start, g.stop) for g in groups.values()]
    assert bounds[0][0] == 0 and bounds[-1][1] == env.observation_space.shape[0]
    assert all(a[1] == b[0] for a, b in zip(bounds, bounds[1:], strict=False))
    fast = np.r_[np.arange(groups["motions"].start, groups["velocities"].stop),
                 np.arange(groups["wave_probe"].start, groups["wave_probe"].stop)]
    index = observation_index(env, "slow")
    assert np.array_equal(np.sort(np.r_[fast, index]),
                          np.arange(env.observation_space.shape[0]))
    assert observation_index(env, "full") is None


def test_slow_residual_trains_sees_the_slow_part_and_evaluates(tmp_path):
    """residual_observation: slow through train, the SB3 adapter and LoadedPolicy: the
    policy's observations are the environment's at the slow index, in training (the
    adapter's) and in evaluation."""
    from floatenv.control.prior import observation_index
    from floatenv.envs.vector import PlatformVectorEnv, SB3VecEnv

    slow = {**SETTINGS, "residual_observation": "slow"}
    venv = SB3VecEnv(PlatformVectorEnv(ENV, 2, 1, "same_step", scenario=FAST), prior=slow)
    full = SB3VecEnv(PlatformVectorEnv(ENV, 2, 1, "same_step", scenario=FAST), prior=SETTINGS)
    env = gym.make(ENV, scenario=FAST).unwrapped
    index = observation_index(env, "slow")
    for v in (venv, full):
        v.seed(3)
    obs, reference = venv.reset(), full.reset()
    assert venv.observation_space.shape == (len(index),)
    assert np.array_equal(obs, reference[:, index])
    obs, reference = venv.step(np.zeros((2, 1)))[0], full.step(np.zeros((2, 1)))[0]
    assert np.array_equal(obs, reference[:, index])
    venv.close()
    full.close()

    summary, out = _train_residual(
        tmp_path, "slow", "  prior: feedback\n  residual_observation: slow\n  n_steps: 16\n"
        "  batch_size: 16\n  n_epochs: 1\n"
        "  policy_kwargs: dict(net_arch=dict(pi=[8], vf=[8]))\n", 32)
    assert summary["prior"]["residual_observation"] == "slow"
    act = LoadedPolicy(out / "policy.zip", ENV, env)
    assert act.model.observation_space.shape == (len(index),)
    _acts_as_a_residual(act, env, index)


def test_residual_penalty_is_the_squared_deviation_from_feedback():
    """residual_penalty c: the prior's penalty is c·mean((a − a_fb)²) of the command actually
    applied, and the SB3 adapter's reward is the environment's minus it (a zero residual is not
    penalised); the command itself, what evaluation uses, does not depend on c."""
    import copy

    from floatenv.envs.vector import PlatformVectorEnv, SB3VecEnv

    env = gym.make(ENV, scenario=FAST).unwrapped
    env.reset(seed=3)
    prior = FeedbackPrior(env, {**SETTINGS, "residual_penalty": 0.5})
    feedback = copy.deepcopy(prior)()
    command = prior.command(np.array([0.3]))
    assert command == FeedbackPrior(env, SETTINGS).command(np.array([0.3]))
    assert prior.last_penalty == pytest.approx(0.5 * float((command - feedback)[0]) ** 2)
    assert prior.last_penalty > 0.0
    with pytest.raises(ValueError, match=r"residual_penalty must be in \[0, 10\], got -1"):
        FeedbackPrior(env, {**SETTINGS, "residual_penalty": -1.0})

    venvs = [SB3VecEnv(PlatformVectorEnv(ENV, 2, 1, "same_step", scenario=FAST),
                       prior={**SETTINGS, "residual_penalty": c}) for c in (0.0, 0.5, 1.0)]
    for v in venvs:
        v.seed(5)
        v.reset()
    residual = np.array([[0.0], [0.3]])
    for _ in range(3):
        plain, half, full = (v.step(residual)[1] for v in venvs)
        assert half[0] == plain[0] and full[0] == plain[0]
        assert 0.0 < plain[1] - half[1] == pytest.approx((plain[1] - full[1]) / 2, rel=1e-4)
    for v in venvs:
        v.close()


@pytest.mark.parametrize("mode", ["same_step", "next_step"])
def test_feedback_twin_baseline_cancels_the_episode(mode):
    """reward_baseline: feedback — with a zero residual the agent is its twin, so every reward
    is exactly 0 through episode ends and resets; with a residual, each reward is the plain
    reward minus that of the feedback alone on the same episode (a vector env of zero
    residuals with the same seeds)."""
    from floatenv.envs.vector import PlatformVectorEnv

    twin = {**SETTINGS, "reward_baseline": "feedback"}

    def venv(settings):
        v = PlatformVectorEnv(ENV, 2, 1, mode, scenario=FAST)
        v.set_prior(settings)
        v.reset(seed=17)
        return v

    paired, plain, alone = venv(twin), venv(SETTINGS), venv(SETTINGS)
    zero = np.zeros((2, 1), np.float32)
    residual = np.array([[0.0], [0.5]], np.float32)
    ends = 0
    for _ in range(2 * plain.envs[0].n_steps + 3):  # past two episode ends
        r_pair, r_plain, r_alone = (v.step(a)[1] for v, a in ((paired, residual),
                                                               (plain, residual),
                                                               (alone, zero)))
        assert r_pair[0] == 0.0  # the zero-residual row is its own twin
        assert r_pair[1] == r_plain[1] - r_alone[1]
        ends += int(plain.envs[0].control_step == 0)
    assert ends >= 1 and np.any(r_plain != 0.0)
    for v in (paired, plain, alone):
        v.close()


def test_twins_follow_settings_made_after_construction():
    """A start state or pinned sea set through env_method / set_attr after set_prior reaches
    the twins: the zero-residual row stays its own twin (every reward exactly 0)."""
    from floatenv.envs.vector import PlatformVectorEnv

    venv = PlatformVectorEnv(ENV, 2, 1, "same_step", scenario=FAST)
    venv.set_prior({**SETTINGS, "reward_baseline": "feedback"})
    start = venv.envs[0].actuators.static_state(np.array([0.3]), 0.0)  # water moved
    venv.call_at("set_start_state", [0, 1], start)
    venv.call_at("set_sea_state", [0], {"hs": 0.2, "tp": 2.0})
    venv.set_attr("min_command", 0.1)
    for i in range(2):
        twin = venv._twins[i].env
        np.testing.assert_array_equal(twin.start_state, venv.envs[i].start_state)
        assert twin.min_command == 0.1 and twin._pinned == venv.envs[i]._pinned
    venv.reset(seed=5)
    for _ in range(venv.envs[0].n_steps + 2):  # through an episode end
        rewards = venv.step(np.zeros((2, 1), np.float32))[1]
        np.testing.assert_array_equal(rewards, 0.0)
    venv.close()
