"""PPO training and evaluation through the same code path as the real runs (tiny budgets)."""

from __future__ import annotations

import json
from dataclasses import replace

import gymnasium as gym
import numpy as np
import pytest

import floatenv  # noqa: F401
from floatenv.envs.base import EVAL_SEED_BASE
from floatenv.envs.scenarios import SPAR_HEAVEPLATE
from floatenv.training import LoadedPolicy, evaluate, latest_checkpoint, load_config, train

FAST = replace(SPAR_HEAVEPLATE, warmup_seconds=0.5, episode_seconds=4.0)
TINY = {"n_steps": 64, "batch_size": 32, "n_epochs": 2}


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    out = tmp_path_factory.mktemp("ppo")
    summary = train("floatenv/SparBallast-v0", 128, 1, out, seed=3,
                    env_kwargs={"scenario": FAST}, progress_bar=False, checkpoint_every=64,
                    overrides=TINY, validation_episodes=2, log=lambda m: None)
    return out, summary


def test_tiny_training_writes_everything(trained):
    out, summary = trained
    assert summary["timesteps"] == 128
    for name in ("policy.zip", "vecnormalize.pkl", "config.yml", "monitor.csv",
                 "training_curve.png", "training.json", "validation_curve.json"):
        assert (out / name).exists(), name
    assert latest_checkpoint(out) is not None
    assert (out / "tb").exists()
    stored = json.loads((out / "training.json").read_text())  # relative: the run can move
    assert stored["policy"] == "policy.zip" and stored["tensorboard"] == "tb"
    assert summary["policy"] == str(out / "policy.zip")
    config = load_config(out / "config.yml", "floatenv/SparBallast-v0")
    assert config["n_steps"] == 64 and config["n_timesteps"] == 128


def test_validation_curve_evaluates_every_checkpoint_on_the_same_episodes(trained):
    out, _ = trained
    curve = json.loads((out / "validation_curve.json").read_text())
    assert [p["timesteps"] for p in curve["policy"]] == [64, 128, 128]  # 2 checkpoints + final
    assert len(curve["seeds"]) == 2 and min(curve["seeds"]) >= 1_500_000_000
    assert set(curve["reference"]) == {"passive", "feedback"}  # no saved best-fixed record
    assert all(p["cost"] > 0 for p in curve["policy"])
    assert (out / "validation_curve.png").stat().st_size > 1000


def test_policy_loads_with_plain_sb3(trained):
    from stable_baselines3 import PPO

    model = PPO.load(str(trained[0] / "policy.zip"), device="cpu")
    assert model.floatenv_env_id == "floatenv/SparBallast-v0"
    assert model.observation_space.shape[0] > 12


def test_evaluate_reports_the_issue_keys(trained):
    result = evaluate("floatenv/SparBallast-v0", trained[0] / "policy.zip", 2, 0,
                      env_kwargs={"scenario": FAST})
    for key in ("env_id", "policy", "episodes", "seed", "cost_mean", "cost_ci95",
                "heave_rms_m", "pitch_rms_rad", "energy_J", "per_episode"):
        assert key in result
    assert len(result["per_episode"]) == 2
    assert result["per_episode"][0]["seed"] >= 1_000_000_000
    json.dumps(result)


def test_policy_of_another_environment_is_rejected(trained):
    with pytest.raises(ValueError, match="trained on floatenv/SparBallast-v0"):
        evaluate("floatenv/SemiBallast-v0", trained[0] / "policy.zip", 1, 0,
                 env_kwargs={"scenario": FAST})
    with pytest.raises(ValueError, match="no such file"):
        evaluate("floatenv/SparBallast-v0", trained[0] / "nope.zip", 1, 0)


def test_resume_continues_from_the_checkpoint(trained, tmp_path):
    import shutil

    out = tmp_path / "resume"
    shutil.copytree(trained[0], out)
    summary = train("floatenv/SparBallast-v0", 192, 1, out, seed=3, resume=True,
                    env_kwargs={"scenario": FAST}, progress_bar=False, checkpoint_every=64,
                    overrides=TINY, log=lambda m: None)
    assert summary["timesteps"] == 192


def test_bad_training_arguments():
    with pytest.raises(ValueError, match="unknown environment"):
        train("floatenv/Nope-v0", 10, 1, "/tmp/never")
    with pytest.raises(ValueError, match="--timesteps"):
        train("floatenv/SparBallast-v0", 0, 1, "/tmp/never")
    with pytest.raises(ValueError, match="--seed"):
        train("floatenv/SparBallast-v0", 10, 1, "/tmp/never", seed=10**9)


@pytest.mark.slow
def test_subprocess_training_two_envs(tmp_path):
    summary = train("floatenv/SemiTension-v0", 128, 2, tmp_path, seed=1,
                    env_kwargs={"scenario": FAST}, progress_bar=True, overrides=TINY,
                    log=lambda m: None)
    assert summary["timesteps"] == 128


@pytest.mark.slow
@pytest.mark.parametrize("name", ["SparBallast", "SparTension", "SemiBallast", "SemiTension",
                                  "SemiBallast-v1"])
def test_trained_agent_stays_at_rest_in_still_water(name, tmp_path):
    """A shipped agent in still water without wind from the nominal design (computed afresh,
    not read from the recorded still_water.json): the platform stays at rest — heave under
    1 cm, inclination under 0.1° — and the episode runs to its end."""
    import math
    import shutil
    from pathlib import Path

    from floatenv.control.results import at_rest, still_water

    agent = Path(__file__).resolve().parents[1] / "agents" / name
    for f in ("policy.zip", "vecnormalize.pkl"):
        shutil.copy(agent / f, tmp_path / f)
    out = still_water(tmp_path, f"floatenv/{name}" + ("" if "-v" in name else "-v0"))
    assert out["terminated"] is None
    assert out["max_heave_m"] < 0.01 and out["max_tilt_rad"] < math.radians(0.1), out
    assert at_rest(out)


def test_actuator_settings_travel_with_the_policy_into_evaluation(tmp_path):
    """A policy trained from a start state (here given; ``"best-fixed"`` resolves to the
    saved record) and with a ``min_command`` is evaluated with both, unless the evaluation's
    env_kwargs set them, and the record says so."""
    start = [0.5, -0.5]
    out = tmp_path / "start"
    train("floatenv/SparBallast-v0", 64, 1, out, seed=2,
          env_kwargs={"scenario": FAST, "start_state": start, "calm_fraction": 0.2,
                      "min_command": 0.1},
          progress_bar=False, checkpoint_every=64, overrides=TINY, log=lambda m: None)
    config = load_config(out / "config.yml", "floatenv/SparBallast-v0")
    assert config["env_kwargs"]["start_state"] == start
    result = evaluate("floatenv/SparBallast-v0", out / "policy.zip", 1, 0,
                      env_kwargs={"scenario": FAST})
    assert result["start_state"] == start and result["min_command"] == 0.1
    result = evaluate("floatenv/SparBallast-v0", out / "policy.zip", 1, 0,
                      env_kwargs={"scenario": FAST, "min_command": 0.0})
    assert result["min_command"] == 0.0


def test_best_fixed_start_state_is_resolved_from_the_saved_record(tmp_path, monkeypatch):
    from floatenv.control import baselines
    from floatenv.training import resolve_start_state

    monkeypatch.setattr(baselines, "AGENTS_DIR", tmp_path)
    path = tmp_path / "SparBallast" / "best_fixed_spar_heaveplate.json"
    path.parent.mkdir()
    path.write_text(json.dumps({"env_id": "floatenv/SparBallast-v0",
                                "model": "spar_heaveplate", "actuator_state": [0.3, -0.3]}))
    state = resolve_start_state("floatenv/SparBallast-v0",
                                {"scenario": FAST, "start_state": "best-fixed"})
    assert state == [0.3, -0.3]
    with pytest.raises(ValueError, match="start_state"):
        resolve_start_state("floatenv/SparBallast-v0", {"scenario": FAST, "start_state": "max"})


def test_state_dependent_exploration_from_the_config(tmp_path):
    from stable_baselines3 import PPO

    config = tmp_path / "ppo.yml"
    config.write_text("floatenv/SparBallast-v0:\n  use_sde: true\n  sde_sample_freq: 4\n"
                      "  n_steps: 64\n  batch_size: 32\n  n_epochs: 1\n")
    train("floatenv/SparBallast-v0", 64, 1, tmp_path / "sde", seed=1, config=config,
          env_kwargs={"scenario": FAST}, progress_bar=False, validation_episodes=0,
          log=lambda m: None)
    model = PPO.load(str(tmp_path / "sde" / "policy.zip"), device="cpu")
    assert model.use_sde and model.sde_sample_freq == 4
    assert not (tmp_path / "sde" / "validation_curve.json").exists()


def test_enable_switch_trains_and_holds_the_actuators_when_off(tmp_path):
    """``enable_switch`` adds one action channel in training; the loaded policy maps its
    actions back to the environment's, all zero while the channel is ≤ 0."""
    out = tmp_path / "switch"
    train("floatenv/SparBallast-v0", 64, 1, out, seed=1, env_kwargs={"scenario": FAST},
          progress_bar=False, checkpoint_every=64, overrides={**TINY, "enable_switch": True},
          validation_episodes=0, log=lambda m: None)
    from stable_baselines3 import PPO

    model = PPO.load(str(out / "policy.zip"), device="cpu")
    assert model.action_space.shape == (2,) and model.floatenv_enable_switch
    env = gym.make("floatenv/SparBallast-v0", scenario=FAST).unwrapped
    act = LoadedPolicy(out / "policy.zip", "floatenv/SparBallast-v0", env)
    obs, _ = env.reset(seed=EVAL_SEED_BASE)
    a = act(obs)
    assert a.shape == env.action_space.shape
    assert act.enabled or np.all(a == 0.0)
    raw, _ = model.predict(act.norm.normalize_obs(obs), deterministic=True)
    from floatenv.envs.switch import switched

    assert np.array_equal(a, switched(np.clip(raw, -1.0, 1.0)))  # the policy's own mapping
    result = evaluate("floatenv/SparBallast-v0", out / "policy.zip", 1, 0,
                      env_kwargs={"scenario": FAST})
    assert result["enable_switch"] is True


def test_enable_switch_passes_commands_only_while_on():
    from floatenv.envs.switch import EnableSwitch, switched

    assert np.array_equal(switched([0.3, -0.7, 0.01]), np.float32([0.3, -0.7]))
    assert np.array_equal(switched([0.3, -0.7, 0.0]), [0.0, 0.0])
    env = EnableSwitch(gym.make("floatenv/SparBallast-v0", scenario=FAST))
    assert env.action_space.shape == (2,)
    env.reset(seed=0)
    _, _, _, _, info = env.step(np.float32([1.0, -1.0]))
    assert info["energy_J"] == 0.0  # held: the pump does not run
    _, _, _, _, info = env.step(np.float32([1.0, 1.0]))
    assert info["energy_J"] > 0.0
    for bad in ([1.0], [0.0, np.nan], [0.0, 1.5]):
        with pytest.raises(ValueError, match="action must"):
            env.step(np.float32(bad))


def test_another_number_of_environments_names_the_rollout_it_makes():
    """n_steps is per environment: 16 environments on a config tuned at 2 × 256 make rollouts
    of 4 096 steps, and the note gives the n_steps that keeps 512; none for SAC or the
    config's own number."""
    from floatenv.training import _note_rollout

    notes: list[str] = []
    _note_rollout({"algorithm": "ppo", "n_envs": 2, "n_steps": 256}, 16, notes.append)
    _note_rollout({"algorithm": "ppo", "n_envs": 2, "n_steps": 256}, 2, notes.append)
    _note_rollout({"algorithm": "sac", "n_envs": 2}, 16, notes.append)
    assert notes == ["note: n_steps 256 is per environment: 16 environments make rollouts of "
                     "4096 steps, the config's 2 made 512; n_steps 32 keeps them (a config or "
                     "override)"]
